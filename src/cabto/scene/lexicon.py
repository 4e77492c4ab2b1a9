"""Every English word the task-set reader knows, in one place, each list with where it comes from.

The reader (:mod:`cabto.scene.reading`) decides what a predicate means and what an object is from
the structure of the atoms first; words only choose among what the structure allows (which of a
pair is "open", whether a relation is standing on or lying in). The words below are ordinary
English: verbs, prepositions and adjectives of placing, holding, opening, switching and filling,
and the nouns of furniture and containers a dictionary gives for them. None of them is the name of
an object or predicate of this repository's task sets; they are matched against lemmas
(:mod:`cabto.scene.english`), so "rests", "rested" and "resting" are all "rest".

Where an entry came from is said beside its list: *grammar* (function words of English), *verbs
of position* (the English verbs of static position and their synonyms: stand, sit, lie, rest,
perch...), *thesaurus* (synonyms of the list's head word, from an ordinary thesaurus), or *robotics*
(the words of the field for its own equipment). A phrase is a tuple of lemmas read in order.
"""

from __future__ import annotations

# -- grammar ------------------------------------------------------------------------------------

#: Words that negate what follows (grammar). "nothing", "no" and "none" are also quantifiers:
#: the reader reads "holds nothing" as an empty hand, not as "does not hold".
NEGATORS = frozenset({"not", "no", "never", "nothing", "none", "neither", "nor", "without", "nobody",
                      "nowhere", "non", "lack", "lacks", "absent", "devoid"})
#: Prefixes that negate a state word ("unlit", "non-empty", "disengaged") (grammar).
NEGATING_PREFIXES = ("un", "non", "dis")
#: Quantifiers that stand for "any thing" after a negation ("is not holding anything") (grammar).
ANY_THING = frozenset({"anything", "any", "something", "aught", "everything", "anybody", "somebody"})
#: Quantifiers that are themselves "no thing" (grammar).
NO_THING = frozenset({"nothing", "none", "nought", "naught"})
#: Modal and ability words: a predicate that says what can or must be, not what is (grammar):
#: "the arm can grasp the jar" is a scene constant, not a grasp.
MODALS = frozenset({"could", "may", "might", "must", "able", "capable", "allow", "permit", "need", "require",
                    "should", "ought", "possible", "reachable", "graspable", "liftable", "enough", "meant",
                    "supposed", "intended", "destined", "belong", "reserve", "allowed", "permitted", "unable",
                    "fit", "suitable", "designate", "assign"})
#: "can" and "cannot" are modal only before a verb ("the arm can grasp the jar", not "a watering can").
CAN = frozenset({"can", "cannot", "will", "would", "shall"})
#: A clause that classifies rather than describes a state: "X is a dark square", "X is the one used
#: for baking", "X is made of gold" (grammar).
IDENTITY_WORDS = frozenset({"one", "same", "different", "kind", "type", "sort", "made", "carved", "labelled",
                            "labeled", "called", "named", "home", "part", "member", "size", "colour", "color",
                            "older", "newer", "heavier", "lighter", "bigger", "smaller", "than"})
#: Words after which a clause no longer describes the subject's own state (grammar).
CLAUSE_BREAKS = frozenset({"so", "because", "while", "when", "where", "which", "that", "who", "whose",
                           "since", "until", "unless", "if", "although", "though", "what"})
#: Quantifiers that say "without any": "bereft of cargo", "devoid of contents" (grammar).
WITHOUT_WORDS = frozenset({"without", "bereft", "devoid", "lacking", "sans", "free"})
#: Auxiliaries and articles the reader skips (grammar).
SKIP = frozenset({"the", "a", "an", "its", "their", "his", "her", "this", "that", "these", "those", "some",
                  "is", "are", "be", "been", "being", "was", "were", "has", "have", "had", "do", "does", "did",
                  "currently", "now", "still", "already", "right", "directly", "firmly", "safely", "fully",
                  "completely", "entirely", "just", "presently", "at", "moment", "present", "time", "all"})

# -- placing: standing on, lying in -----------------------------------------------------------

#: Prepositions of support (grammar): "the X on the Y".
ON_PREPS = frozenset({"on", "onto", "upon", "atop", "over", "across", "astride"})
#: Phrases that mean "on" (grammar).
ON_PHRASES = (("on", "top", "of"), ("on", "top"), ("up", "on"), ("resting", "on"))
#: Prepositions that put the support as the subject: "the saucer under the cup" (grammar).
UNDER_PREPS = frozenset({"under", "beneath", "below", "underneath"})
#: Passive verbs whose subject is the support or container: "the mat is covered by the kettle",
#: "the square is occupied by the pawn" (thesaurus of "cover", "occupy", "top").
GROUND_PASSIVE_VERBS = frozenset({"cover", "top", "occupy", "weigh", "crown", "cap", "stack", "pile", "load",
                                  "burden", "clutter", "fill", "surmount", "overlay", "bury"})
#: Letting go: a hand that has released what it held is empty (thesaurus of "release").
RELEASE_WORDS = frozenset({"release", "relieve", "drop", "unload", "free", "empty", "let", "discharge",
                           "relinquish", "put"})
#: Prepositions of containment (grammar).
IN_PREPS = frozenset({"in", "inside", "into", "within", "amid", "among", "amongst", "inward"})
IN_PHRASES = (("inside", "of"), ("in", "the", "interior"), ("shut", "in"), ("locked", "in"), ("bottom", "of"),
              ("depths", "of"))
#: Phrases whose subject is the support or container: "the ledge is home to the vase" (grammar).
GROUND_PHRASES = (("home", "to"), ("host", "to"), ("base", "for"), ("resting", "place", "for"))
#: Prepositions of place: "the item at the station" is where it stands (grammar).
AT_PREPS = frozenset({"at"})
#: Prepositions of standing beside, for an arm beside its table or fixture (grammar): said of two
#: things that are not arms they relate neighbours, not a support.
NEAR_PREPS = frozenset({"beside", "by", "near", "alongside", "before", "facing", "next", "adjacent", "front"})
#: Words of two things side by side on one support: "next to", "beside" (grammar, thesaurus of "beside").
BESIDE_WORDS = frozenset({"beside", "next", "alongside", "adjacent", "abut", "neighbour", "neighbor", "nextto"})
#: Verbs of position whose subject is what rests (verbs of position, thesaurus).
REST_VERBS = frozenset({"rest", "stand", "sit", "lie", "lay", "perch", "set", "place", "put", "position", "balance",
                        "mount", "seat", "lodge", "park", "stack", "pile", "settle", "land", "hang",
                        "stay", "remain", "wait", "be", "tuck", "stow", "store", "keep", "file", "pack", "nest",
                        "slot", "drop", "load", "house", "shelve", "leave", "locate", "situate", "station",
                        "deposit", "arrange", "lean", "prop", "bed"})
#: Verbs whose subject is the support ("the shelf supports the jar") (thesaurus of "support").
SUPPORT_VERBS = frozenset({"support", "bear", "carry", "hold", "host", "uphold", "prop", "shoulder",
                           "sustain", "underpin", "brace", "display", "present", "cushion", "seat", "accommodate"})
#: Verbs whose subject is the container ("the bin contains the card") (thesaurus of "contain").
CONTAIN_VERBS = frozenset({"contain", "house", "enclose", "hold", "store", "keep", "shelter", "harbour", "harbor",
                           "encase", "envelop", "hide", "conceal", "guard", "lock", "hoard", "stash", "cover"})
#: Words after a support-first verb that say "on top" / "inside" (grammar).
TOP_WORDS = frozenset({"top", "up", "aloft", "surface", "upside"})
INSIDE_WORDS = frozenset({"inside", "within", "interior", "in"})

# -- holding -------------------------------------------------------------------------------------

#: Verbs of grasping whose subject is the holder (thesaurus of "hold", "grasp").
GRASP_VERBS = frozenset({"hold", "grasp", "grip", "carry", "clutch", "grab", "pinch", "clasp", "wield", "tote",
                         "seize", "clench", "handle", "take", "pick", "lift", "raise", "bear", "have",
                         "nip", "squeeze", "secure", "cling", "retain", "possess"})
#: Nouns of a robot's hand, and of the robot (robotics): "the gripper holds nothing".
HAND_WORDS = frozenset({"gripper", "hand", "hands", "claw", "claws", "finger", "fingers", "jaw", "jaws", "pincer",
                        "pincers", "tong", "tongs", "effector", "grabber", "palm", "fist", "manipulator", "arm",
                        "arms", "robot", "robots", "picker", "actuator", "wrist", "cobot",
                        "droid", "android", "bot", "agent"})
#: What a hand holds things in: "in its grip", "in hand" (robotics, grammar).
GRIP_NOUNS = HAND_WORDS - {"agent", "arm", "arms", "robot", "robots", "picker", "manipulator", "cobot", "droid", "android",
                           "bot", "actuator", "wrist"} | {"grip", "grasp", "clutches", "clasp", "hold"}
#: Robot product names (robotics): a description "the left Franka arm".
ROBOT_NAMES = frozenset({"franka", "kuka", "iiwa", "xarm", "sawyer", "baxter", "kinova", "jaco", "tiago", "yumi"})
#: Adjectives of a hand that holds nothing (thesaurus of "empty", "free").
FREE_HAND_WORDS = frozenset({"empty", "free", "idle", "ready", "available", "vacant", "unoccupied", "unladen",
                             "unloaded", "unburdened", "open", "clear", "spare", "emptyhanded", "unengaged"})

# -- states of fixtures ----------------------------------------------------------------------------

#: Being open: a door, lid, hatch or drawer (thesaurus of "open").
OPEN_WORDS = frozenset({"open", "ajar", "agape", "gaping", "gape", "yawn", "unclosed", "unshut", "unlatched",
                        "unlocked", "unsealed", "unlidded", "unfastened", "opened", "unbolted", "unstoppered",
                        "uncorked", "wide"})
#: Verbs that open when said of a lid, door, flap or drawer ("the lid is raised", "pulled out").
OPENING_MOVES = frozenset({"raise", "lift", "swing", "pull", "draw", "slide", "extend", "flip", "pop", "throw",
                           "fling", "prise", "pry", "withdraw"})
#: Particles that say the move opens ("pulled out", "swung up") (grammar).
OPENING_PARTICLES = frozenset({"out", "up", "back", "wide", "aside", "apart", "outward", "forth"})
#: Being closed (thesaurus of "closed").
CLOSED_WORDS = frozenset({"close", "closed", "shut", "latch", "seal", "lock", "fasten", "secure", "stopper", "cork",
                          "bolt", "clamp", "zip", "sealed", "latched", "locked", "bolted", "lidded", "capped", "flush",
                          "bar", "barred", "shutter", "shuttered", "batten", "battened"})
#: Verbs that close when said of a lid, door, flap or drawer ("the lid is lowered", "pushed in").
CLOSING_MOVES = frozenset({"lower", "push", "slide", "drop", "retract", "fold", "press", "swing", "slam",
                           "tuck", "return", "stow"})
CLOSING_PARTICLES = frozenset({"in", "down", "home", "shut", "inward", "to", "back"})
#: The moving part of a chest (thesaurus of "lid", "door"; "drawer" is its own kind).
LID_WORDS = frozenset({"lid", "door", "hatch", "flap", "cover", "top", "hood", "gate", "shutter", "panel",
                       "trapdoor", "cap", "visor", "leaf"})
#: A drawer: a box that slides out of a carcass (thesaurus of "drawer").
DRAWER_WORDS = frozenset({"drawer", "drawers", "tray", "till", "slide", "slider", "runner", "pullout"})
#: Being switched on (thesaurus of "on", "running").
ON_STATE_WORDS = frozenset({"run", "operate", "active", "activate", "lit", "glow", "energise", "energize",
                            "live", "start", "enable", "engage", "work", "function", "hum", "buzz", "spin",
                            "shine", "beam", "blaze", "burn", "fire", "ignite", "power", "powered", "operational",
                            "operating", "alight", "illuminated", "illuminate", "running", "ablaze", "aglow",
                            "kindle", "ignited"})
#: Being switched off (thesaurus of "off", "stopped").
OFF_STATE_WORDS = frozenset({"stop", "inactive", "deactivate", "dark", "disable", "dormant", "standby", "halt",
                             "unpowered", "unlit", "extinguish", "extinguished", "dead", "cold", "idle", "paused",
                             "pause", "asleep", "offline", "disengage", "disengaged", "deactivated", "switchedoff",
                             "darken", "douse", "mute", "quench", "deenergise", "deenergize", "silent"})
#: Verbs that switch, with "on" or "off" after them ("switched on", "turned off") (thesaurus).
SWITCH_VERBS = frozenset({"switch", "turn", "power", "flick", "flip", "toggle", "click", "key", "set", "shut",
                          "start", "boot", "fire", "light", "cut", "put"})

# -- levels of vessels -------------------------------------------------------------------------------

#: Being full (thesaurus of "full").
FULL_WORDS = frozenset({"full", "fill", "brim", "brimful", "brimming", "replete", "overflow", "saturated",
                        "filled", "refill", "refilled", "soaked", "rimful", "abrim", "chockablock", "chock"})
#: Phrases of being full: "filled to the brim", "no room left" (idioms of English).
FULL_PHRASES = (("to", "the", "brim"), ("to", "the", "rim"), ("very", "rim"), ("to", "the", "top"),
                ("up", "to", "the", "neck"), ("no", "room"), ("no", "space"), ("drop", "more"),
                ("as", "much"), ("all", "the", "way", "up"))
#: Phrases of being emptied: "poured out", "drunk up" (idioms of English).
EMPTY_PHRASES = (("pour", "out"), ("poured", "out"), ("drain", "out"), ("empty", "out"), ("drunk", "up"),
                 ("drink", "up"), ("run", "dry"), ("ran", "dry"))
#: Being partly full (thesaurus of "half").
HALF_WORDS = frozenset({"half", "halfway", "partly", "partially", "part", "semi", "demi", "midway", "moderately",
                        "somewhat", "middle", "quarter", "midpoint", "mid", "partway", "midlevel"})
#: Prefixes that make a word "half ..." ("semifull", "demifull", "halffilled") (grammar).
HALF_PREFIXES = ("half", "semi", "demi", "mid", "part")
#: Being empty (thesaurus of "empty"): of a spot, a container or a vessel.
EMPTY_WORDS = frozenset({"empty", "vacant", "vacate", "unoccupied", "bare", "void", "dry", "drained", "unfilled",
                         "hollow", "emptied", "untenanted", "deserted", "blank", "clean", "clear", "free", "available",
                         "unused", "unloaded", "parched", "exhausted"})
#: Being occupied: the opposite of empty (thesaurus of "occupied").
OCCUPIED_WORDS = frozenset({"occupied", "occupy", "taken", "filled", "inuse"})
#: Being clear: nothing stacked on top (thesaurus of "clear"; the blocks world's word).
CLEAR_WORDS = frozenset({"clear", "free", "uncovered", "unobstructed", "unstacked", "exposed", "bare", "open",
                         "uppermost", "topmost", "uncluttered"})
#: What a vessel holds (thesaurus of "liquid"): a description "a jug of cream", "full of water".
LIQUID_WORDS = frozenset({"liquid", "water", "fluid", "juice", "milk", "cream", "tea", "coffee", "wine", "beer",
                          "soup", "broth", "oil", "sauce", "syrup", "solution", "buffer", "reagent", "ink",
                          "liquor", "spirit", "brine", "vinegar", "nectar", "honey", "paint", "sand", "grain",
                          "rice", "powder", "flour", "sugar", "salt", "seed", "seeds", "beads", "content",
                          "contents", "drink", "beverage", "potion", "lemonade", "soda", "sake", "dye", "resin"})

# -- kinds of things -------------------------------------------------------------------------------------

#: A surface things stand on (thesaurus of "table", "shelf").
SURFACE_WORDS = frozenset({"table", "surface", "shelf", "counter", "desk", "bench", "workbench", "board", "ledge",
                           "worktop", "countertop", "tabletop", "stand", "plinth", "pedestal", "platform", "stage",
                           "floor", "ground", "deck", "bar", "sideboard", "dresser", "cart", "trolley", "pallet",
                           "conveyor", "belt", "rack", "mantel", "mantelpiece", "sill", "windowsill", "podium",
                           "island", "top", "slab", "base", "dais", "altar", "trestle", "easel", "stool"})
#: A marked spot for one thing (thesaurus of "place", "spot").
PLACE_WORDS = frozenset({"place", "spot", "area", "region", "zone", "slot", "mat", "coaster", "target", "mark",
                         "marker", "square", "pad", "station", "position", "location", "bay", "berth",
                         "dock", "socket", "seat", "niche", "nest", "point", "site", "post", "field",
                         "tile", "patch", "footprint", "outline", "circle", "cross", "pigeonhole", "cubby",
                         "compartment", "holder", "pocket"})
#: A container things go in (thesaurus of "box", "container").
BOX_WORDS = frozenset({"box", "container", "bin", "basket", "crate", "carton", "tub", "tote", "case", "chest",
                       "trunk", "coffer", "canister", "tin", "jar", "bag", "sack", "pouch",
                       "hamper", "bucket", "pail", "bowl", "dish", "pot", "vessel", "receptacle", "drawer",
                       "locker", "safe", "vault", "cupboard", "cabinet", "closet", "wardrobe", "fridge",
                       "refrigerator", "freezer", "cooler", "oven", "microwave", "kiln", "furnace", "cage", "hutch",
                       "coop", "hopper", "chute", "compartment", "cubby", "hive", "vat", "tank", "pocket"})
#: A container closed by a door (thesaurus of "cupboard").
CHEST_WORDS = frozenset({"fridge", "refrigerator", "freezer", "cooler", "cabinet", "cupboard", "wardrobe", "locker",
                         "safe", "closet", "vault", "strongbox", "hutch", "armoire"})
#: A vessel for liquid (thesaurus of "vessel").
VESSEL_WORDS = frozenset({"cup", "bottle", "glass", "mug", "jug", "vessel", "pitcher", "kettle", "flask", "beaker",
                          "carafe", "decanter", "tumbler", "teapot", "teacup", "goblet", "chalice", "vial", "phial",
                          "ewer", "urn", "tankard", "stein", "flagon", "cruet", "canteen", "thermos", "can",
                          "watering", "bowl", "ladle", "measure", "cylinder", "tube", "pipette"})
#: Things that switch (thesaurus of "device"): a light, a radio.
DEVICE_WORDS = frozenset({"light", "lamp", "radio", "switch", "button", "tv", "television", "fan", "heater",
                          "machine", "device", "appliance", "motor", "engine", "pump", "monitor", "screen",
                          "speaker", "stove", "burner", "torch", "bulb", "lantern", "kettle"})
#: Appliances with a door and a switch (thesaurus of "appliance").
APPLIANCE_WORDS = frozenset({"oven", "microwave", "dishwasher", "toaster", "kiln", "furnace", "washer", "dryer",
                             "autoclave", "incubator", "centrifuge", "steriliser", "sterilizer"})
#: What makes a box too big for one hand (thesaurus of "big").
BIG_WORDS = frozenset({"big", "large", "heavy", "huge", "bulky", "massive", "giant", "oversized", "wide", "broad",
                       "hefty", "weighty", "enormous", "two", "both"})
#: What makes a thing smaller than the nominal item (thesaurus of "tiny").
TINY_WORDS = frozenset({"tiny", "miniature", "minute", "wee", "minuscule", "teeny"})
#: What makes a thing small (thesaurus of "small").
SMALL_WORDS = frozenset({"small", "tiny", "little", "mini", "miniature", "minute", "petite", "wee", "compact",
                         "diminutive", "dainty"})
#: What makes a vessel tall or squat (thesaurus of "tall").
TALL_WORDS = frozenset({"tall", "high", "long", "slender", "narrow"})
SQUAT_WORDS = frozenset({"squat", "short", "low", "shallow", "flat", "stubby", "wide"})
#: Sides (grammar).
LEFT_WORDS = frozenset({"left", "port", "west", "sinister"})
RIGHT_WORDS = frozenset({"right", "starboard", "east", "dexter"})
CENTRE_WORDS = frozenset({"centre", "center", "middle", "central", "between", "midst"})
#: Colours a description may name (grammar of colour): see :data:`cabto.scene.geometry.COLOURS`.
