# Held-out paraphrase corpus: one predicate per entry, read on its own.
# Argument types are words the code does not contain (tests/heldout_words.py).

- name: "P"
  args: [rosin, soundboard]
  arms: []
  meaning: "rosin on soundboard"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [jess, caul]
  arms: []
  meaning: "jess lying on caul"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [talon, marver]
  arms: [talon]
  meaning: "talon at marver"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [anvil, horseshoe]
  arms: []
  meaning: "anvil with horseshoe on it"
  role: "on"
  order: reversed
  negated: false
  style: terse
- name: "P"
  args: [hatpin, hatstand]
  arms: []
  meaning: "hatpin on hatstand"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [plank, curd]
  arms: []
  meaning: "plank: curd resting on it"
  role: "on"
  order: reversed
  negated: false
  style: terse
- name: "P"
  args: [nutmeg, etui]
  arms: []
  meaning: "nutmeg inside etui"
  role: "in"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [creel, nymph]
  arms: []
  meaning: "creel containing nymph"
  role: "in"
  order: reversed
  negated: false
  style: terse
- name: "P"
  args: [cigar, humidor]
  arms: []
  meaning: "cigar in humidor"
  role: "in"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [ampoule, reliquary]
  arms: []
  meaning: "ampoule inside reliquary"
  role: "in"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [pannier, fid]
  arms: []
  meaning: "pannier with fid inside"
  role: "in"
  order: reversed
  negated: false
  style: terse
- name: "P"
  args: [forceps, cabochon]
  arms: [forceps]
  meaning: "forceps gripping cabochon"
  role: "holding"
  order: normal
  negated: false
  style: terse
- name: "P"
  args: [opal]
  arms: []
  meaning: "opal in hand"
  role: "holding"
  negated: false
  style: terse
- name: "P"
  args: [garnet, nipper]
  arms: [nipper]
  meaning: "garnet in nipper's jaws"
  role: "holding"
  order: reversed
  negated: false
  style: terse
- name: "P"
  args: [rook]
  arms: []
  meaning: "rook grasped"
  role: "holding"
  negated: false
  style: terse
- name: "P"
  args: [keyring]
  arms: []
  meaning: "keyring held"
  role: "holding"
  negated: false
  style: terse
- name: "P"
  args: []
  arms: []
  meaning: "hand free"
  role: "handempty"
  negated: false
  style: terse
- name: "P"
  args: [limb]
  arms: [limb]
  meaning: "limb empty-handed"
  role: "handempty"
  negated: false
  style: terse
- name: "P"
  args: []
  arms: []
  meaning: "nothing grasped"
  role: "handempty"
  negated: false
  style: terse
- name: "P"
  args: [agate]
  arms: []
  meaning: "agate: nothing on top"
  role: "clear"
  negated: false
  style: terse
- name: "P"
  args: [stave]
  arms: []
  meaning: "stave top clear"
  role: "clear"
  negated: false
  style: terse
- name: "P"
  args: [quoin]
  arms: []
  meaning: "nothing stacked on quoin"
  role: "clear"
  negated: false
  style: terse
- name: "P"
  args: [cabochon]
  arms: []
  meaning: "cabochon top free"
  role: "clear"
  negated: false
  style: terse
- name: "P"
  args: [cartouche]
  arms: []
  meaning: "cartouche bare"
  role: "empty"
  negated: false
  style: terse
- name: "P"
  args: [trug]
  arms: []
  meaning: "trug empty"
  role: "empty"
  negated: false
  style: terse
- name: "P"
  args: [mazer]
  arms: []
  meaning: "mazer dry"
  role: "empty"
  negated: false
  style: terse
- name: "P"
  args: [doily]
  arms: []
  meaning: "doily unoccupied"
  role: "empty"
  negated: false
  style: terse
- name: "P"
  args: [kensui]
  arms: []
  meaning: "kensui empty of water"
  role: "empty"
  negated: false
  style: terse
- name: "P"
  args: [costrel]
  arms: []
  meaning: "costrel full"
  role: "full"
  negated: false
  style: terse
- name: "P"
  args: [firkin]
  arms: []
  meaning: "firkin topped up"
  role: "full"
  negated: false
  style: terse
- name: "P"
  args: [cruse]
  arms: []
  meaning: "cruse brimful"
  role: "full"
  negated: false
  style: terse
- name: "P"
  args: [quaich]
  arms: []
  meaning: "quaich half full"
  role: "halffull"
  negated: false
  style: terse
- name: "P"
  args: [noggin]
  arms: []
  meaning: "noggin half-filled"
  role: "halffull"
  negated: false
  style: terse
- name: "P"
  args: [kylix]
  arms: []
  meaning: "kylix filled halfway"
  role: "halffull"
  negated: false
  style: terse
- name: "P"
  args: [porthole]
  arms: []
  meaning: "porthole open"
  role: "open"
  negated: false
  style: terse
- name: "P"
  args: [valise]
  arms: []
  meaning: "valise lid up"
  role: "open"
  negated: false
  style: terse
- name: "P"
  args: [chiffonier]
  arms: []
  meaning: "chiffonier drawer pulled out"
  role: "open"
  negated: false
  style: terse
- name: "P"
  args: [skylight]
  arms: []
  meaning: "skylight ajar"
  role: "open"
  negated: false
  style: terse
- name: "P"
  args: [aumbry]
  arms: []
  meaning: "aumbry door open"
  role: "open"
  negated: false
  style: terse
- name: "P"
  args: [wicket]
  arms: []
  meaning: "wicket shut"
  role: "closed"
  negated: false
  style: terse
- name: "P"
  args: [tantalus]
  arms: []
  meaning: "tantalus lid down"
  role: "closed"
  negated: false
  style: terse
- name: "P"
  args: [typecase]
  arms: []
  meaning: "typecase drawer pushed in"
  role: "closed"
  negated: false
  style: terse
- name: "P"
  args: [transom]
  arms: []
  meaning: "transom closed"
  role: "closed"
  negated: false
  style: terse
- name: "P"
  args: [orrery]
  arms: []
  meaning: "orrery running"
  role: "switchedon"
  negated: false
  style: terse
- name: "P"
  args: [beacon]
  arms: []
  meaning: "beacon lit"
  role: "switchedon"
  negated: false
  style: terse
- name: "P"
  args: [theremin]
  arms: []
  meaning: "theremin on"
  role: "switchedon"
  negated: false
  style: terse
- name: "P"
  args: [nebuliser]
  arms: []
  meaning: "nebuliser switched on"
  role: "switchedon"
  negated: false
  style: terse
- name: "P"
  args: [foghorn]
  arms: []
  meaning: "foghorn off"
  role: "switchedoff"
  negated: false
  style: terse
- name: "P"
  args: [gramophone]
  arms: []
  meaning: "gramophone stopped"
  role: "switchedoff"
  negated: false
  style: terse
- name: "P"
  args: [dynamo]
  arms: []
  meaning: "dynamo powered down"
  role: "switchedoff"
  negated: false
  style: terse
- name: "P"
  args: [pestle, trivet]
  arms: []
  meaning: "the pestle is lying on the trivet"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [ampulla, washstand]
  arms: []
  meaning: "the ampulla stands upright on the washstand"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [prehensor, escritoire]
  arms: [prehensor]
  meaning: "the prehensor works at the escritoire"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [geode, stillage]
  arms: []
  meaning: "the geode sits on top of the stillage"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [bishop, knight]
  arms: []
  meaning: "the bishop is stacked directly on the knight"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [mandible, gueridon]
  arms: [mandible]
  meaning: "the mandible is stationed at the gueridon"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [cloche, hatstand]
  arms: []
  meaning: "the cloche is sitting on the hatstand"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [tinsel, satchel]
  arms: []
  meaning: "the tinsel is inside the satchel"
  role: "in"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [clove, caddy]
  arms: []
  meaning: "the clove lies at the bottom of the caddy"
  role: "in"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [hatpin, hatbox]
  arms: []
  meaning: "the hatpin is packed in the hatbox"
  role: "in"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [nib, typecase]
  arms: []
  meaning: "the nib sits in the typecase drawer"
  role: "in"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [punty, annealer]
  arms: []
  meaning: "the punty is in the annealer"
  role: "in"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [wick, cachepot]
  arms: []
  meaning: "the wick is kept inside the cachepot"
  role: "in"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [clasper, rasp]
  arms: [clasper]
  meaning: "the clasper is holding the rasp"
  role: "holding"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [reacher, bung]
  arms: [reacher]
  meaning: "the reacher has the bung in its grip"
  role: "holding"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: [loupe]
  arms: []
  meaning: "the robot carries the loupe"
  role: "holding"
  negated: false
  style: sentence
- name: "P"
  args: [grommet]
  arms: []
  meaning: "the gripper has hold of the grommet"
  role: "holding"
  negated: false
  style: sentence
- name: "P"
  args: [paw, spigot]
  arms: [paw]
  meaning: "the paw grasps the spigot firmly"
  role: "holding"
  order: normal
  negated: false
  style: sentence
- name: "P"
  args: []
  arms: []
  meaning: "the gripper has nothing in it"
  role: "handempty"
  negated: false
  style: sentence
- name: "P"
  args: [tentacle]
  arms: [tentacle]
  meaning: "the tentacle's gripper is empty"
  role: "handempty"
  negated: false
  style: sentence
- name: "P"
  args: [talon]
  arms: [talon]
  meaning: "the talon is free to pick something up"
  role: "handempty"
  negated: false
  style: sentence
- name: "P"
  args: []
  arms: []
  meaning: "the robot's hand is free"
  role: "handempty"
  negated: false
  style: sentence
- name: "P"
  args: [garnet]
  arms: []
  meaning: "the garnet is at the top of its stack"
  role: "clear"
  negated: false
  style: sentence
- name: "P"
  args: [stave]
  arms: []
  meaning: "the stave is the topmost piece, with its upper face free"
  role: "clear"
  negated: false
  style: sentence
- name: "P"
  args: [pastille]
  arms: []
  meaning: "the top of the pastille is clear"
  role: "clear"
  negated: false
  style: sentence
- name: "P"
  args: [roundel]
  arms: []
  meaning: "the roundel is vacant"
  role: "empty"
  negated: false
  style: sentence
- name: "P"
  args: [porringer]
  arms: []
  meaning: "the porringer is completely empty"
  role: "empty"
  negated: false
  style: sentence
- name: "P"
  args: [skep]
  arms: []
  meaning: "the skep is empty inside"
  role: "empty"
  negated: false
  style: sentence
- name: "P"
  args: [medallion]
  arms: []
  meaning: "the medallion marked on the table is free for a piece"
  role: "empty"
  negated: false
  style: sentence
- name: "P"
  args: [demijohn]
  arms: []
  meaning: "the demijohn is full of cider"
  role: "full"
  negated: false
  style: sentence
- name: "P"
  args: [mizusashi]
  arms: []
  meaning: "the mizusashi is filled with water right up to the rim"
  role: "full"
  negated: false
  style: sentence
- name: "P"
  args: [oilcan]
  arms: []
  meaning: "the oilcan is full"
  role: "full"
  negated: false
  style: sentence
- name: "P"
  args: [amphora]
  arms: []
  meaning: "the amphora is brimming with oil"
  role: "full"
  negated: false
  style: sentence
- name: "P"
  args: [tassie]
  arms: []
  meaning: "the tassie holds about half its volume of whisky"
  role: "halffull"
  negated: false
  style: sentence
- name: "P"
  args: [ramekin]
  arms: []
  meaning: "the ramekin is roughly half full of cream"
  role: "halffull"
  negated: false
  style: sentence
- name: "P"
  args: [copita]
  arms: []
  meaning: "the copita is filled to about halfway"
  role: "halffull"
  negated: false
  style: sentence
- name: "P"
  args: [dovecote]
  arms: []
  meaning: "the dovecote door is swung open"
  role: "open"
  negated: false
  style: sentence
- name: "P"
  args: [humidor]
  arms: []
  meaning: "the humidor's lid is raised"
  role: "open"
  negated: false
  style: sentence
- name: "P"
  args: [sluice]
  arms: []
  meaning: "the sluice gate is open"
  role: "open"
  negated: false
  style: sentence
- name: "P"
  args: [portmanteau]
  arms: []
  meaning: "the portmanteau is open"
  role: "open"
  negated: false
  style: sentence
- name: "P"
  args: [scuttle]
  arms: []
  meaning: "the scuttle hatch is shut tight"
  role: "closed"
  negated: false
  style: sentence
- name: "P"
  args: [reliquary]
  arms: []
  meaning: "the reliquary's lid is down"
  role: "closed"
  negated: false
  style: sentence
- name: "P"
  args: [etui]
  arms: []
  meaning: "the etui is snapped closed"
  role: "closed"
  negated: false
  style: sentence
- name: "P"
  args: [aumbry]
  arms: []
  meaning: "the aumbry door is closed"
  role: "closed"
  negated: false
  style: sentence
- name: "P"
  args: [heliostat]
  arms: []
  meaning: "the heliostat motor is running"
  role: "switchedon"
  negated: false
  style: sentence
- name: "P"
  args: [metronome]
  arms: []
  meaning: "the metronome is switched on and ticking"
  role: "switchedon"
  negated: false
  style: sentence
- name: "P"
  args: [humidifier]
  arms: []
  meaning: "the humidifier is turned on"
  role: "switchedon"
  negated: false
  style: sentence
- name: "P"
  args: [polisher]
  arms: []
  meaning: "the polisher is switched off"
  role: "switchedoff"
  negated: false
  style: sentence
- name: "P"
  args: [projector]
  arms: []
  meaning: "the projector is turned off"
  role: "switchedoff"
  negated: false
  style: sentence
- name: "P"
  args: [loom]
  arms: []
  meaning: "the power loom is at rest with its motor off"
  role: "switchedoff"
  negated: false
  style: sentence
- name: "P"
  args: [soundboard, rosin]
  arms: []
  meaning: "the soundboard supports the rosin"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [trivet, crucible]
  arms: []
  meaning: "the trivet bears the crucible"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [marver, punty]
  arms: []
  meaning: "the marver has the punty lying on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [tatami, chasen]
  arms: []
  meaning: "the tatami mat has the chasen standing on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [stillion, firkin]
  arms: []
  meaning: "the stillion holds up the firkin"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [banquette, satchel]
  arms: []
  meaning: "the banquette has the satchel on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [kotatsu, natsume]
  arms: []
  meaning: "on the kotatsu stands the natsume"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [anvil, horseshoe]
  arms: []
  meaning: "the anvil has a horseshoe resting on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [lapboard, stockbook]
  arms: []
  meaning: "the lapboard is under the stockbook"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [ottoman, hatbox]
  arms: []
  meaning: "the ottoman is supporting the hatbox"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [sawhorse, stave]
  arms: []
  meaning: "the sawhorse has the stave laid across it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [caul, purfling]
  arms: []
  meaning: "the caul has the purfling on top of it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [tokonoma, handbell]
  arms: []
  meaning: "on the tokonoma sits the handbell"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [agate, opal]
  arms: []
  meaning: "the agate has the opal stacked on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [knight, rook]
  arms: []
  meaning: "the knight is beneath the rook"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [workstand, awl]
  arms: []
  meaning: "the workstand has the awl lying on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [platen, quoin]
  arms: []
  meaning: "the platen supports the quoin"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [gueridon, talon]
  arms: [talon]
  meaning: "the gueridon is where the talon works"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [doily, tastevin]
  arms: []
  meaning: "the doily has the tastevin standing on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [cradle, ampulla]
  arms: []
  meaning: "the cradle holds the ampulla upright"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [creel, nymph]
  arms: []
  meaning: "the creel contains the nymph"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [humidor, cigar]
  arms: []
  meaning: "the humidor holds the cigar inside"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [reliquary, ampoule]
  arms: []
  meaning: "the reliquary has the ampoule in it"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [jardiniere, trier]
  arms: []
  meaning: "the jardiniere encloses the trier"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [pannier, fid]
  arms: []
  meaning: "inside the pannier is the fid"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [etui, hatpin]
  arms: []
  meaning: "the etui houses the hatpin"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [punnet, clove]
  arms: []
  meaning: "the punnet has the clove inside it"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [tabernacle, cachet]
  arms: []
  meaning: "the tabernacle contains the cachet"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [valise, loupe]
  arms: []
  meaning: "the valise has the loupe packed inside"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [muffle, cabochon]
  arms: []
  meaning: "the muffle furnace has the cabochon inside it"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [bushel, nutmeg]
  arms: []
  meaning: "the bushel basket contains the nutmeg"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [chiffonier, keyring]
  arms: []
  meaning: "the chiffonier drawer has the keyring in it"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [trug, gouge]
  arms: []
  meaning: "the trug holds the gouge"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [satchel, eyepiece]
  arms: []
  meaning: "the satchel contains the eyepiece"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [portmanteau, razor]
  arms: []
  meaning: "the portmanteau has the razor packed in it"
  role: "in"
  order: reversed
  negated: false
  style: support_first
- name: "P"
  args: [dimple]
  arms: []
  meaning: "the dimple has nothing on it"
  role: "empty"
  negated: false
  style: support_first
- name: "P"
  args: [skep]
  arms: []
  meaning: "the skep has nothing inside"
  role: "empty"
  negated: false
  style: support_first
- name: "P"
  args: [calabash]
  arms: []
  meaning: "the calabash has no water in it"
  role: "empty"
  negated: false
  style: support_first
- name: "P"
  args: [trivet]
  arms: []
  meaning: "the trivet has nothing standing on it"
  role: "empty"
  negated: false
  style: support_first
- name: "P"
  args: [geode]
  arms: []
  meaning: "the geode has nothing stacked on top of it"
  role: "clear"
  negated: false
  style: support_first
- name: "P"
  args: [bishop]
  arms: []
  meaning: "the bishop has no piece on top"
  role: "clear"
  negated: false
  style: support_first
- name: "P"
  args: [kilderkin]
  arms: []
  meaning: "the kilderkin has as much ale in it as it can take"
  role: "full"
  negated: false
  style: support_first
- name: "P"
  args: [skyphos]
  arms: []
  meaning: "the skyphos has wine up to about half its height"
  role: "halffull"
  negated: false
  style: support_first
- name: "P"
  args: [nipper]
  arms: [nipper]
  meaning: "the nipper has nothing between its jaws"
  role: "handempty"
  negated: false
  style: support_first
- name: "P"
  args: [forceps, pastille]
  arms: [forceps]
  meaning: "the forceps have the pastille between their tips"
  role: "holding"
  order: normal
  negated: false
  style: support_first
- name: "P"
  args: [crucible, trivet]
  arms: []
  meaning: "the crucible is supported by the trivet"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [hatpin, ottoman]
  arms: []
  meaning: "the hatpin has been laid on the ottoman"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [natsume, tatami]
  arms: []
  meaning: "the natsume is placed on the tatami"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [opal, agate]
  arms: []
  meaning: "the opal is stacked on the agate"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [bung, stillage]
  arms: []
  meaning: "the bung has been set down on the stillage"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [rosette, pastille]
  arms: []
  meaning: "the rosette is occupied by the pastille"
  role: "on"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [doily, stoup]
  arms: []
  meaning: "the doily is covered by the stoup"
  role: "on"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [lozenge, padlock]
  arms: []
  meaning: "the lozenge is covered by the padlock"
  role: "on"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [curd, cachepot]
  arms: []
  meaning: "the curd is contained in the cachepot"
  role: "in"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [nib, etui]
  arms: []
  meaning: "the nib has been stored inside the etui"
  role: "in"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [chasen, aumbry]
  arms: []
  meaning: "the chasen is kept inside the aumbry"
  role: "in"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [candle, tabernacle]
  arms: []
  meaning: "the candle has been locked away in the tabernacle"
  role: "in"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [geode, reliquary]
  arms: []
  meaning: "the geode is enclosed in the reliquary"
  role: "in"
  order: normal
  negated: false
  style: passive
- name: "P"
  args: [hatbox, cloche]
  arms: []
  meaning: "the hatbox is occupied by the cloche"
  role: "in"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [cabochon, forceps]
  arms: [forceps]
  meaning: "the cabochon is held by the forceps"
  role: "holding"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [rasp, clasper]
  arms: [clasper]
  meaning: "the rasp is gripped by the clasper"
  role: "holding"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [taper, talon]
  arms: [talon]
  meaning: "the taper is being carried by the talon"
  role: "holding"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [corkscrew, reacher]
  arms: [reacher]
  meaning: "the corkscrew is grasped by the reacher"
  role: "holding"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [spigot, paw]
  arms: [paw]
  meaning: "the spigot is clutched in the paw"
  role: "holding"
  order: reversed
  negated: false
  style: passive
- name: "P"
  args: [keyring]
  arms: []
  meaning: "the keyring is held by the gripper"
  role: "holding"
  negated: false
  style: passive
- name: "P"
  args: [fid]
  arms: []
  meaning: "the fid is being carried"
  role: "holding"
  negated: false
  style: passive
- name: "P"
  args: [snuffer]
  arms: []
  meaning: "the snuffer is grasped by the robot"
  role: "holding"
  negated: false
  style: passive
- name: "P"
  args: []
  arms: []
  meaning: "nothing is held by the gripper"
  role: "handempty"
  negated: false
  style: passive
- name: "P"
  args: [mandible]
  arms: [mandible]
  meaning: "nothing is being held by the mandible"
  role: "handempty"
  negated: false
  style: passive
- name: "P"
  args: [rook]
  arms: []
  meaning: "the rook is not covered by any other piece"
  role: "clear"
  negated: false
  style: passive
- name: "P"
  args: [quoin]
  arms: []
  meaning: "the top of the quoin is left unobstructed"
  role: "clear"
  negated: false
  style: passive
- name: "P"
  args: [stave]
  arms: []
  meaning: "the stave is topped by nothing"
  role: "clear"
  negated: false
  style: passive
- name: "P"
  args: [cartouche]
  arms: []
  meaning: "the cartouche is left unoccupied"
  role: "empty"
  negated: false
  style: passive
- name: "P"
  args: [kensui]
  arms: []
  meaning: "the kensui has been emptied"
  role: "empty"
  negated: false
  style: passive
- name: "P"
  args: [mazer]
  arms: []
  meaning: "the mazer has been drained"
  role: "empty"
  negated: false
  style: passive
- name: "P"
  args: [creel]
  arms: []
  meaning: "the creel has been emptied out"
  role: "empty"
  negated: false
  style: passive
- name: "P"
  args: [costrel]
  arms: []
  meaning: "the costrel has been filled"
  role: "full"
  negated: false
  style: passive
- name: "P"
  args: [cask]
  arms: []
  meaning: "the cask is filled to the brim"
  role: "full"
  negated: false
  style: passive
- name: "P"
  args: [gourd]
  arms: []
  meaning: "the gourd is filled up with water"
  role: "full"
  negated: false
  style: passive
- name: "P"
  args: [kylix]
  arms: []
  meaning: "the kylix has been filled halfway"
  role: "halffull"
  negated: false
  style: passive
- name: "P"
  args: [pipkin]
  arms: []
  meaning: "the pipkin is half filled with broth"
  role: "halffull"
  negated: false
  style: passive
- name: "P"
  args: [noggin]
  arms: []
  meaning: "the noggin has been poured half full"
  role: "halffull"
  negated: false
  style: passive
- name: "P"
  args: [porthole]
  arms: []
  meaning: "the porthole has been opened"
  role: "open"
  negated: false
  style: passive
- name: "P"
  args: [caddy]
  arms: []
  meaning: "the caddy's lid has been lifted"
  role: "open"
  negated: false
  style: passive
- name: "P"
  args: [typecase]
  arms: []
  meaning: "the typecase drawer has been pulled out"
  role: "open"
  negated: false
  style: passive
- name: "P"
  args: [wicket]
  arms: []
  meaning: "the wicket is propped open"
  role: "open"
  negated: false
  style: passive
- name: "P"
  args: [valise]
  arms: []
  meaning: "the valise has been closed"
  role: "closed"
  negated: false
  style: passive
- name: "P"
  args: [skylight]
  arms: []
  meaning: "the skylight has been pulled shut"
  role: "closed"
  negated: false
  style: passive
- name: "P"
  args: [chiffonier]
  arms: []
  meaning: "the chiffonier drawer has been pushed in"
  role: "closed"
  negated: false
  style: passive
- name: "P"
  args: [dynamo]
  arms: []
  meaning: "the dynamo has been switched on"
  role: "switchedon"
  negated: false
  style: passive
- name: "P"
  args: [aerator]
  arms: []
  meaning: "the aerator is powered up"
  role: "switchedon"
  negated: false
  style: passive
- name: "P"
  args: [beacon]
  arms: []
  meaning: "the beacon has been lit"
  role: "switchedon"
  negated: false
  style: passive
- name: "P"
  args: [phonograph]
  arms: []
  meaning: "the phonograph has been switched off"
  role: "switchedoff"
  negated: false
  style: passive
- name: "P"
  args: [hygrometer]
  arms: []
  meaning: "the hygrometer has been turned off"
  role: "switchedoff"
  negated: false
  style: passive
- name: "P"
  args: [mister]
  arms: []
  meaning: "the mister is shut off"
  role: "switchedoff"
  negated: false
  style: passive
- name: "P"
  args: [porthole]
  arms: []
  meaning: "the porthole is not open"
  role: "open"
  negated: true
  style: negated
- name: "P"
  args: [hatbox]
  arms: []
  meaning: "the hatbox lid is not closed"
  role: "closed"
  negated: true
  style: negated
- name: "P"
  args: [orrery]
  arms: []
  meaning: "the orrery is not switched on"
  role: "switchedon"
  negated: true
  style: negated
- name: "P"
  args: [loom]
  arms: []
  meaning: "the loom isn't turned off"
  role: "switchedoff"
  negated: true
  style: negated
- name: "P"
  args: []
  arms: []
  meaning: "the gripper isn't holding anything"
  role: "handempty"
  negated: false
  style: negated
- name: "P"
  args: [tentacle]
  arms: [tentacle]
  meaning: "the tentacle is not grasping anything"
  role: "handempty"
  negated: false
  style: negated
- name: "P"
  args: [lozenge]
  arms: []
  meaning: "nothing lies on the lozenge"
  role: "empty"
  negated: false
  style: negated
- name: "P"
  args: [cachepot]
  arms: []
  meaning: "the cachepot is not empty"
  role: "empty"
  negated: true
  style: negated
- name: "P"
  args: [noggin]
  arms: []
  meaning: "there is no liquid in the noggin"
  role: "empty"
  negated: false
  style: negated
- name: "P"
  args: [demijohn]
  arms: []
  meaning: "the demijohn is not full"
  role: "full"
  negated: true
  style: negated
- name: "P"
  args: [quaich]
  arms: []
  meaning: "the quaich is not half full"
  role: "halffull"
  negated: true
  style: negated
- name: "P"
  args: [garnet]
  arms: []
  meaning: "nothing is stacked on the garnet"
  role: "clear"
  negated: false
  style: negated
- name: "P"
  args: [agate]
  arms: []
  meaning: "the agate is not free on top"
  role: "clear"
  negated: true
  style: negated
- name: "P"
  args: [rosin, soundboard]
  arms: []
  meaning: "the rosin is not on the soundboard"
  role: "on"
  order: normal
  negated: true
  style: negated
- name: "P"
  args: [tinsel, satchel]
  arms: []
  meaning: "the tinsel is not inside the satchel"
  role: "in"
  order: normal
  negated: true
  style: negated
- name: "P"
  args: [forceps, opal]
  arms: [forceps]
  meaning: "the forceps are not holding the opal"
  role: "holding"
  order: normal
  negated: true
  style: negated
- name: "P"
  args: [grommet]
  arms: []
  meaning: "the grommet is not in the gripper"
  role: "holding"
  negated: true
  style: negated
- name: "P"
  args: [heliostat]
  arms: []
  meaning: "the heliostat is unpowered"
  role: "switchedoff"
  negated: false
  style: negated
- name: "P"
  args: [beacon]
  arms: []
  meaning: "the beacon is unlit"
  role: "switchedoff"
  negated: false
  style: negated
- name: "P"
  args: [sluice]
  arms: []
  meaning: "the sluice gate is unopened"
  role: "closed"
  negated: false
  style: negated
- name: "P"
  args: [skep]
  arms: []
  meaning: "the skep holds nothing"
  role: "empty"
  negated: false
  style: negated
- name: "P"
  args: [doily]
  arms: []
  meaning: "no item stands on the doily"
  role: "empty"
  negated: false
  style: negated
- name: "P"
  args: [stave]
  arms: []
  meaning: "no other stave rests on top of the stave"
  role: "clear"
  negated: false
  style: negated
- name: "P"
  args: [talon]
  arms: [talon]
  meaning: "the talon carries nothing"
  role: "handempty"
  negated: false
  style: negated
- name: "P"
  args: []
  arms: []
  meaning: "no object is in the robot's hand"
  role: "handempty"
  negated: false
  style: negated
- name: "P"
  args: [kilderkin]
  arms: []
  meaning: "the kilderkin has no room left for more ale"
  role: "full"
  negated: false
  style: negated
- name: "P"
  args: [tassie]
  arms: []
  meaning: "the tassie is neither empty nor full but about half"
  role: "halffull"
  negated: false
  style: negated
- name: "P"
  args: [mazer]
  arms: []
  meaning: "the mazer is non-empty"
  role: "empty"
  negated: true
  style: negated
- name: "P"
  args: [etui]
  arms: []
  meaning: "the etui is unclosed"
  role: "closed"
  negated: true
  style: negated
- name: "P"
  args: [tabernacle]
  arms: []
  meaning: "the tabernacle door is not shut"
  role: "closed"
  negated: true
  style: negated
- name: "P"
  args: [aumbry]
  arms: []
  meaning: "the aumbry is not open"
  role: "open"
  negated: true
  style: negated
- name: "P"
  args: [gramophone]
  arms: []
  meaning: "the gramophone is not running"
  role: "switchedon"
  negated: true
  style: negated
- name: "P"
  args: [humidifier]
  arms: []
  meaning: "the humidifier is not off"
  role: "switchedoff"
  negated: true
  style: negated
- name: "P"
  args: [cruse]
  arms: []
  meaning: "the cruse holds no oil"
  role: "empty"
  negated: false
  style: negated
- name: "P"
  args: [calabash]
  arms: []
  meaning: "the calabash is not completely full"
  role: "full"
  negated: true
  style: negated
- name: "P"
  args: [kylix]
  arms: []
  meaning: "the kylix is without wine"
  role: "empty"
  negated: false
  style: negated
- name: "P"
  args: [cabochon, caul]
  arms: []
  meaning: "the cabochon does not rest on the caul"
  role: "on"
  order: normal
  negated: true
  style: negated
- name: "P"
  args: [marver, punty]
  arms: []
  meaning: "the marver does not have the punty on it"
  role: "on"
  order: reversed
  negated: true
  style: negated
- name: "P"
  args: [creel, nymph]
  arms: []
  meaning: "the creel does not contain the nymph"
  role: "in"
  order: reversed
  negated: true
  style: negated
- name: "P"
  args: [gouge, tentacle]
  arms: [tentacle]
  meaning: "the gouge is not held by the tentacle"
  role: "holding"
  order: reversed
  negated: true
  style: negated
- name: "P"
  args: [cartouche]
  arms: []
  meaning: "the cartouche has nothing on it"
  role: "empty"
  negated: false
  style: negated
- name: "P"
  args: [rook]
  arms: []
  meaning: "there is no piece on top of the rook"
  role: "clear"
  negated: false
  style: negated
- name: "P"
  args: [reacher]
  arms: [reacher]
  meaning: "the reacher's gripper is unoccupied"
  role: "handempty"
  negated: false
  style: negated
- name: "P"
  args: [foghorn]
  arms: []
  meaning: "the foghorn is not on"
  role: "switchedon"
  negated: true
  style: negated
- name: "P"
  args: [scuttle]
  arms: []
  meaning: "the scuttle hatch is no longer open"
  role: "open"
  negated: true
  style: negated
- name: "P"
  args: [nebuliser]
  arms: []
  meaning: "the nebuliser is no longer running"
  role: "switchedon"
  negated: true
  style: negated
- name: "P"
  args: [skyphos]
  arms: []
  meaning: "the skyphos is not yet half full"
  role: "halffull"
  negated: true
  style: negated
- name: "P"
  args: [dimple]
  arms: []
  meaning: "nothing occupies the dimple"
  role: "empty"
  negated: false
  style: negated
- name: "P"
  args: [wedge]
  arms: []
  meaning: "the wedge has no other wedge stacked on top"
  role: "clear"
  negated: false
  style: negated
- name: "P"
  args: [pestle, mortar]
  arms: []
  meaning: "the pestle is not in the mortar"
  role: "in"
  order: normal
  negated: true
  style: negated
- name: "P"
  args: [padlock]
  arms: []
  meaning: "the padlock is not being carried"
  role: "holding"
  negated: true
  style: negated
- name: "P"
  args: [windlass]
  arms: []
  meaning: "the windlass has never been switched on"
  role: "switchedon"
  negated: true
  style: negated
- name: "P"
  args: [reacher, lure]
  arms: [reacher]
  meaning: "the reacher can grasp the lure"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [nib]
  arms: []
  meaning: "the nib is made of gold"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [garnet]
  arms: []
  meaning: "the garnet is deep red"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [rook, bishop]
  arms: []
  meaning: "the rook is heavier than the bishop"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [awl]
  arms: []
  meaning: "the awl is sharp"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [cigar]
  arms: []
  meaning: "the cigar belongs to the club president"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: []
  arms: []
  meaning: "pouring requires the cup to stand on a level table"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [cask, firkin]
  arms: []
  meaning: "the cask is larger than the firkin"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [ampoule]
  arms: []
  meaning: "the ampoule is fragile"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [orrery]
  arms: []
  meaning: "the orrery needs a power socket nearby"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [opal, agate]
  arms: []
  meaning: "the opal and the agate are the same size"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [talon, trivet]
  arms: [talon]
  meaning: "the talon can reach the trivet"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [handbell]
  arms: []
  meaning: "the handbell is made of brass"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [stockbook]
  arms: []
  meaning: "the stockbook belongs to the collector"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [candle, taper]
  arms: []
  meaning: "the candle is taller than the taper"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [cabochon]
  arms: []
  meaning: "the cabochon has been polished"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [keyring]
  arms: []
  meaning: "the keyring is labelled with a room number"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [chasen]
  arms: []
  meaning: "the chasen is made of bamboo"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [noggin, quaich]
  arms: []
  meaning: "the noggin and the quaich are the same colour"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: []
  arms: []
  meaning: "the whole procedure must be finished before noon"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [hatpin]
  arms: []
  meaning: "the hatpin has a pearl head"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [forceps, cabochon]
  arms: [forceps]
  meaning: "the forceps are able to pick up the cabochon"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [rasp]
  arms: []
  meaning: "the rasp is meant for hoof work"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [nymph, streamer]
  arms: []
  meaning: "the nymph and the streamer are the same fly"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [sextant]
  arms: []
  meaning: "the sextant must be handled with gloves"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [wick]
  arms: []
  meaning: "the wick is made of cotton"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [dop, cabochon]
  arms: []
  meaning: "the dop is the right size for the cabochon"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [pastille]
  arms: []
  meaning: "the pastille is flavoured with menthol"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [escutcheon]
  arms: []
  meaning: "the escutcheon is engraved"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [paw, hatbox]
  arms: [paw]
  meaning: "the hatbox is too heavy for the paw to lift"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [prism]
  arms: []
  meaning: "the prism has been cleaned"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [plank]
  arms: []
  meaning: "the plank is made of spruce"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [loupe, eyepiece]
  arms: []
  meaning: "the loupe magnifies more than the eyepiece"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: []
  arms: []
  meaning: "the session is a practice run"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [bewit]
  arms: []
  meaning: "the bewit is brand new"
  role: "none"
  negated: false
  style: none
- name: "P"
  args: [gouge]
  arms: []
  meaning: "the gouge is needed for carving the scroll"
  role: "none"
  negated: false
  style: none
- name: "StandsOn"
  args: [geode, trivet]
  arms: []
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: "resting_on"
  args: [rosin, caul]
  arms: []
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: "Supports"
  args: [stillage, firkin]
  arms: []
  meaning: ""
  role: "on"
  order: reversed
  negated: false
  style: name_only
- name: "has_on_top"
  args: [anvil, horseshoe]
  arms: []
  meaning: ""
  role: "on"
  order: reversed
  negated: false
  style: name_only
- name: "ArmAtStation"
  args: [nipper, escritoire]
  arms: [nipper]
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: "PlacedOn"
  args: [pastille, doily]
  arms: []
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: "sits_atop"
  args: [opal, agate]
  arms: []
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: "IsBeneath"
  args: [platen, quoin]
  arms: []
  meaning: ""
  role: "on"
  order: reversed
  negated: false
  style: name_only
- name: "InsideOf"
  args: [nutmeg, etui]
  arms: []
  meaning: ""
  role: "in"
  order: normal
  negated: false
  style: name_only
- name: "stored_in"
  args: [chasen, aumbry]
  arms: []
  meaning: ""
  role: "in"
  order: normal
  negated: false
  style: name_only
- name: "Contains"
  args: [creel, nymph]
  arms: []
  meaning: ""
  role: "in"
  order: reversed
  negated: false
  style: name_only
- name: "packed_into"
  args: [razor, valise]
  arms: []
  meaning: ""
  role: "in"
  order: normal
  negated: false
  style: name_only
- name: "HasInside"
  args: [reliquary, ampoule]
  arms: []
  meaning: ""
  role: "in"
  order: reversed
  negated: false
  style: name_only
- name: "Holding"
  args: [forceps, cabochon]
  arms: [forceps]
  meaning: ""
  role: "holding"
  order: normal
  negated: false
  style: name_only
- name: "HeldBy"
  args: [taper, talon]
  arms: [talon]
  meaning: ""
  role: "holding"
  order: reversed
  negated: false
  style: name_only
- name: "InGripper"
  args: [opal]
  arms: []
  meaning: ""
  role: "holding"
  negated: false
  style: name_only
- name: "is_grasped"
  args: [loupe]
  arms: []
  meaning: ""
  role: "holding"
  negated: false
  style: name_only
- name: "grasps"
  args: [paw, rasp]
  arms: [paw]
  meaning: ""
  role: "holding"
  order: normal
  negated: false
  style: name_only
- name: "carrying"
  args: [keyring]
  arms: []
  meaning: ""
  role: "holding"
  negated: false
  style: name_only
- name: "NotHolding"
  args: [clasper, pastille]
  arms: [clasper]
  meaning: ""
  role: "holding"
  order: normal
  negated: true
  style: name_only
- name: "HandFree"
  args: []
  arms: []
  meaning: ""
  role: "handempty"
  negated: false
  style: name_only
- name: "gripper_idle"
  args: []
  arms: []
  meaning: ""
  role: "handempty"
  negated: false
  style: name_only
- name: "NothingInHand"
  args: [limb]
  arms: [limb]
  meaning: ""
  role: "handempty"
  negated: false
  style: name_only
- name: "HandEmpty"
  args: [tentacle]
  arms: [tentacle]
  meaning: ""
  role: "handempty"
  negated: false
  style: name_only
- name: "arm_unloaded"
  args: [mandible]
  arms: [mandible]
  meaning: ""
  role: "handempty"
  negated: false
  style: name_only
- name: "ClearTop"
  args: [agate]
  arms: []
  meaning: ""
  role: "clear"
  negated: false
  style: name_only
- name: "nothing_on_top"
  args: [stave]
  arms: []
  meaning: ""
  role: "clear"
  negated: false
  style: name_only
- name: "IsTopmost"
  args: [rook]
  arms: []
  meaning: ""
  role: "clear"
  negated: false
  style: name_only
- name: "TopFree"
  args: [quoin]
  arms: []
  meaning: ""
  role: "clear"
  negated: false
  style: name_only
- name: "BinHasNothing"
  args: [trug]
  arms: []
  meaning: ""
  role: "empty"
  negated: false
  style: name_only
- name: "slot_vacant"
  args: [dimple]
  arms: []
  meaning: ""
  role: "empty"
  negated: false
  style: name_only
- name: "IsEmpty"
  args: [mazer]
  arms: []
  meaning: ""
  role: "empty"
  negated: false
  style: name_only
- name: "NoLiquid"
  args: [kensui]
  arms: []
  meaning: ""
  role: "empty"
  negated: false
  style: name_only
- name: "SpotFree"
  args: [cartouche]
  arms: []
  meaning: ""
  role: "empty"
  negated: false
  style: name_only
- name: "IsFull"
  args: [demijohn]
  arms: []
  meaning: ""
  role: "full"
  negated: false
  style: name_only
- name: "filled_to_brim"
  args: [costrel]
  arms: []
  meaning: ""
  role: "full"
  negated: false
  style: name_only
- name: "Brimming"
  args: [cask]
  arms: []
  meaning: ""
  role: "full"
  negated: false
  style: name_only
- name: "tank_full"
  args: [oilcan]
  arms: []
  meaning: ""
  role: "full"
  negated: false
  style: name_only
- name: "not_full"
  args: [gourd]
  arms: []
  meaning: ""
  role: "full"
  negated: true
  style: name_only
- name: "HalfFull"
  args: [quaich]
  arms: []
  meaning: ""
  role: "halffull"
  negated: false
  style: name_only
- name: "half_filled"
  args: [ramekin]
  arms: []
  meaning: ""
  role: "halffull"
  negated: false
  style: name_only
- name: "PartlyFilled"
  args: [tassie]
  arms: []
  meaning: ""
  role: "halffull"
  negated: false
  style: name_only
- name: "filled_halfway"
  args: [copita]
  arms: []
  meaning: ""
  role: "halffull"
  negated: false
  style: name_only
- name: "LidUp"
  args: [humidor]
  arms: []
  meaning: ""
  role: "open"
  negated: false
  style: name_only
- name: "door_open"
  args: [dovecote]
  arms: []
  meaning: ""
  role: "open"
  negated: false
  style: name_only
- name: "DrawerPulledOut"
  args: [chiffonier]
  arms: []
  meaning: ""
  role: "open"
  negated: false
  style: name_only
- name: "IsOpened"
  args: [porthole]
  arms: []
  meaning: ""
  role: "open"
  negated: false
  style: name_only
- name: "hatch_ajar"
  args: [scuttle]
  arms: []
  meaning: ""
  role: "open"
  negated: false
  style: name_only
- name: "NotOpen"
  args: [etui]
  arms: []
  meaning: ""
  role: "open"
  negated: true
  style: name_only
- name: "LidDown"
  args: [caddy]
  arms: []
  meaning: ""
  role: "closed"
  negated: false
  style: name_only
- name: "door_shut"
  args: [aumbry]
  arms: []
  meaning: ""
  role: "closed"
  negated: false
  style: name_only
- name: "IsClosed"
  args: [valise]
  arms: []
  meaning: ""
  role: "closed"
  negated: false
  style: name_only
- name: "drawer_pushed_in"
  args: [typecase]
  arms: []
  meaning: ""
  role: "closed"
  negated: false
  style: name_only
- name: "HeaterRunning"
  args: [annealer]
  arms: []
  meaning: ""
  role: "switchedon"
  negated: false
  style: name_only
- name: "is_powered"
  args: [heliostat]
  arms: []
  meaning: ""
  role: "switchedon"
  negated: false
  style: name_only
- name: "LampLit"
  args: [beacon]
  arms: []
  meaning: ""
  role: "switchedon"
  negated: false
  style: name_only
- name: "motor_on"
  args: [windlass]
  arms: []
  meaning: ""
  role: "switchedon"
  negated: false
  style: name_only
- name: "PumpStopped"
  args: [aerator]
  arms: []
  meaning: ""
  role: "switchedoff"
  negated: false
  style: name_only
- name: "is_off"
  args: [gramophone]
  arms: []
  meaning: ""
  role: "switchedoff"
  negated: false
  style: name_only
- name: "Unpowered"
  args: [projector]
  arms: []
  meaning: ""
  role: "switchedoff"
  negated: false
  style: name_only
- name: "power_off"
  args: [capstan]
  arms: []
  meaning: ""
  role: "switchedoff"
  negated: false
  style: name_only
- name: "IsFragile"
  args: [ampoule]
  arms: []
  meaning: ""
  role: "none"
  negated: false
  style: name_only
- name: "has_colour_red"
  args: [garnet]
  arms: []
  meaning: ""
  role: "none"
  negated: false
  style: name_only
- name: "CanReach"
  args: [talon, marver]
  arms: [talon]
  meaning: ""
  role: "none"
  negated: false
  style: name_only
- name: "heavier_than"
  args: [cask, firkin]
  arms: []
  meaning: ""
  role: "none"
  negated: false
  style: name_only
