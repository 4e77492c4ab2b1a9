# Written as a held-out corpus by a helper that had not read src/; the reader was then
# changed after its failures were read (it measured 79 % on the reader of f055f99), so it
# is development data now.
- name: "P"
  args: [quill, blotter]
  arms: []
  meaning: "quill on blotter"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [ingot, anvil]
  arms: []
  meaning: "ingot resting on anvil"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [falcon, cadge]
  arms: []
  meaning: "falcon perched on cadge"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [sapling, gueridon]
  arms: []
  meaning: "sapling atop gueridon"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [tabouret, tomme]
  arms: []
  meaning: "tabouret beneath tomme"
  role: "on"
  order: reversed
  negated: false
  style: terse
- name: "P"
  args: [astrolabe, escritoire]
  arms: []
  meaning: "astrolabe set down on escritoire"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [automaton, lectern]
  arms: [automaton]
  meaning: "automaton stationed at lectern"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [tomme, baize]
  arms: []
  meaning: "the tomme has been sitting on the green baize since morning"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [kestrel, gauntlet]
  arms: []
  meaning: "the kestrel is perched calmly upon the falconer's gauntlet"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [astrolabe, chart]
  arms: []
  meaning: "the astrolabe lies flat across the unrolled chart"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [parison, marver]
  arms: []
  meaning: "the hot parison was rolled onto the marver, where it now lies"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [violin, cradle]
  arms: []
  meaning: "the unfinished violin lies face-down on the felt-lined cradle"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [automaton, lectern]
  arms: [automaton]
  meaning: "the automaton stands at the lectern and does its work there"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [juniper, credenza]
  arms: []
  meaning: "the juniper's shallow pot stands on the credenza"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [billet, billet]
  arms: []
  meaning: "the first billet is stacked directly on top of the second billet"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [golem, bureau]
  arms: [golem]
  meaning: "the golem is positioned in front of the bureau, ready to work at it"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [blotter, quill]
  arms: []
  meaning: "the blotter supports the quill"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [anvil, ingot]
  arms: []
  meaning: "the anvil bears the ingot on its face"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [gauntlet, merlin]
  arms: []
  meaning: "the gauntlet has the merlin perched on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [credenza, flacon]
  arms: []
  meaning: "the credenza is where the flacon stands"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [marver, gob]
  arms: []
  meaning: "on the marver lies the gob"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [lectern, folio]
  arms: []
  meaning: "the lectern props up the folio"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [corbel, bell]
  arms: []
  meaning: "the corbel carries the weight of the little bell sitting on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [tansu, bonsai]
  arms: []
  meaning: "the tansu's top is home to the bonsai"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [lectern, servo]
  arms: [servo]
  meaning: "the lectern is the servo's station; the servo works at it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [cadge, eyass]
  arms: []
  meaning: "the cadge has the eyass sitting on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [baize, truckle]
  arms: []
  meaning: "the baize beneath the truckle keeps the cheese off the bare wood"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [gueridon, porringer]
  arms: []
  meaning: "upon the gueridon sits the porringer"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [sextant, escritoire]
  arms: []
  meaning: "the sextant is supported by the escritoire"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [pyx, credence]
  arms: []
  meaning: "the pyx has been set down on the credence"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [ottoman, tureen]
  arms: []
  meaning: "the ottoman is occupied by the tureen"
  role: "on"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [cloche, trivet]
  arms: []
  meaning: "the cloche has been placed upon the trivet"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [chart, dividers]
  arms: []
  meaning: "the chart is weighed down by the dividers lying across it"
  role: "on"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [mortar, lowboy]
  arms: []
  meaning: "the mortar is held up by the lowboy it stands on"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [gouge, caul]
  arms: []
  meaning: "the gouge does not rest on the caul"
  role: "on"
  order: normal
  negated: true
  style: negated
- name: "P"
  args: [gueridon, carboy]
  arms: []
  meaning: "the gueridon does not have the carboy on it"
  role: "on"
  order: reversed
  negated: true
  style: negated
- name: "P"
  args: [falcon, roost]
  arms: []
  meaning: "the falcon is no longer perched on the roost"
  role: "on"
  order: normal
  negated: true
  style: negated
- name: "P"
  args: [ledger, davenport]
  arms: []
  meaning: "the ledger isn't lying on the davenport"
  role: "on"
  order: normal
  negated: true
  style: negated
- name: QuillOnBlotter
  args: [quill, blotter]
  arms: []
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: ingot_sitting_on_anvil
  args: [ingot, anvil]
  arms: []
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: FalconPerchedOnGauntlet
  args: [falcon, gauntlet]
  arms: []
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: marver_supporting_gob
  args: [marver, gob]
  arms: []
  meaning: ""
  role: "on"
  order: reversed
  negated: false
  style: name_only
- name: OttomanCrownedWithTureen
  args: [ottoman, tureen]
  arms: []
  meaning: ""
  role: "on"
  order: reversed
  negated: false
  style: name_only
- name: servo_stationed_at_lectern
  args: [servo, lectern]
  arms: [servo]
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: KestrelNotOnRoost
  args: [kestrel, roost]
  arms: []
  meaning: ""
  role: "on"
  order: normal
  negated: true
  style: name_only
- name: "P"
  args: [jess, creel]
  arms: []
  meaning: "jess in creel"
  role: "in"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [gob, annealer]
  arms: []
  meaning: "gob inside annealer"
  role: "in"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [pyx, aumbry]
  arms: []
  meaning: "pyx within aumbry"
  role: "in"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [cassone, vellum]
  arms: []
  meaning: "cassone holding vellum"
  role: "in"
  order: reversed
  negated: false
  style: terse
- name: "P"
  args: [scroll, reliquary]
  arms: []
  meaning: "scroll stowed in reliquary"
  role: "in"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [tincture, ambry]
  arms: []
  meaning: "the tincture sits tucked away inside the ambry"
  role: "in"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [curd, hoop]
  arms: []
  meaning: "the fresh curd is packed into the cheese hoop"
  role: "in"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [quill, escritoire]
  arms: []
  meaning: "the quill is stored in one of the escritoire's drawers"
  role: "in"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [rufter, pannier]
  arms: []
  meaning: "the falcon's rufter hood lies at the bottom of the pannier"
  role: "in"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [awl, tansu]
  arms: []
  meaning: "the awl is kept in the tansu's little drawer"
  role: "in"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [ingot, crucible]
  arms: []
  meaning: "the ingot is melting down inside the crucible"
  role: "in"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [parison, lehr]
  arms: []
  meaning: "the finished parison was slid into the lehr to cool and is still there"
  role: "in"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [creel, jess]
  arms: []
  meaning: "the creel contains the jess"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [aumbry, ciborium]
  arms: []
  meaning: "the aumbry houses the ciborium"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [cassone, vellum]
  arms: []
  meaning: "the cassone has the vellum inside it"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [lehr, parison]
  arms: []
  meaning: "the lehr encloses the parison"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [pannier, lure]
  arms: []
  meaning: "the pannier carries the lure within it"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [reliquary, scroll]
  arms: []
  meaning: "the reliquary keeps the scroll safely inside"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [escritoire, ledger]
  arms: []
  meaning: "in the escritoire's drawer is the ledger"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [crucible, frit]
  arms: []
  meaning: "the crucible is holding the frit"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [vitrine, monstrance]
  arms: []
  meaning: "behind the vitrine's glass stands the monstrance"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [scroll, reliquary]
  arms: []
  meaning: "the scroll is enclosed by the reliquary"
  role: "in"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [nestbox, pigeon]
  arms: []
  meaning: "the nestbox is occupied by the pigeon"
  role: "in"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [musk, cassone]
  arms: []
  meaning: "the musk has been locked away in the cassone"
  role: "in"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [thimble, commode]
  arms: []
  meaning: "the thimble was put away into the commode"
  role: "in"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [gouge, tansu]
  arms: []
  meaning: "the gouge is not inside the tansu"
  role: "in"
  order: normal
  negated: true
  style: negated
- name: "P"
  args: [annealer, gob]
  arms: []
  meaning: "the annealer contains no gob"
  role: "in"
  order: reversed
  negated: true
  style: negated
- name: "P"
  args: [quill, creel]
  arms: []
  meaning: "the quill is nowhere in the creel"
  role: "in"
  order: normal
  negated: true
  style: negated
- name: "P"
  args: [ambry, tincture]
  arms: []
  meaning: "the ambry doesn't have the tincture in it"
  role: "in"
  order: reversed
  negated: true
  style: negated
- name: JessInCreel
  args: [jess, creel]
  arms: []
  meaning: ""
  role: "in"
  order: normal
  negated: false
  style: name_only
- name: GobEnclosedInAnnealer
  args: [gob, annealer]
  arms: []
  meaning: ""
  role: "in"
  order: normal
  negated: false
  style: name_only
- name: scroll_encased_in_reliquary
  args: [scroll, reliquary]
  arms: []
  meaning: ""
  role: "in"
  order: normal
  negated: false
  style: name_only
- name: AumbryHousingPyx
  args: [aumbry, pyx]
  arms: []
  meaning: ""
  role: "in"
  order: reversed
  negated: false
  style: name_only
- name: ledger_tucked_into_escritoire
  args: [ledger, escritoire]
  arms: []
  meaning: ""
  role: "in"
  order: normal
  negated: false
  style: name_only
- name: VellumStashedInCassone
  args: [vellum, cassone]
  arms: []
  meaning: ""
  role: "in"
  order: normal
  negated: false
  style: name_only
- name: "P"
  args: [talon, jess]
  arms: [talon]
  meaning: "talon grasps jess"
  role: "holding"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [bodkin]
  arms: []
  meaning: "bodkin in hand"
  role: "holding"
  negated: false
  style: terse
- name: "P"
  args: [nipper, quill]
  arms: [nipper]
  meaning: "nipper gripping quill"
  role: "holding"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [punty]
  arms: []
  meaning: "punty held"
  role: "holding"
  negated: false
  style: terse
- name: "P"
  args: [golem, ingot]
  arms: [golem]
  meaning: "golem carrying ingot"
  role: "holding"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [mitt, lure]
  arms: [mitt]
  meaning: "the mitt has firmly grasped the lure"
  role: "holding"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [forceps, pebble]
  arms: [forceps]
  meaning: "the forceps are pinching the pebble between their jaws"
  role: "holding"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [burnisher]
  arms: []
  meaning: "the robot is carrying the burnisher"
  role: "holding"
  negated: false
  style: sentence
- name: "P"
  args: [golem, clapper]
  arms: [golem]
  meaning: "the golem clutched the clapper and is still gripping it"
  role: "holding"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [tincture]
  arms: []
  meaning: "the gripper holds the tincture bottle"
  role: "holding"
  negated: false
  style: sentence
- name: "P"
  args: [grapple, stave]
  arms: [grapple]
  meaning: "the grapple is carrying the stave"
  role: "holding"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [chela, swivel]
  arms: [chela]
  meaning: "the chela has the swivel in its grip"
  role: "holding"
  order: normal
  negated: false
  style: support_first
- name: "P"
  args: [tentacle, bobbin]
  arms: [tentacle]
  meaning: "in the tentacle's grasp is the bobbin"
  role: "holding"
  order: normal
  negated: false
  style: support_first
- name: "P"
  args: [shuttle, automaton]
  arms: [automaton]
  meaning: "the shuttle is in the automaton's hand"
  role: "holding"
  order: reversed
  negated: false
  style: sentence
- name: "P"
  args: [jess, talon]
  arms: [talon]
  meaning: "the jess is held by the talon"
  role: "holding"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [vellum, pliers]
  arms: [pliers]
  meaning: "the vellum is gripped by the pliers"
  role: "holding"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [pestle, paw]
  arms: [paw]
  meaning: "the pestle has been picked up by the paw and is held there"
  role: "holding"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [gnomon, pinion]
  arms: [pinion]
  meaning: "the gnomon is clasped by the pinion"
  role: "holding"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [leash]
  arms: []
  meaning: "the leash is being carried by the robot"
  role: "holding"
  negated: false
  style: passive
- name: "P"
  args: [spool, servo]
  arms: [servo]
  meaning: "the spool is grasped by the servo"
  role: "holding"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [thimble]
  arms: []
  meaning: "the thimble has been picked up and is held aloft"
  role: "holding"
  negated: false
  style: passive
- name: "P"
  args: [reel, crook]
  arms: [crook]
  meaning: "the reel is being carried by the crook"
  role: "holding"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [crook, dram]
  arms: [crook]
  meaning: "the crook is not holding the dram"
  role: "holding"
  order: normal
  negated: true
  style: negated
- name: "P"
  args: [graver]
  arms: []
  meaning: "the graver is not held"
  role: "holding"
  negated: true
  style: negated
- name: "P"
  args: [loupe, limb]
  arms: [limb]
  meaning: "the loupe is not grasped by the limb"
  role: "holding"
  order: reversed
  negated: true
  style: negated
- name: "P"
  args: [mitt, hank]
  arms: [mitt]
  meaning: "the mitt no longer grips the hank"
  role: "holding"
  order: normal
  negated: true
  style: negated
- name: TalonClutchingJess
  args: [talon, jess]
  arms: [talon]
  meaning: ""
  role: "holding"
  order: normal
  negated: false
  style: name_only
- name: nipper_clasping_quill
  args: [nipper, quill]
  arms: [nipper]
  meaning: ""
  role: "holding"
  order: normal
  negated: false
  style: name_only
- name: ForcepsWieldingBurin
  args: [forceps, burin]
  arms: [forceps]
  meaning: ""
  role: "holding"
  order: normal
  negated: false
  style: name_only
- name: vellum_gripped_by_pliers
  args: [vellum, pliers]
  arms: [pliers]
  meaning: ""
  role: "holding"
  order: reversed
  negated: false
  style: name_only
- name: punty_clutched
  args: [punty]
  arms: []
  meaning: ""
  role: "holding"
  negated: false
  style: name_only
- name: SpoolHeftedByServo
  args: [spool, servo]
  arms: [servo]
  meaning: ""
  role: "holding"
  order: reversed
  negated: false
  style: name_only
- name: "P"
  args: []
  arms: []
  meaning: "gripper free"
  role: "handempty"
  negated: false
  style: terse
- name: "P"
  args: [talon]
  arms: [talon]
  meaning: "talon empty"
  role: "handempty"
  negated: false
  style: terse
- name: "P"
  args: []
  arms: []
  meaning: "hand vacant"
  role: "handempty"
  negated: false
  style: terse
- name: "P"
  args: [mitt]
  arms: [mitt]
  meaning: "mitt idle, nothing held"
  role: "handempty"
  negated: false
  style: terse
- name: "P"
  args: []
  arms: []
  meaning: "the robot's hand currently carries nothing at all"
  role: "handempty"
  negated: false
  style: sentence
- name: "P"
  args: [nipper]
  arms: [nipper]
  meaning: "the nipper has let go of everything it was gripping"
  role: "handempty"
  negated: false
  style: sentence
- name: "P"
  args: []
  arms: []
  meaning: "the gripper's fingers are spread apart around empty air"
  role: "handempty"
  negated: false
  style: sentence
- name: "P"
  args: [golem]
  arms: [golem]
  meaning: "the golem's hand is entirely free"
  role: "handempty"
  negated: false
  style: sentence
- name: "P"
  args: []
  arms: []
  meaning: "nothing is being held by the gripper"
  role: "handempty"
  negated: false
  style: passive
- name: "P"
  args: [forceps]
  arms: [forceps]
  meaning: "nothing is gripped by the forceps"
  role: "handempty"
  negated: false
  style: passive
- name: "P"
  args: [pliers]
  arms: [pliers]
  meaning: "no object is carried by the pliers"
  role: "handempty"
  negated: false
  style: passive
- name: "P"
  args: []
  arms: []
  meaning: "the gripper is not holding anything"
  role: "handempty"
  negated: false
  style: negated
- name: "P"
  args: [chela]
  arms: [chela]
  meaning: "the chela grasps no object"
  role: "handempty"
  negated: false
  style: negated
- name: "P"
  args: [tentacle]
  arms: [tentacle]
  meaning: "the tentacle holds nothing"
  role: "handempty"
  negated: false
  style: negated
- name: "P"
  args: []
  arms: []
  meaning: "the end effector is without a load"
  role: "handempty"
  negated: false
  style: negated
- name: "P"
  args: [paw]
  arms: [paw]
  meaning: "the paw is not empty"
  role: "handempty"
  negated: true
  style: negated
- name: "P"
  args: [servo]
  arms: [servo]
  meaning: "the servo isn't gripping anything"
  role: "handempty"
  negated: false
  style: negated
- name: "P"
  args: []
  arms: []
  meaning: "there is nothing in the robot's grasp"
  role: "handempty"
  negated: false
  style: negated
- name: talon_unencumbered
  args: [talon]
  arms: [talon]
  meaning: ""
  role: "handempty"
  negated: false
  style: name_only
- name: MittUnclenched
  args: [mitt]
  arms: [mitt]
  meaning: ""
  role: "handempty"
  negated: false
  style: name_only
- name: forceps_ungripped
  args: [forceps]
  arms: [forceps]
  meaning: ""
  role: "handempty"
  negated: false
  style: name_only
- name: ChelaGraspless
  args: [chela]
  arms: [chela]
  meaning: ""
  role: "handempty"
  negated: false
  style: name_only
- name: ClutchingZilch
  args: []
  arms: []
  meaning: ""
  role: "handempty"
  negated: false
  style: name_only
- name: "P"
  args: [ingot]
  arms: []
  meaning: "ingot clear on top"
  role: "clear"
  negated: false
  style: terse
- name: "P"
  args: [truckle]
  arms: []
  meaning: "nothing atop truckle"
  role: "clear"
  negated: false
  style: terse
- name: "P"
  args: [millstone]
  arms: []
  meaning: "millstone top free"
  role: "clear"
  negated: false
  style: terse
- name: "P"
  args: [almanac]
  arms: []
  meaning: "top of almanac unobstructed"
  role: "clear"
  negated: false
  style: terse
- name: "P"
  args: [tomme]
  arms: []
  meaning: "no other cheese has been stacked on the tomme"
  role: "clear"
  negated: false
  style: sentence
- name: "P"
  args: [ledger]
  arms: []
  meaning: "the ledger is the uppermost volume of its pile"
  role: "clear"
  negated: false
  style: sentence
- name: "P"
  args: [quern]
  arms: []
  meaning: "the quern's upper face is free for another stone to be stacked"
  role: "clear"
  negated: false
  style: sentence
- name: "P"
  args: [hogshead]
  arms: []
  meaning: "the hogshead has nothing stacked on its head"
  role: "clear"
  negated: false
  style: support_first
- name: "P"
  args: [billet]
  arms: []
  meaning: "the billet sits at the top of its stack with nothing resting on it"
  role: "clear"
  negated: false
  style: sentence
- name: "P"
  args: [ingot]
  arms: []
  meaning: "the ingot's upper face carries nothing"
  role: "clear"
  negated: false
  style: support_first
- name: "P"
  args: [stave]
  arms: []
  meaning: "on top of the stave, nothing has been piled"
  role: "clear"
  negated: false
  style: support_first
- name: "P"
  args: [daybook]
  arms: []
  meaning: "atop the daybook lies nothing at all"
  role: "clear"
  negated: false
  style: support_first
- name: "P"
  args: [folio]
  arms: []
  meaning: "the folio is not covered by anything stacked on it"
  role: "clear"
  negated: false
  style: passive
- name: "P"
  args: [cask]
  arms: []
  meaning: "the cask has been left with nothing stacked on it"
  role: "clear"
  negated: false
  style: passive
- name: "P"
  args: [logbook]
  arms: []
  meaning: "the logbook is topped by nothing"
  role: "clear"
  negated: false
  style: passive
- name: "P"
  args: [paver]
  arms: []
  meaning: "the paver has been uncovered: the paver above it was lifted away"
  role: "clear"
  negated: false
  style: passive
- name: "P"
  args: [truckle]
  arms: []
  meaning: "no truckle sits on this truckle"
  role: "clear"
  negated: false
  style: negated
- name: "P"
  args: [millstone]
  arms: []
  meaning: "something is stacked on the millstone"
  role: "clear"
  negated: true
  style: negated
- name: "P"
  args: [ingot]
  arms: []
  meaning: "the ingot is not clear; another ingot lies on it"
  role: "clear"
  negated: true
  style: negated
- name: "P"
  args: [tomme]
  arms: []
  meaning: "there isn't anything piled on the tomme"
  role: "clear"
  negated: false
  style: negated
- name: "P"
  args: [almanac]
  arms: []
  meaning: "the almanac has no book on top of it"
  role: "clear"
  negated: false
  style: negated
- name: IngotUncluttered
  args: [ingot]
  arms: []
  meaning: ""
  role: "clear"
  negated: false
  style: name_only
- name: truckle_topmost
  args: [truckle]
  arms: []
  meaning: ""
  role: "clear"
  negated: false
  style: name_only
- name: LedgerUppermost
  args: [ledger]
  arms: []
  meaning: ""
  role: "clear"
  negated: false
  style: name_only
- name: billet_uncrowned
  args: [billet]
  arms: []
  meaning: ""
  role: "clear"
  negated: false
  style: name_only
- name: StaveUnsurmounted
  args: [stave]
  arms: []
  meaning: ""
  role: "clear"
  negated: false
  style: name_only
- name: paver_unburied
  args: [paver]
  arms: []
  meaning: ""
  role: "clear"
  negated: false
  style: name_only
- name: "P"
  args: [doily]
  arms: []
  meaning: "doily bare"
  role: "empty"
  negated: false
  style: terse
- name: "P"
  args: [creel]
  arms: []
  meaning: "creel empty"
  role: "empty"
  negated: false
  style: terse
- name: "P"
  args: [noggin]
  arms: []
  meaning: "noggin dry"
  role: "empty"
  negated: false
  style: terse
- name: "P"
  args: [alcove]
  arms: []
  meaning: "alcove vacant"
  role: "empty"
  negated: false
  style: terse
- name: "P"
  args: [cubbyhole]
  arms: []
  meaning: "the cubbyhole has nothing lying in it"
  role: "empty"
  negated: false
  style: support_first
- name: "P"
  args: [firkin]
  arms: []
  meaning: "the firkin has been drained of every drop of ale"
  role: "empty"
  negated: false
  style: sentence
- name: "P"
  args: [trivet]
  arms: []
  meaning: "the trivet is free, with no pot standing on it"
  role: "empty"
  negated: false
  style: support_first
- name: "P"
  args: [porringer]
  arms: []
  meaning: "the porringer holds no liquid at all"
  role: "empty"
  negated: false
  style: sentence
- name: "P"
  args: [stall]
  arms: []
  meaning: "on the stall there is nothing"
  role: "empty"
  negated: false
  style: support_first
- name: "P"
  args: [pannier]
  arms: []
  meaning: "inside the pannier, nothing"
  role: "empty"
  negated: false
  style: support_first
- name: "P"
  args: [doily]
  arms: []
  meaning: "the doily bears no object"
  role: "empty"
  negated: false
  style: support_first
- name: "P"
  args: [crucible]
  arms: []
  meaning: "the crucible has been emptied out"
  role: "empty"
  negated: false
  style: passive
- name: "P"
  args: [alcove]
  arms: []
  meaning: "the alcove is occupied by nothing"
  role: "empty"
  negated: false
  style: passive
- name: "P"
  args: [cruse]
  arms: []
  meaning: "the cruse has been poured out completely"
  role: "empty"
  negated: false
  style: passive
- name: "P"
  args: [reliquary]
  arms: []
  meaning: "the reliquary has been cleared of everything it held"
  role: "empty"
  negated: false
  style: passive
- name: "P"
  args: [cassone]
  arms: []
  meaning: "the cassone does not contain anything"
  role: "empty"
  negated: false
  style: negated
- name: "P"
  args: [cradle]
  arms: []
  meaning: "nothing lies in the cradle"
  role: "empty"
  negated: false
  style: negated
- name: "P"
  args: [carboy]
  arms: []
  meaning: "the carboy is not empty"
  role: "empty"
  negated: true
  style: negated
- name: "P"
  args: [annealer]
  arms: []
  meaning: "the annealer isn't empty: a gob is inside"
  role: "empty"
  negated: true
  style: negated
- name: "P"
  args: [tureen]
  arms: []
  meaning: "there is no soup left in the tureen"
  role: "empty"
  negated: false
  style: negated
- name: "P"
  args: [reliquary]
  arms: []
  meaning: "the reliquary contains nothing whatsoever"
  role: "empty"
  negated: false
  style: negated
- name: "P"
  args: [gueridon]
  arms: []
  meaning: "no thing stands on the gueridon"
  role: "empty"
  negated: false
  style: negated
- name: DoilyVacated
  args: [doily]
  arms: []
  meaning: ""
  role: "empty"
  negated: false
  style: name_only
- name: creel_bereft_of_cargo
  args: [creel]
  arms: []
  meaning: ""
  role: "empty"
  negated: false
  style: name_only
- name: NogginQuaffed
  args: [noggin]
  arms: []
  meaning: ""
  role: "empty"
  negated: false
  style: name_only
- name: alcove_vacated
  args: [alcove]
  arms: []
  meaning: ""
  role: "empty"
  negated: false
  style: name_only
- name: TureenScraped
  args: [tureen]
  arms: []
  meaning: ""
  role: "empty"
  negated: false
  style: name_only
- name: "P"
  args: [demijohn]
  arms: []
  meaning: "demijohn full"
  role: "full"
  negated: false
  style: terse
- name: "P"
  args: [carboy]
  arms: []
  meaning: "carboy brimming"
  role: "full"
  negated: false
  style: terse
- name: "P"
  args: [growler]
  arms: []
  meaning: "growler topped up"
  role: "full"
  negated: false
  style: terse
- name: "P"
  args: [flacon]
  arms: []
  meaning: "flacon full of perfume"
  role: "full"
  negated: false
  style: terse
- name: "P"
  args: [firkin]
  arms: []
  meaning: "the firkin is filled to the brim with ale"
  role: "full"
  negated: false
  style: sentence
- name: "P"
  args: [amphora]
  arms: []
  meaning: "the amphora holds as much oil as it possibly can"
  role: "full"
  negated: false
  style: sentence
- name: "P"
  args: [cruse]
  arms: []
  meaning: "the cruse is completely full of lamp oil"
  role: "full"
  negated: false
  style: sentence
- name: "P"
  args: [noggin]
  arms: []
  meaning: "the noggin's milk reaches the very rim"
  role: "full"
  negated: false
  style: sentence
- name: "P"
  args: [carboy]
  arms: []
  meaning: "in the carboy, water reaches right up to the neck"
  role: "full"
  negated: false
  style: support_first
- name: "P"
  args: [demijohn]
  arms: []
  meaning: "the demijohn has been filled completely with cider"
  role: "full"
  negated: false
  style: passive
- name: "P"
  args: [flacon]
  arms: []
  meaning: "the flacon was topped up and is now full"
  role: "full"
  negated: false
  style: passive
- name: "P"
  args: [samovar]
  arms: []
  meaning: "the samovar has been filled right up"
  role: "full"
  negated: false
  style: passive
- name: "P"
  args: [pipkin]
  arms: []
  meaning: "the pipkin is filled up with broth"
  role: "full"
  negated: false
  style: passive
- name: "P"
  args: [growler]
  arms: []
  meaning: "the growler is not full"
  role: "full"
  negated: true
  style: negated
- name: "P"
  args: [amphora]
  arms: []
  meaning: "the amphora has no room left for more wine"
  role: "full"
  negated: false
  style: negated
- name: "P"
  args: [firkin]
  arms: []
  meaning: "the firkin isn't full"
  role: "full"
  negated: true
  style: negated
- name: "P"
  args: [cruse]
  arms: []
  meaning: "not a drop more would fit in the cruse"
  role: "full"
  negated: false
  style: negated
- name: demijohn_brimmed
  args: [demijohn]
  arms: []
  meaning: ""
  role: "full"
  negated: false
  style: name_only
- name: CarboyOverflowing
  args: [carboy]
  arms: []
  meaning: ""
  role: "full"
  negated: false
  style: name_only
- name: FirkinAbrim
  args: [firkin]
  arms: []
  meaning: ""
  role: "full"
  negated: false
  style: name_only
- name: growler_rimful
  args: [growler]
  arms: []
  meaning: ""
  role: "full"
  negated: false
  style: name_only
- name: AmphoraChockablock
  args: [amphora]
  arms: []
  meaning: ""
  role: "full"
  negated: false
  style: name_only
- name: "P"
  args: [noggin]
  arms: []
  meaning: "noggin half full"
  role: "halffull"
  negated: false
  style: terse
- name: "P"
  args: [flacon]
  arms: []
  meaning: "flacon half filled"
  role: "halffull"
  negated: false
  style: terse
- name: "P"
  args: [carboy]
  arms: []
  meaning: "carboy partly filled"
  role: "halffull"
  negated: false
  style: terse
- name: "P"
  args: [ramekin]
  arms: []
  meaning: "ramekin filled halfway up"
  role: "halffull"
  negated: false
  style: terse
- name: "P"
  args: [porringer]
  arms: []
  meaning: "the porringer holds about half of what it can take"
  role: "halffull"
  negated: false
  style: sentence
- name: "P"
  args: [growler]
  arms: []
  meaning: "the growler is filled roughly to its middle"
  role: "halffull"
  negated: false
  style: sentence
- name: "P"
  args: [pipkin]
  arms: []
  meaning: "the pipkin is partway full of broth"
  role: "halffull"
  negated: false
  style: sentence
- name: "P"
  args: [firkin]
  arms: []
  meaning: "the firkin contains some ale, about half its capacity"
  role: "halffull"
  negated: false
  style: sentence
- name: "P"
  args: [cruse]
  arms: []
  meaning: "the cruse now has some oil in it, but only up to the middle"
  role: "halffull"
  negated: false
  style: sentence
- name: "P"
  args: [cruse]
  arms: []
  meaning: "in the cruse sits a half measure of oil"
  role: "halffull"
  negated: false
  style: support_first
- name: "P"
  args: [noggin]
  arms: []
  meaning: "the noggin has been half filled with milk"
  role: "halffull"
  negated: false
  style: passive
- name: "P"
  args: [demijohn]
  arms: []
  meaning: "the demijohn has been filled to about half"
  role: "halffull"
  negated: false
  style: passive
- name: "P"
  args: [tureen]
  arms: []
  meaning: "the tureen has been partly filled with broth"
  role: "halffull"
  negated: false
  style: passive
- name: "P"
  args: [amphora]
  arms: []
  meaning: "the amphora is neither empty nor full: it holds some wine"
  role: "halffull"
  negated: false
  style: negated
- name: "P"
  args: [flacon]
  arms: []
  meaning: "the flacon is not half full"
  role: "halffull"
  negated: true
  style: negated
- name: "P"
  args: [growler]
  arms: []
  meaning: "the growler is only partly full, not up to the brim"
  role: "halffull"
  negated: false
  style: negated
- name: NogginSemifull
  args: [noggin]
  arms: []
  meaning: ""
  role: "halffull"
  negated: false
  style: name_only
- name: flacon_halffilled
  args: [flacon]
  arms: []
  meaning: ""
  role: "halffull"
  negated: false
  style: name_only
- name: PipkinDemifull
  args: [pipkin]
  arms: []
  meaning: ""
  role: "halffull"
  negated: false
  style: name_only
- name: porringer_midlevel
  args: [porringer]
  arms: []
  meaning: ""
  role: "halffull"
  negated: false
  style: name_only
- name: "P"
  args: [wicket]
  arms: []
  meaning: "wicket open"
  role: "open"
  negated: false
  style: terse
- name: "P"
  args: [vitrine]
  arms: []
  meaning: "vitrine door ajar"
  role: "open"
  negated: false
  style: terse
- name: "P"
  args: [reliquary]
  arms: []
  meaning: "reliquary lid up"
  role: "open"
  negated: false
  style: terse
- name: "P"
  args: [lehr]
  arms: []
  meaning: "lehr door raised"
  role: "open"
  negated: false
  style: terse
- name: "P"
  args: [porthole]
  arms: []
  meaning: "porthole unlatched"
  role: "open"
  negated: false
  style: terse
- name: "P"
  args: [aumbry]
  arms: []
  meaning: "the aumbry's little door has been swung wide"
  role: "open"
  negated: false
  style: sentence
- name: "P"
  args: [cassone]
  arms: []
  meaning: "the cassone's heavy lid stands propped up"
  role: "open"
  negated: false
  style: sentence
- name: "P"
  args: [escritoire]
  arms: []
  meaning: "the escritoire's fall-front is lowered so that its compartments can be reached"
  role: "open"
  negated: false
  style: sentence
- name: "P"
  args: [annealer]
  arms: []
  meaning: "the annealer's door is open and the heat escapes"
  role: "open"
  negated: false
  style: sentence
- name: "P"
  args: [lowboy]
  arms: []
  meaning: "the lowboy's drawer has been pulled out"
  role: "open"
  negated: false
  style: sentence
- name: "P"
  args: [casement]
  arms: []
  meaning: "the casement window stands wide to the sea air"
  role: "open"
  negated: false
  style: sentence
- name: "P"
  args: [tansu]
  arms: []
  meaning: "the tansu's sliding drawer has been drawn out"
  role: "open"
  negated: false
  style: passive
- name: "P"
  args: [grille]
  arms: []
  meaning: "the grille has been swung back on its hinges"
  role: "open"
  negated: false
  style: passive
- name: "P"
  args: [vitrine]
  arms: []
  meaning: "the vitrine is opened"
  role: "open"
  negated: false
  style: passive
- name: "P"
  args: [scuttle]
  arms: []
  meaning: "the scuttle has been thrown open"
  role: "open"
  negated: false
  style: passive
- name: "P"
  args: [wicket]
  arms: []
  meaning: "the wicket is not shut"
  role: "open"
  negated: false
  style: negated
- name: "P"
  args: [reliquary]
  arms: []
  meaning: "the reliquary's lid isn't closed"
  role: "open"
  negated: false
  style: negated
- name: "P"
  args: [commode]
  arms: []
  meaning: "the commode's door is not open"
  role: "open"
  negated: true
  style: negated
- name: "P"
  args: [bureau]
  arms: []
  meaning: "the bureau drawer is unclosed"
  role: "open"
  negated: false
  style: negated
- name: WicketYawning
  args: [wicket]
  arms: []
  meaning: ""
  role: "open"
  negated: false
  style: name_only
- name: porthole_unbarred
  args: [porthole]
  arms: []
  meaning: ""
  role: "open"
  negated: false
  style: name_only
- name: CasementUnshuttered
  args: [casement]
  arms: []
  meaning: ""
  role: "open"
  negated: false
  style: name_only
- name: cassone_yawning
  args: [cassone]
  arms: []
  meaning: ""
  role: "open"
  negated: false
  style: name_only
- name: TansuExtended
  args: [tansu]
  arms: []
  meaning: ""
  role: "open"
  negated: false
  style: name_only
- name: "P"
  args: [wicket]
  arms: []
  meaning: "wicket shut"
  role: "closed"
  negated: false
  style: terse
- name: "P"
  args: [aumbry]
  arms: []
  meaning: "aumbry closed"
  role: "closed"
  negated: false
  style: terse
- name: "P"
  args: [lehr]
  arms: []
  meaning: "lehr sealed"
  role: "closed"
  negated: false
  style: terse
- name: "P"
  args: [tansu]
  arms: []
  meaning: "tansu drawer pushed in"
  role: "closed"
  negated: false
  style: terse
- name: "P"
  args: [cassone]
  arms: []
  meaning: "the cassone's lid has been lowered and latched"
  role: "closed"
  negated: false
  style: sentence
- name: "P"
  args: [vitrine]
  arms: []
  meaning: "the vitrine's glass door is firmly shut"
  role: "closed"
  negated: false
  style: sentence
- name: "P"
  args: [escritoire]
  arms: []
  meaning: "the escritoire's fall-front is folded up and locked"
  role: "closed"
  negated: false
  style: sentence
- name: "P"
  args: [lowboy]
  arms: []
  meaning: "the lowboy's drawer sits flush with its front"
  role: "closed"
  negated: false
  style: sentence
- name: "P"
  args: [casement]
  arms: []
  meaning: "the casement window is fastened tight against the gale"
  role: "closed"
  negated: false
  style: sentence
- name: "P"
  args: [grille]
  arms: []
  meaning: "the grille has been pulled to and bolted"
  role: "closed"
  negated: false
  style: passive
- name: "P"
  args: [annealer]
  arms: []
  meaning: "the annealer is closed up"
  role: "closed"
  negated: false
  style: passive
- name: "P"
  args: [reliquary]
  arms: []
  meaning: "the reliquary's lid has been shut"
  role: "closed"
  negated: false
  style: passive
- name: "P"
  args: [porthole]
  arms: []
  meaning: "the porthole has been dogged down"
  role: "closed"
  negated: false
  style: passive
- name: "P"
  args: [commode]
  arms: []
  meaning: "the commode is not open"
  role: "closed"
  negated: false
  style: negated
- name: "P"
  args: [davenport]
  arms: []
  meaning: "the davenport's drawer isn't pulled out"
  role: "closed"
  negated: false
  style: negated
- name: "P"
  args: [bureau]
  arms: []
  meaning: "the bureau is not closed"
  role: "closed"
  negated: true
  style: negated
- name: "P"
  args: [highboy]
  arms: []
  meaning: "no door of the highboy is left open"
  role: "closed"
  negated: false
  style: negated
- name: WicketShuttered
  args: [wicket]
  arms: []
  meaning: ""
  role: "closed"
  negated: false
  style: name_only
- name: aumbry_barred
  args: [aumbry]
  arms: []
  meaning: ""
  role: "closed"
  negated: false
  style: name_only
- name: TansuRetracted
  args: [tansu]
  arms: []
  meaning: ""
  role: "closed"
  negated: false
  style: name_only
- name: scuttle_battened
  args: [scuttle]
  arms: []
  meaning: ""
  role: "closed"
  negated: false
  style: name_only
- name: CasementClappedTight
  args: [casement]
  arms: []
  meaning: ""
  role: "closed"
  negated: false
  style: name_only
- name: "P"
  args: [fresnel]
  arms: []
  meaning: "fresnel lit"
  role: "switchedon"
  negated: false
  style: terse
- name: "P"
  args: [sander]
  arms: []
  meaning: "sander running"
  role: "switchedon"
  negated: false
  style: terse
- name: "P"
  args: [orrery]
  arms: []
  meaning: "orrery on"
  role: "switchedon"
  negated: false
  style: terse
- name: "P"
  args: [foghorn]
  arms: []
  meaning: "foghorn sounding"
  role: "switchedon"
  negated: false
  style: terse
- name: "P"
  args: [annealer]
  arms: []
  meaning: "the annealer's heating element has been turned on"
  role: "switchedon"
  negated: false
  style: sentence
- name: "P"
  args: [samovar]
  arms: []
  meaning: "the samovar is switched on and heating water"
  role: "switchedon"
  negated: false
  style: sentence
- name: "P"
  args: [humidifier]
  arms: []
  meaning: "the cheese cave's humidifier is powered up and humming"
  role: "switchedon"
  negated: false
  style: sentence
- name: "P"
  args: [metronome]
  arms: []
  meaning: "the metronome has been started and is ticking"
  role: "switchedon"
  negated: false
  style: sentence
- name: "P"
  args: [fresnel]
  arms: []
  meaning: "the lighthouse's great lens lamp is burning brightly"
  role: "switchedon"
  negated: false
  style: sentence
- name: "P"
  args: [gramophone]
  arms: []
  meaning: "the gramophone has been switched on"
  role: "switchedon"
  negated: false
  style: passive
- name: "P"
  args: [blower]
  arms: []
  meaning: "the blower was turned on"
  role: "switchedon"
  negated: false
  style: passive
- name: "P"
  args: [beacon]
  arms: []
  meaning: "the beacon has been activated"
  role: "switchedon"
  negated: false
  style: passive
- name: "P"
  args: [lathe]
  arms: []
  meaning: "the lathe has been powered up"
  role: "switchedon"
  negated: false
  style: passive
- name: "P"
  args: [sander]
  arms: []
  meaning: "the sander is not switched off"
  role: "switchedon"
  negated: false
  style: negated
- name: "P"
  args: [orrery]
  arms: []
  meaning: "the orrery is no longer running"
  role: "switchedon"
  negated: true
  style: negated
- name: "P"
  args: [klaxon]
  arms: []
  meaning: "the klaxon isn't turned on"
  role: "switchedon"
  negated: true
  style: negated
- name: "P"
  args: [dehumidifier]
  arms: []
  meaning: "the dehumidifier has not been stopped and is still working"
  role: "switchedon"
  negated: false
  style: negated
- name: FresnelGlowing
  args: [fresnel]
  arms: []
  meaning: ""
  role: "switchedon"
  negated: false
  style: name_only
- name: sander_humming
  args: [sander]
  arms: []
  meaning: ""
  role: "switchedon"
  negated: false
  style: name_only
- name: BeaconKindled
  args: [beacon]
  arms: []
  meaning: ""
  role: "switchedon"
  negated: false
  style: name_only
- name: humidifier_energised
  args: [humidifier]
  arms: []
  meaning: ""
  role: "switchedon"
  negated: false
  style: name_only
- name: FoghornEngaged
  args: [foghorn]
  arms: []
  meaning: ""
  role: "switchedon"
  negated: false
  style: name_only
- name: "P"
  args: [fresnel]
  arms: []
  meaning: "fresnel dark"
  role: "switchedoff"
  negated: false
  style: terse
- name: "P"
  args: [samovar]
  arms: []
  meaning: "samovar off"
  role: "switchedoff"
  negated: false
  style: terse
- name: "P"
  args: [blower]
  arms: []
  meaning: "blower idle, powered down"
  role: "switchedoff"
  negated: false
  style: terse
- name: "P"
  args: [gramophone]
  arms: []
  meaning: "gramophone silent"
  role: "switchedoff"
  negated: false
  style: terse
- name: "P"
  args: [humidifier]
  arms: []
  meaning: "the humidifier has been turned off for the night"
  role: "switchedoff"
  negated: false
  style: sentence
- name: "P"
  args: [metronome]
  arms: []
  meaning: "the metronome stopped ticking when it was switched off"
  role: "switchedoff"
  negated: false
  style: sentence
- name: "P"
  args: [annealer]
  arms: []
  meaning: "the annealer's power is cut"
  role: "switchedoff"
  negated: false
  style: sentence
- name: "P"
  args: [beacon]
  arms: []
  meaning: "the beacon lamp is out"
  role: "switchedoff"
  negated: false
  style: sentence
- name: "P"
  args: [sander]
  arms: []
  meaning: "the sander was shut off"
  role: "switchedoff"
  negated: false
  style: passive
- name: "P"
  args: [lathe]
  arms: []
  meaning: "the lathe has been powered down"
  role: "switchedoff"
  negated: false
  style: passive
- name: "P"
  args: [orrery]
  arms: []
  meaning: "the orrery's motor has been switched off"
  role: "switchedoff"
  negated: false
  style: passive
- name: "P"
  args: [foghorn]
  arms: []
  meaning: "the foghorn is not switched on"
  role: "switchedoff"
  negated: false
  style: negated
- name: "P"
  args: [blower]
  arms: []
  meaning: "the blower is not running"
  role: "switchedoff"
  negated: false
  style: negated
- name: "P"
  args: [fresnel]
  arms: []
  meaning: "the fresnel lamp is unlit"
  role: "switchedoff"
  negated: false
  style: negated
- name: "P"
  args: [gramophone]
  arms: []
  meaning: "the gramophone isn't off"
  role: "switchedoff"
  negated: true
  style: negated
- name: "P"
  args: [phonograph]
  arms: []
  meaning: "the phonograph plays no more; nobody has turned it back on"
  role: "switchedoff"
  negated: false
  style: negated
- name: FresnelDarkened
  args: [fresnel]
  arms: []
  meaning: ""
  role: "switchedoff"
  negated: false
  style: name_only
- name: beacon_doused
  args: [beacon]
  arms: []
  meaning: ""
  role: "switchedoff"
  negated: false
  style: name_only
- name: GramophoneMuted
  args: [gramophone]
  arms: []
  meaning: ""
  role: "switchedoff"
  negated: false
  style: name_only
- name: lathe_deenergised
  args: [lathe]
  arms: []
  meaning: ""
  role: "switchedoff"
  negated: false
  style: name_only
- name: SamovarQuenched
  args: [samovar]
  arms: []
  meaning: ""
  role: "switchedoff"
  negated: false
  style: name_only
- name: "P"
  args: [falcon, lure]
  arms: []
  meaning: "the falcon can reach the lure from where it sits"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [talon, ingot]
  arms: [talon]
  meaning: "the talon is able to lift the ingot"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [quill]
  arms: []
  meaning: "the quill is cut from a goose feather"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [vellum]
  arms: []
  meaning: "the vellum is made of calfskin"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [bell]
  arms: []
  meaning: "the bell is tuned to the note D"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [anvil, ingot]
  arms: []
  meaning: "the anvil is heavier than the ingot"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [cask, cooper]
  arms: []
  meaning: "the cask was made by the cooper"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [bewit]
  arms: []
  meaning: "the bewit is dyed crimson"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [flacon]
  arms: []
  meaning: "the flacon is fragile and must be handled gently"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [folio, ledger]
  arms: []
  meaning: "the folio and the ledger belong to the same owner"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [juniper]
  arms: []
  meaning: "the juniper is over forty years old"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: []
  arms: []
  meaning: "pouring requires the source vessel to be held upright"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: []
  arms: []
  meaning: "the mews must stay quiet during the moulting season"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [gouge, viola]
  arms: []
  meaning: "the gouge is the right tool for carving the viola's scroll"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [chronometer]
  arms: []
  meaning: "the chronometer keeps Greenwich time"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [merlin, gauntlet]
  arms: []
  meaning: "the merlin is trained to return to the gauntlet"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [pebble]
  arms: []
  meaning: "the pebble is granite"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [tomme]
  arms: []
  meaning: "the tomme has aged for six months"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [sextant, octant]
  arms: []
  meaning: "the sextant is more precise than the octant"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [perfume]
  arms: []
  meaning: "the perfume smells of bergamot"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [clapper, bell]
  arms: []
  meaning: "the clapper fits the bell"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [talon, cruse]
  arms: [talon]
  meaning: "the talon can pour from the cruse"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [mitt, jess]
  arms: [mitt]
  meaning: "the mitt could grasp the jess if asked to"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [tiercel]
  arms: []
  meaning: "the tiercel is a male peregrine"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [wicket]
  arms: []
  meaning: "the wicket can only be opened with a key"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [fresnel]
  arms: []
  meaning: "the fresnel must never be switched on in daylight"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [noggin]
  arms: []
  meaning: "the noggin is meant to be filled with milk"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [ingot, anvil]
  arms: []
  meaning: "the ingot is exactly as wide as the anvil"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [quill, inkwell]
  arms: []
  meaning: "the quill matches the inkwell"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [spindle]
  arms: []
  meaning: "the spindle is carved from boxwood"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: []
  arms: []
  meaning: "the bell foundry is closed on Sundays"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [azalea]
  arms: []
  meaning: "the azalea needs watering every day"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [astrolabe, almanac]
  arms: []
  meaning: "the astrolabe is listed in the almanac"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [cello, viola]
  arms: []
  meaning: "the cello is larger than the viola"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [eyass]
  arms: []
  meaning: "the eyass is still learning to fly"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [kestrel, merlin]
  arms: []
  meaning: "the kestrel and the merlin are different birds"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [crucible]
  arms: []
  meaning: "the crucible is rated for 1400 degrees"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [gaffer, punty]
  arms: []
  meaning: "the gaffer owns the punty"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [forceps, bonsai]
  arms: [forceps]
  meaning: "the forceps may touch the bonsai only at its trunk"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [reliquary]
  arms: []
  meaning: "the reliquary is gilded silver"
  role: "none"
  negated: false
  style: none
- name: QuillTintedCrimson
  args: [quill]
  arms: []
  meaning: ""
  role: "none"
  negated: false
  style: name_only
- name: AnvilOutweighsIngot
  args: [anvil, ingot]
  arms: []
  meaning: ""
  role: "none"
  negated: false
  style: name_only
- name: vellum_gilded
  args: [vellum]
  arms: []
  meaning: ""
  role: "none"
  negated: false
  style: name_only
- name: LureAttainable
  args: [lure]
  arms: []
  meaning: ""
  role: "none"
  negated: false
  style: name_only
- name: cello_outsizes_viola
  args: [cello, viola]
  arms: []
  meaning: ""
  role: "none"
  negated: false
  style: name_only
- name: FalconHoodedAndRinged
  args: [falcon]
  arms: []
  meaning: ""
  role: "none"
  negated: false
  style: name_only
- name: CaskOwnedByCooper
  args: [cask, cooper]
  arms: []
  meaning: ""
  role: "none"
  negated: false
  style: name_only
- name: "P"
  args: [davenport, logbook]
  arms: []
  meaning: "the davenport's writing slope has the logbook resting on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [trivet, ramekin]
  arms: []
  meaning: "the trivet takes the weight of the ramekin"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [gauntlet, tiercel]
  arms: []
  meaning: "the gauntlet is where the tiercel perches"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [quern, millstone]
  arms: []
  meaning: "the bed stone of the quern carries the millstone turning on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [creel, leash]
  arms: []
  meaning: "the creel now holds the leash"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [annealer, parison]
  arms: []
  meaning: "the annealer has the parison in it"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [commode, spool]
  arms: []
  meaning: "the commode's cupboard has the spool stored away in it"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [pinion, peg]
  arms: [pinion]
  meaning: "the pinion's jaws are closed around the peg"
  role: "holding"
  order: normal
  negated: false
  style: support_first
- name: "P"
  args: [tabouret]
  arms: []
  meaning: "the tabouret has nothing standing on it"
  role: "empty"
  negated: false
  style: support_first
- name: "P"
  args: [firkin]
  arms: []
  meaning: "the firkin's belly is brimming with ale"
  role: "full"
  negated: false
  style: support_first
- name: "P"
  args: [demijohn]
  arms: []
  meaning: "the demijohn has cider up to about half its height"
  role: "halffull"
  negated: false
  style: support_first
