# Paraphrase corpus (development split) for the task-set reader: each entry is
# one predicate read on its own. name: "P" (opaque) unless style is name_only,
# where the meaning is empty and the name carries it. args: argument types in order;
# arms: those that are the robot's arm. role: the physical role; order (two-argument
# on/in/holding): normal = thing/arm first, reversed = support/container/thing-held first;
# negated: the predicate holds exactly when the role does not. "on" is quoted because
# YAML 1.1 reads a bare on as true.

- name: P
  args: [quill, blotter]
  arms: []
  meaning: "quill on blotter"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: P
  args: [puck, tray]
  arms: []
  meaning: "puck atop tray"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: P
  args: [thimble, pincushion]
  arms: []
  meaning: "thimble resting on pincushion"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: P
  args: [ledge, candle]
  arms: []
  meaning: "ledge bearing candle"
  role: "on"
  order: reversed
  negated: false
  style: terse
- name: P
  args: [robot_arm, workbench]
  arms: [robot_arm]
  meaning: "arm stationed at workbench"
  role: "on"
  order: normal
  negated: false
  style: terse
- name: P
  args: [saucer, teacup]
  arms: []
  meaning: "saucer under teacup"
  role: "on"
  order: reversed
  negated: false
  style: terse
- name: P
  args: [ring, casket]
  arms: []
  meaning: "ring in casket"
  role: in
  order: normal
  negated: false
  style: terse
- name: P
  args: [sprig, jar]
  arms: []
  meaning: "sprig inside jar"
  role: in
  order: normal
  negated: false
  style: terse
- name: P
  args: [crate, bottle]
  arms: []
  meaning: "crate containing bottle"
  role: in
  order: reversed
  negated: false
  style: terse
- name: P
  args: [film, tank]
  arms: []
  meaning: "film stowed in tank"
  role: in
  order: normal
  negated: false
  style: terse
- name: P
  args: [vial]
  arms: []
  meaning: "vial grasped"
  role: holding
  negated: false
  style: terse
- name: P
  args: [pincer, bead]
  arms: [pincer]
  meaning: "pincer gripping bead"
  role: holding
  order: normal
  negated: false
  style: terse
- name: P
  args: [chisel, hand]
  arms: [hand]
  meaning: "chisel in hand"
  role: holding
  order: reversed
  negated: false
  style: terse
- name: P
  args: [skein]
  arms: []
  meaning: "skein carried"
  role: holding
  negated: false
  style: terse
- name: P
  args: []
  arms: []
  meaning: "arm idle"
  role: handempty
  negated: false
  style: terse
- name: P
  args: [grabber]
  arms: [grabber]
  meaning: "grabber free"
  role: handempty
  negated: false
  style: terse
- name: P
  args: []
  arms: []
  meaning: "gripper vacant"
  role: handempty
  negated: false
  style: terse
- name: P
  args: [claw]
  arms: [claw]
  meaning: "claw empty"
  role: handempty
  negated: false
  style: terse
- name: P
  args: [block]
  arms: []
  meaning: "block top clear"
  role: clear
  negated: false
  style: terse
- name: P
  args: [brick]
  arms: []
  meaning: "brick free on top"
  role: clear
  negated: false
  style: terse
- name: P
  args: [drum]
  arms: []
  meaning: "drum top bare"
  role: clear
  negated: false
  style: terse
- name: P
  args: [pad]
  arms: []
  meaning: "pad vacant"
  role: empty
  negated: false
  style: terse
- name: P
  args: [bin]
  arms: []
  meaning: "bin empty"
  role: empty
  negated: false
  style: terse
- name: P
  args: [slot]
  arms: []
  meaning: "slot free"
  role: empty
  negated: false
  style: terse
- name: P
  args: [goblet]
  arms: []
  meaning: "goblet dry"
  role: empty
  negated: false
  style: terse
- name: P
  args: [ewer]
  arms: []
  meaning: "ewer brimming"
  role: full
  negated: false
  style: terse
- name: P
  args: [flask]
  arms: []
  meaning: "flask full"
  role: full
  negated: false
  style: terse
- name: P
  args: [cask]
  arms: []
  meaning: "cask topped up"
  role: full
  negated: false
  style: terse
- name: P
  args: [carafe]
  arms: []
  meaning: "carafe half full"
  role: halffull
  negated: false
  style: terse
- name: P
  args: [beaker]
  arms: []
  meaning: "beaker half-filled"
  role: halffull
  negated: false
  style: terse
- name: P
  args: [tumbler]
  arms: []
  meaning: "tumbler partly filled"
  role: halffull
  negated: false
  style: terse
- name: P
  args: [casket]
  arms: []
  meaning: "casket open"
  role: open
  negated: false
  style: terse
- name: P
  args: [hatch]
  arms: []
  meaning: "hatch ajar"
  role: open
  negated: false
  style: terse
- name: P
  args: [drawer]
  arms: []
  meaning: "drawer pulled out"
  role: open
  negated: false
  style: terse
- name: P
  args: [trapdoor]
  arms: []
  meaning: "trapdoor shut"
  role: closed
  negated: false
  style: terse
- name: P
  args: [locker]
  arms: []
  meaning: "locker door closed"
  role: closed
  negated: false
  style: terse
- name: P
  args: [skylight]
  arms: []
  meaning: "skylight latched"
  role: closed
  negated: false
  style: terse
- name: P
  args: [lamp]
  arms: []
  meaning: "lamp lit"
  role: switchedon
  negated: false
  style: terse
- name: P
  args: [kiln]
  arms: []
  meaning: "kiln running"
  role: switchedon
  negated: false
  style: terse
- name: P
  args: [fan]
  arms: []
  meaning: "fan on"
  role: switchedon
  negated: false
  style: terse
- name: P
  args: [enlarger]
  arms: []
  meaning: "enlarger off"
  role: switchedoff
  negated: false
  style: terse
- name: P
  args: [heater]
  arms: []
  meaning: "heater powered down"
  role: switchedoff
  negated: false
  style: terse
- name: P
  args: [projector]
  arms: []
  meaning: "projector dark"
  role: switchedoff
  negated: false
  style: terse
- name: P
  args: [robot_arm, jar]
  arms: [robot_arm]
  meaning: "arm reaches jar"
  role: none
  negated: false
  style: terse
- name: P
  args: [vial]
  arms: []
  meaning: "vial fragile"
  role: none
  negated: false
  style: terse
- name: P
  args: [key, strongbox]
  arms: []
  meaning: "key fits strongbox"
  role: none
  negated: false
  style: terse
- name: P
  args: [bead]
  arms: []
  meaning: "bead red"
  role: none
  negated: false
  style: terse
- name: P
  args: [teapot, trivet]
  arms: []
  meaning: "the teapot currently sits squarely upon the iron trivet"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: P
  args: [marionette, stage]
  arms: []
  meaning: "the marionette has been set down on the stage's boards"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: P
  args: [loupe, workbench]
  arms: []
  meaning: "the jeweller's loupe lies flat on the workbench"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: P
  args: [hive_frame, stand]
  arms: []
  meaning: "the hive frame stands upright on its wooden stand"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: P
  args: [robot_arm, counter]
  arms: [robot_arm]
  meaning: "the robot arm works at the galley counter"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: P
  args: [jar, shelf]
  arms: []
  meaning: "the apothecary's jar is perched on the top shelf"
  role: "on"
  order: normal
  negated: false
  style: sentence
- name: P
  args: [scroll, chest]
  arms: []
  meaning: "the scroll has been tucked away inside the cedar chest"
  role: in
  order: normal
  negated: false
  style: sentence
- name: P
  args: [negative, sleeve]
  arms: []
  meaning: "the negative is lodged in its paper sleeve"
  role: in
  order: normal
  negated: false
  style: sentence
- name: P
  args: [loaf, oven]
  arms: []
  meaning: "the loaf is baking inside the oven"
  role: in
  order: normal
  negated: false
  style: sentence
- name: P
  args: [glove, drawer]
  arms: []
  meaning: "the cotton glove was stowed in the top drawer"
  role: in
  order: normal
  negated: false
  style: sentence
- name: P
  args: [claw, ladle]
  arms: [claw]
  meaning: "the robot's claw firmly clutches the ladle"
  role: holding
  order: normal
  negated: false
  style: sentence
- name: P
  args: [gripper, honeycomb]
  arms: [gripper]
  meaning: "the gripper is currently pinching the honeycomb"
  role: holding
  order: normal
  negated: false
  style: sentence
- name: P
  args: [puppet]
  arms: []
  meaning: "the puppet is dangling from the robot's grasp"
  role: holding
  negated: false
  style: sentence
- name: P
  args: [tuning_fork, manipulator]
  arms: [manipulator]
  meaning: "the tuning fork sits in the manipulator's jaws"
  role: holding
  order: reversed
  negated: false
  style: sentence
- name: P
  args: []
  arms: []
  meaning: "the robot's hand currently has nothing in it"
  role: handempty
  negated: false
  style: sentence
- name: P
  args: [effector]
  arms: [effector]
  meaning: "the end effector is free to pick something up"
  role: handempty
  negated: false
  style: sentence
- name: P
  args: []
  arms: []
  meaning: "the gripper has let go of everything it was carrying"
  role: handempty
  negated: false
  style: sentence
- name: P
  args: []
  arms: []
  meaning: "the hand is resting, carrying nothing at the moment"
  role: handempty
  negated: false
  style: sentence
- name: P
  args: [block]
  arms: []
  meaning: "there is nothing piled on the block's upper face"
  role: clear
  negated: false
  style: sentence
- name: P
  args: [tile]
  arms: []
  meaning: "the mahjong tile's top face is unobstructed"
  role: clear
  negated: false
  style: sentence
- name: P
  args: [book]
  arms: []
  meaning: "the book's cover is free of anything stacked upon it"
  role: clear
  negated: false
  style: sentence
- name: P
  args: [developing_tray]
  arms: []
  meaning: "the developing tray currently holds no chemical"
  role: empty
  negated: false
  style: sentence
- name: P
  args: [mat]
  arms: []
  meaning: "the cutting mat has nothing lying on it"
  role: empty
  negated: false
  style: sentence
- name: P
  args: [hamper]
  arms: []
  meaning: "the wicker hamper has been emptied out completely"
  role: empty
  negated: false
  style: sentence
- name: P
  args: [coaster]
  arms: []
  meaning: "the coaster is bare, with nothing set on it"
  role: empty
  negated: false
  style: sentence
- name: P
  args: [kettle]
  arms: []
  meaning: "the copper kettle is filled right up to the brim with water"
  role: full
  negated: false
  style: sentence
- name: P
  args: [jug]
  arms: []
  meaning: "the milk jug holds as much milk as it can"
  role: full
  negated: false
  style: sentence
- name: P
  args: [watering_can]
  arms: []
  meaning: "the watering can has been filled all the way"
  role: full
  negated: false
  style: sentence
- name: P
  args: [decanter]
  arms: []
  meaning: "the decanter is roughly half full of port"
  role: halffull
  negated: false
  style: sentence
- name: P
  args: [vat]
  arms: []
  meaning: "the dye vat has been filled to about its midpoint"
  role: halffull
  negated: false
  style: sentence
- name: P
  args: [ewer]
  arms: []
  meaning: "there is some water in the ewer, but it is not full"
  role: halffull
  negated: false
  style: sentence
- name: P
  args: [casket]
  arms: []
  meaning: "the casket's hinged lid has been raised"
  role: open
  negated: false
  style: sentence
- name: P
  args: [oven]
  arms: []
  meaning: "the galley oven's door stands wide open"
  role: open
  negated: false
  style: sentence
- name: P
  args: [cabinet]
  arms: []
  meaning: "the apothecary cabinet has its doors swung open"
  role: open
  negated: false
  style: sentence
- name: P
  args: [hatch]
  arms: []
  meaning: "the cargo hatch is firmly shut"
  role: closed
  negated: false
  style: sentence
- name: P
  args: [drawer]
  arms: []
  meaning: "the tool drawer has been pushed all the way in"
  role: closed
  negated: false
  style: sentence
- name: P
  args: [hive]
  arms: []
  meaning: "the hive's lid has been put back on"
  role: closed
  negated: false
  style: sentence
- name: P
  args: [safelight]
  arms: []
  meaning: "the darkroom's red safelight is glowing"
  role: switchedon
  negated: false
  style: sentence
- name: P
  args: [hotplate]
  arms: []
  meaning: "the hotplate has been turned on and is heating"
  role: switchedon
  negated: false
  style: sentence
- name: P
  args: [seed_press]
  arms: []
  meaning: "the seed press is powered and whirring"
  role: switchedon
  negated: false
  style: sentence
- name: P
  args: [kettle]
  arms: []
  meaning: "the electric kettle is on and coming to the boil"
  role: switchedon
  negated: false
  style: sentence
- name: P
  args: [radio]
  arms: []
  meaning: "the galley radio has been switched off"
  role: switchedoff
  negated: false
  style: sentence
- name: P
  args: [spotlight]
  arms: []
  meaning: "the theatre spotlight is dark at the moment"
  role: switchedoff
  negated: false
  style: sentence
- name: P
  args: [mixer]
  arms: []
  meaning: "the stand mixer has been shut down and is silent"
  role: switchedoff
  negated: false
  style: sentence
- name: P
  args: [robot_arm, shelf]
  arms: [robot_arm]
  meaning: "the robot arm is able to reach the upper shelf"
  role: none
  negated: false
  style: sentence
- name: P
  args: [ring, casket]
  arms: []
  meaning: "the ring belongs to that particular casket"
  role: none
  negated: false
  style: sentence
- name: P
  args: []
  arms: []
  meaning: "decanting the port requires both hands"
  role: none
  negated: false
  style: sentence
- name: P
  args: [block]
  arms: []
  meaning: "the block is painted a deep blue"
  role: none
  negated: false
  style: sentence
- name: P
  args: [shelf, jar]
  arms: []
  meaning: "the shelf holds up the jar"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [tray, cup]
  arms: []
  meaning: "the tray has the cup on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [cushion, ring]
  arms: []
  meaning: "the velvet cushion bears the ring"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [trestle, plank]
  arms: []
  meaning: "the trestle supports the plank"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [conveyor, sachet]
  arms: []
  meaning: "the conveyor belt carries the sachet on its surface"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [stage, puppet]
  arms: []
  meaning: "the stage has a puppet standing on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [counter, loaf]
  arms: []
  meaning: "the galley counter is where the loaf lies"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [plinth, bust]
  arms: []
  meaning: "the plinth is topped by the bust"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [weigh_pan, sachet]
  arms: []
  meaning: "the weigh pan has a sachet sitting on it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [square, pawn]
  arms: []
  meaning: "the square is occupied by the pawn"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [block, block]
  arms: []
  meaning: "the first block has the second block stacked on top of it"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [pallet, crate]
  arms: []
  meaning: "the pallet underneath supports the crate"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [saucer, cup]
  arms: []
  meaning: "the saucer cradles the cup"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [windowsill, flowerpot]
  arms: []
  meaning: "the windowsill bears the flowerpot's weight"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [workbench, robot_arm]
  arms: [robot_arm]
  meaning: "the workbench is where the robot arm is stationed"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [easel, canvas]
  arms: []
  meaning: "the easel props up the canvas"
  role: "on"
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [chest, scroll]
  arms: []
  meaning: "the chest encloses the scroll"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [bin, card]
  arms: []
  meaning: "the bin contains the card"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [fridge, cheese]
  arms: []
  meaning: "the fridge has the cheese inside"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [tin, biscuit]
  arms: []
  meaning: "the tin houses the biscuit"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [drawer, spoon]
  arms: []
  meaning: "the drawer holds the spoon"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [casket, brooch]
  arms: []
  meaning: "the casket keeps the brooch inside it"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [oven, tart]
  arms: []
  meaning: "the oven has the tart baking in it"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [crate, melon]
  arms: []
  meaning: "the crate has a melon packed within"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [piece_box, queen]
  arms: []
  meaning: "the piece box stores the queen"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [hive_body, frame]
  arms: []
  meaning: "the hive body encloses the frame"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [developing_tank, reel]
  arms: []
  meaning: "the developing tank has the film reel sealed inside"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [basket, egg]
  arms: []
  meaning: "the basket has the egg nestled inside"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [locker, parcel]
  arms: []
  meaning: "the locker is where the parcel is stowed"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [coffer, coin]
  arms: []
  meaning: "the coffer shelters the coin within its walls"
  role: in
  order: reversed
  negated: false
  style: support_first
- name: P
  args: [tongs, egg]
  arms: [tongs]
  meaning: "the tongs cradle the egg"
  role: holding
  order: normal
  negated: false
  style: support_first
- name: P
  args: [claw, parcel]
  arms: [claw]
  meaning: "the claw has the parcel in its grip"
  role: holding
  order: normal
  negated: false
  style: support_first
- name: P
  args: [hand, lantern]
  arms: [hand]
  meaning: "the hand carries the lantern aloft"
  role: holding
  order: normal
  negated: false
  style: support_first
- name: P
  args: [gripper, sachet]
  arms: [gripper]
  meaning: "the gripper has a firm hold of the sachet"
  role: holding
  order: normal
  negated: false
  style: support_first
- name: P
  args: [pad]
  arms: []
  meaning: "the pad has nothing on it"
  role: empty
  negated: false
  style: support_first
- name: P
  args: [drawer]
  arms: []
  meaning: "the drawer has nothing in it"
  role: empty
  negated: false
  style: support_first
- name: P
  args: [pigeonhole]
  arms: []
  meaning: "the pigeonhole holds no letter"
  role: empty
  negated: false
  style: support_first
- name: P
  args: [brick]
  arms: []
  meaning: "the brick has nothing stacked on it"
  role: clear
  negated: false
  style: support_first
- name: P
  args: [cube]
  arms: []
  meaning: "the cube carries nothing on its top"
  role: clear
  negated: false
  style: support_first
- name: P
  args: [decanter]
  arms: []
  meaning: "the decanter brims with wine"
  role: full
  negated: false
  style: support_first
- name: P
  args: [basin]
  arms: []
  meaning: "the basin has water up to half its depth"
  role: halffull
  negated: false
  style: support_first
- name: P
  args: [puck, tray]
  arms: []
  meaning: "the puck is supported by the tray"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: P
  args: [vase, mantelpiece]
  arms: []
  meaning: "the vase has been placed upon the mantelpiece"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: P
  args: [sachet, weigh_cell]
  arms: []
  meaning: "the sachet is set down on the weigh cell"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: P
  args: [bishop, square]
  arms: []
  meaning: "the bishop is positioned on the square"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: P
  args: [candle, ledge]
  arms: []
  meaning: "the candle is propped on the ledge"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: P
  args: [crown, cushion]
  arms: []
  meaning: "the crown is displayed on the cushion"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: P
  args: [lens, cloth]
  arms: []
  meaning: "the lens is laid upon the cloth"
  role: "on"
  order: normal
  negated: false
  style: passive
- name: P
  args: [plate, brick]
  arms: []
  meaning: "the plate is weighed down by the brick"
  role: "on"
  order: reversed
  negated: false
  style: passive
- name: P
  args: [mat, kettle]
  arms: []
  meaning: "the mat is covered by the kettle"
  role: "on"
  order: reversed
  negated: false
  style: passive
- name: P
  args: [scroll, chest]
  arms: []
  meaning: "the scroll is enclosed in the chest"
  role: in
  order: normal
  negated: false
  style: passive
- name: P
  args: [ring, casket]
  arms: []
  meaning: "the ring is kept inside the casket"
  role: in
  order: normal
  negated: false
  style: passive
- name: P
  args: [print, folder]
  arms: []
  meaning: "the print is filed in the folder"
  role: in
  order: normal
  negated: false
  style: passive
- name: P
  args: [jam_jar, cupboard]
  arms: []
  meaning: "the jam jar has been stowed in the cupboard"
  role: in
  order: normal
  negated: false
  style: passive
- name: P
  args: [pie, oven]
  arms: []
  meaning: "the pie is being baked in the oven"
  role: in
  order: normal
  negated: false
  style: passive
- name: P
  args: [bulb, pot]
  arms: []
  meaning: "the bulb is buried in the pot"
  role: in
  order: normal
  negated: false
  style: passive
- name: P
  args: [spool, case]
  arms: []
  meaning: "the spool is packed into the case"
  role: in
  order: normal
  negated: false
  style: passive
- name: P
  args: [chest, blanket]
  arms: []
  meaning: "the chest is occupied by the blanket"
  role: in
  order: reversed
  negated: false
  style: passive
- name: P
  args: [vial, claw]
  arms: [claw]
  meaning: "the vial is being held by the claw"
  role: holding
  order: reversed
  negated: false
  style: passive
- name: P
  args: [parcel, claw]
  arms: [claw]
  meaning: "the parcel is held by the claw"
  role: holding
  order: reversed
  negated: false
  style: passive
- name: P
  args: [egg, gripper]
  arms: [gripper]
  meaning: "the egg is cradled by the gripper"
  role: holding
  order: reversed
  negated: false
  style: passive
- name: P
  args: [chisel, manipulator]
  arms: [manipulator]
  meaning: "the chisel is clutched by the manipulator"
  role: holding
  order: reversed
  negated: false
  style: passive
- name: P
  args: [thread, pincer]
  arms: [pincer]
  meaning: "the thread is pinched between the pincer's fingers"
  role: holding
  order: reversed
  negated: false
  style: passive
- name: P
  args: [bowl, hand]
  arms: [hand]
  meaning: "the bowl is supported by the hand"
  role: holding
  order: reversed
  negated: false
  style: passive
- name: P
  args: [mallet, robot_arm]
  arms: [robot_arm]
  meaning: "the mallet has been picked up by the arm"
  role: holding
  order: reversed
  negated: false
  style: passive
- name: P
  args: [ladle]
  arms: []
  meaning: "the ladle is being carried"
  role: holding
  negated: false
  style: passive
- name: P
  args: [puppet]
  arms: []
  meaning: "the puppet has been lifted and is held aloft"
  role: holding
  negated: false
  style: passive
- name: P
  args: [key]
  arms: []
  meaning: "the key is grasped by the robot"
  role: holding
  negated: false
  style: passive
- name: P
  args: []
  arms: []
  meaning: "the gripper has been emptied"
  role: handempty
  negated: false
  style: passive
- name: P
  args: [claw]
  arms: [claw]
  meaning: "the claw has been relieved of its load"
  role: handempty
  negated: false
  style: passive
- name: P
  args: [hatch]
  arms: []
  meaning: "the hatch has been opened"
  role: open
  negated: false
  style: passive
- name: P
  args: [casket]
  arms: []
  meaning: "the casket's lid has been lifted"
  role: open
  negated: false
  style: passive
- name: P
  args: [drawer]
  arms: []
  meaning: "the drawer has been drawn out"
  role: open
  negated: false
  style: passive
- name: P
  args: [oven]
  arms: []
  meaning: "the oven door has been shut"
  role: closed
  negated: false
  style: passive
- name: P
  args: [casket]
  arms: []
  meaning: "the casket's lid is lowered"
  role: closed
  negated: false
  style: passive
- name: P
  args: [hatch]
  arms: []
  meaning: "the hatch has been swung shut"
  role: closed
  negated: false
  style: passive
- name: P
  args: [kiln]
  arms: []
  meaning: "the kiln has been switched on"
  role: switchedon
  negated: false
  style: passive
- name: P
  args: [lamp]
  arms: []
  meaning: "the lamp has been lit"
  role: switchedon
  negated: false
  style: passive
- name: P
  args: [extractor]
  arms: []
  meaning: "the extractor fan is powered up"
  role: switchedon
  negated: false
  style: passive
- name: P
  args: [projector]
  arms: []
  meaning: "the projector has been turned off"
  role: switchedoff
  negated: false
  style: passive
- name: P
  args: [burner]
  arms: []
  meaning: "the burner has been extinguished"
  role: switchedoff
  negated: false
  style: passive
- name: P
  args: [jug]
  arms: []
  meaning: "the jug has been filled to the brim"
  role: full
  negated: false
  style: passive
- name: P
  args: [trough]
  arms: []
  meaning: "the trough is filled with water all the way up"
  role: full
  negated: false
  style: passive
- name: P
  args: [beaker]
  arms: []
  meaning: "the beaker has been half filled"
  role: halffull
  negated: false
  style: passive
- name: P
  args: [pitcher]
  arms: []
  meaning: "the pitcher has been partly filled"
  role: halffull
  negated: false
  style: passive
- name: P
  args: [vat]
  arms: []
  meaning: "the vat has been drained"
  role: empty
  negated: false
  style: passive
- name: P
  args: [slot]
  arms: []
  meaning: "the slot has been cleared of its sachet"
  role: empty
  negated: false
  style: passive
- name: P
  args: [block]
  arms: []
  meaning: "the block is not covered by anything"
  role: clear
  negated: false
  style: passive
- name: P
  args: [brick]
  arms: []
  meaning: "the brick is topped by nothing"
  role: clear
  negated: false
  style: passive
- name: P
  args: [jar]
  arms: []
  meaning: "the jar is needed by the recipe"
  role: none
  negated: false
  style: passive
- name: P
  args: [key]
  arms: []
  meaning: "the key is owned by the caretaker"
  role: none
  negated: false
  style: passive
- name: P
  args: []
  arms: []
  meaning: "the gripper is not holding anything"
  role: handempty
  negated: false
  style: negated
- name: P
  args: [claw]
  arms: [claw]
  meaning: "the claw isn't carrying anything"
  role: handempty
  negated: false
  style: negated
- name: P
  args: []
  arms: []
  meaning: "nothing is in the robot's hand"
  role: handempty
  negated: false
  style: negated
- name: P
  args: [pincer]
  arms: [pincer]
  meaning: "the pincer grips no object"
  role: handempty
  negated: false
  style: negated
- name: P
  args: [grabber]
  arms: [grabber]
  meaning: "the grabber is not free"
  role: handempty
  negated: true
  style: negated
- name: P
  args: []
  arms: []
  meaning: "the hand is not empty"
  role: handempty
  negated: true
  style: negated
- name: P
  args: []
  arms: []
  meaning: "the gripper is without a load"
  role: handempty
  negated: false
  style: negated
- name: P
  args: [tongs]
  arms: [tongs]
  meaning: "the tongs are unburdened"
  role: handempty
  negated: false
  style: negated
- name: P
  args: [pad]
  arms: []
  meaning: "nothing lies on the pad"
  role: empty
  negated: false
  style: negated
- name: P
  args: [bin]
  arms: []
  meaning: "the bin does not contain anything"
  role: empty
  negated: false
  style: negated
- name: P
  args: [square]
  arms: []
  meaning: "no piece stands on the square"
  role: empty
  negated: false
  style: negated
- name: P
  args: [box]
  arms: []
  meaning: "the box is not empty"
  role: empty
  negated: true
  style: negated
- name: P
  args: [vat]
  arms: []
  meaning: "the vat is non-empty"
  role: empty
  negated: true
  style: negated
- name: P
  args: [jug]
  arms: []
  meaning: "there is no milk left in the jug"
  role: empty
  negated: false
  style: negated
- name: P
  args: [berth]
  arms: []
  meaning: "the berth is unoccupied"
  role: empty
  negated: false
  style: negated
- name: P
  args: [carafe]
  arms: []
  meaning: "the carafe holds no water at all"
  role: empty
  negated: false
  style: negated
- name: P
  args: [cube]
  arms: []
  meaning: "no block sits atop the cube"
  role: clear
  negated: false
  style: negated
- name: P
  args: [drum]
  arms: []
  meaning: "nothing is stacked on the drum"
  role: clear
  negated: false
  style: negated
- name: P
  args: [tile]
  arms: []
  meaning: "the tile has no other tile resting on it"
  role: clear
  negated: false
  style: negated
- name: P
  args: [block]
  arms: []
  meaning: "something is sitting on top of the block"
  role: clear
  negated: true
  style: negated
- name: P
  args: [lamp]
  arms: []
  meaning: "the lamp is not switched on"
  role: switchedoff
  negated: false
  style: negated
- name: P
  args: [lantern]
  arms: []
  meaning: "the lantern is unlit"
  role: switchedoff
  negated: false
  style: negated
- name: P
  args: [oven]
  arms: []
  meaning: "the oven isn't running"
  role: switchedoff
  negated: false
  style: negated
- name: P
  args: [radio]
  arms: []
  meaning: "the radio is not turned on"
  role: switchedoff
  negated: false
  style: negated
- name: P
  args: [kiln]
  arms: []
  meaning: "the kiln has no power flowing to it"
  role: switchedoff
  negated: false
  style: negated
- name: P
  args: [heater]
  arms: []
  meaning: "the heater is not off"
  role: switchedon
  negated: false
  style: negated
- name: P
  args: [projector]
  arms: []
  meaning: "the projector is not switched off"
  role: switchedon
  negated: false
  style: negated
- name: P
  args: [fan]
  arms: []
  meaning: "the fan is not switched off"
  role: switchedoff
  negated: true
  style: negated
- name: P
  args: [hatch]
  arms: []
  meaning: "the hatch is not open"
  role: closed
  negated: false
  style: negated
- name: P
  args: [drawer]
  arms: []
  meaning: "the drawer is not shut"
  role: open
  negated: false
  style: negated
- name: P
  args: [cabinet]
  arms: []
  meaning: "the cabinet door is unopened"
  role: closed
  negated: false
  style: negated
- name: P
  args: [casket]
  arms: []
  meaning: "the casket's lid is not raised"
  role: open
  negated: true
  style: negated
- name: P
  args: [gate]
  arms: []
  meaning: "the gate is not closed"
  role: closed
  negated: true
  style: negated
- name: P
  args: [hatch]
  arms: []
  meaning: "the hatch is no longer shut"
  role: open
  negated: false
  style: negated
- name: P
  args: [flask]
  arms: []
  meaning: "the flask is not full"
  role: full
  negated: true
  style: negated
- name: P
  args: [cask]
  arms: []
  meaning: "the cask isn't filled to the top"
  role: full
  negated: true
  style: negated
- name: P
  args: [beaker]
  arms: []
  meaning: "the beaker is not half full"
  role: halffull
  negated: true
  style: negated
- name: P
  args: [tumbler]
  arms: []
  meaning: "the tumbler is neither empty nor full but somewhere in between"
  role: halffull
  negated: false
  style: negated
- name: P
  args: [cup, tray]
  arms: []
  meaning: "the cup is not on the tray"
  role: "on"
  order: normal
  negated: true
  style: negated
- name: P
  args: [shelf, jar]
  arms: []
  meaning: "the shelf does not support the jar"
  role: "on"
  order: reversed
  negated: true
  style: negated
- name: P
  args: [card, bin]
  arms: []
  meaning: "the card is not inside the bin"
  role: in
  order: normal
  negated: true
  style: negated
- name: P
  args: [chest, scroll]
  arms: []
  meaning: "the chest no longer contains the scroll"
  role: in
  order: reversed
  negated: true
  style: negated
- name: P
  args: [mug]
  arms: []
  meaning: "the mug is not held"
  role: holding
  negated: true
  style: negated
- name: P
  args: [claw, vial]
  arms: [claw]
  meaning: "the claw is not gripping the vial"
  role: holding
  order: normal
  negated: true
  style: negated
- name: P
  args: [parcel, claw]
  arms: [claw]
  meaning: "the parcel isn't held by the claw"
  role: holding
  order: reversed
  negated: true
  style: negated
- name: P
  args: [vial]
  arms: []
  meaning: "the vial is not fragile"
  role: none
  negated: false
  style: negated
- name: P
  args: [robot_arm, jar]
  arms: [robot_arm]
  meaning: "the arm cannot reach the jar"
  role: none
  negated: false
  style: negated
- name: P
  args: [ring]
  arms: []
  meaning: "the ring is not the one to be packed"
  role: none
  negated: false
  style: negated
- name: P
  args: [robot_arm, hive]
  arms: [robot_arm]
  meaning: "the arm is able to get at the hive"
  role: none
  negated: false
  style: none
- name: P
  args: []
  arms: []
  meaning: "pouring needs two hands"
  role: none
  negated: false
  style: none
- name: P
  args: [teacup]
  arms: []
  meaning: "the teacup is easily broken"
  role: none
  negated: false
  style: none
- name: P
  args: [key, strongbox]
  arms: []
  meaning: "the brass key opens that strongbox"
  role: none
  negated: false
  style: none
- name: P
  args: [piece]
  arms: []
  meaning: "the piece is white"
  role: none
  negated: false
  style: none
- name: P
  args: [piece, square]
  arms: []
  meaning: "the piece's home is that square"
  role: none
  negated: false
  style: none
- name: P
  args: [sachet]
  arms: []
  meaning: "the sachet weighs exactly fifty grams"
  role: none
  negated: false
  style: none
- name: P
  args: [ring]
  arms: []
  meaning: "the ring is made of gold"
  role: none
  negated: false
  style: none
- name: P
  args: [puppet, puppet]
  arms: []
  meaning: "the two puppets play the same character"
  role: none
  negated: false
  style: none
- name: P
  args: [bowl, bowl]
  arms: []
  meaning: "the first bowl is the same object as the second"
  role: none
  negated: false
  style: none
- name: P
  args: [claw, claw]
  arms: [claw]
  meaning: "the two claws are different arms"
  role: none
  negated: false
  style: none
- name: P
  args: [film]
  arms: []
  meaning: "the film is sensitive to light"
  role: none
  negated: false
  style: none
- name: P
  args: [robot_arm, drawer]
  arms: [robot_arm]
  meaning: "the arm is allowed to open the drawer"
  role: none
  negated: false
  style: none
- name: P
  args: [oven]
  arms: []
  meaning: "the oven is the one used for baking bread"
  role: none
  negated: false
  style: none
- name: P
  args: [lid, casket]
  arms: []
  meaning: "the lid fits the casket"
  role: none
  negated: false
  style: none
- name: P
  args: [workbench, shelf]
  arms: []
  meaning: "the workbench stands next to the shelf"
  role: none
  negated: false
  style: none
- name: P
  args: []
  arms: []
  meaning: "the task requires steady hands"
  role: none
  negated: false
  style: none
- name: P
  args: [vial]
  arms: []
  meaning: "the vial is labelled with a poison warning"
  role: none
  negated: false
  style: none
- name: P
  args: [hive_frame]
  arms: []
  meaning: "the frame is ready to be harvested"
  role: none
  negated: false
  style: none
- name: P
  args: [jar, jar]
  arms: []
  meaning: "the first jar is heavier than the second"
  role: none
  negated: false
  style: none
- name: P
  args: [cup]
  arms: []
  meaning: "the cup is reserved for the guest of honour"
  role: none
  negated: false
  style: none
- name: P
  args: [kettle]
  arms: []
  meaning: "the kettle is made of cast iron"
  role: none
  negated: false
  style: none
- name: P
  args: [tray]
  arms: []
  meaning: "the tray is wide enough for two cups"
  role: none
  negated: false
  style: none
- name: P
  args: [robot_arm, tray]
  arms: [robot_arm]
  meaning: "the arm is strong enough to lift the tray"
  role: none
  negated: false
  style: none
- name: P
  args: [parcel]
  arms: []
  meaning: "the parcel is addressed to the ward"
  role: none
  negated: false
  style: none
- name: P
  args: [pawn]
  arms: []
  meaning: "the pawn belongs to the white side"
  role: none
  negated: false
  style: none
- name: P
  args: [ring, ring]
  arms: []
  meaning: "the ring matches the other ring"
  role: none
  negated: false
  style: none
- name: P
  args: [square]
  arms: []
  meaning: "the square is a dark square"
  role: none
  negated: false
  style: none
- name: P
  args: []
  arms: []
  meaning: "the workshop is quiet today"
  role: none
  negated: false
  style: none
- name: P
  args: [brush]
  arms: []
  meaning: "the brush is a size-four sable"
  role: none
  negated: false
  style: none
- name: P
  args: [sachet, sachet]
  arms: []
  meaning: "the first sachet should be weighed before the second"
  role: none
  negated: false
  style: none
- name: P
  args: [lamp]
  arms: []
  meaning: "the lamp uses a twelve-volt bulb"
  role: none
  negated: false
  style: none
- name: P
  args: [robot_arm]
  arms: [robot_arm]
  meaning: "the arm is the left one"
  role: none
  negated: false
  style: none
- name: P
  args: [drawer]
  arms: []
  meaning: "the drawer is labelled 'spoons'"
  role: none
  negated: false
  style: none
- name: P
  args: [jar, shelf]
  arms: []
  meaning: "the jar is meant to go on the shelf"
  role: none
  negated: false
  style: none
- name: P
  args: [hive]
  arms: []
  meaning: "the hive is home to a queen bee"
  role: none
  negated: false
  style: none
- name: P
  args: [whisk]
  arms: []
  meaning: "the whisk is carved from bamboo"
  role: none
  negated: false
  style: none
- name: P
  args: [scroll, chest]
  arms: []
  meaning: "the scroll is older than the chest"
  role: none
  negated: false
  style: none
- name: P
  args: [puppet]
  arms: []
  meaning: "the puppet is used in the second act"
  role: none
  negated: false
  style: none
- name: P
  args: []
  arms: []
  meaning: "the ward is busy in the mornings"
  role: none
  negated: false
  style: none
- name: PuckAtopTray
  args: [puck, tray]
  arms: []
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: rests_on
  args: [vase, shelf]
  arms: []
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: SitsUpon
  args: [cup, saucer]
  arms: []
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: TrayBearsPuck
  args: [tray, puck]
  arms: []
  meaning: ""
  role: "on"
  order: reversed
  negated: false
  style: name_only
- name: shelf_supports
  args: [shelf, jar]
  arms: []
  meaning: ""
  role: "on"
  order: reversed
  negated: false
  style: name_only
- name: PlacedOnCell
  args: [sachet, weigh_cell]
  arms: []
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: stationed_at
  args: [robot_arm, workbench]
  arms: [robot_arm]
  meaning: ""
  role: "on"
  order: normal
  negated: false
  style: name_only
- name: lies_beneath
  args: [coaster, mug]
  arms: []
  meaning: ""
  role: "on"
  order: reversed
  negated: false
  style: name_only
- name: CardInBin
  args: [card, bin]
  arms: []
  meaning: ""
  role: in
  order: normal
  negated: false
  style: name_only
- name: tucked_inside
  args: [scroll, chest]
  arms: []
  meaning: ""
  role: in
  order: normal
  negated: false
  style: name_only
- name: StowedIn
  args: [jar, cupboard]
  arms: []
  meaning: ""
  role: in
  order: normal
  negated: false
  style: name_only
- name: BinContains
  args: [bin, card]
  arms: []
  meaning: ""
  role: in
  order: reversed
  negated: false
  style: name_only
- name: encloses
  args: [casket, ring]
  arms: []
  meaning: ""
  role: in
  order: reversed
  negated: false
  style: name_only
- name: housed_in
  args: [cheese, fridge]
  arms: []
  meaning: ""
  role: in
  order: normal
  negated: false
  style: name_only
- name: ClawGrips
  args: [claw, vial]
  arms: [claw]
  meaning: ""
  role: holding
  order: normal
  negated: false
  style: name_only
- name: HeldBy
  args: [vial, claw]
  arms: [claw]
  meaning: ""
  role: holding
  order: reversed
  negated: false
  style: name_only
- name: is_carrying
  args: [robot_arm, tray]
  arms: [robot_arm]
  meaning: ""
  role: holding
  order: normal
  negated: false
  style: name_only
- name: Grasped
  args: [spoon]
  arms: []
  meaning: ""
  role: holding
  negated: false
  style: name_only
- name: in_hand
  args: [chisel]
  arms: []
  meaning: ""
  role: holding
  negated: false
  style: name_only
- name: clutched_by
  args: [egg, gripper]
  arms: [gripper]
  meaning: ""
  role: holding
  order: reversed
  negated: false
  style: name_only
- name: GrabberEmpty
  args: []
  arms: []
  meaning: ""
  role: handempty
  negated: false
  style: name_only
- name: hand_free
  args: [hand]
  arms: [hand]
  meaning: ""
  role: handempty
  negated: false
  style: name_only
- name: ClawIdle
  args: [claw]
  arms: [claw]
  meaning: ""
  role: handempty
  negated: false
  style: name_only
- name: NothingHeld
  args: []
  arms: []
  meaning: ""
  role: handempty
  negated: false
  style: name_only
- name: TopClear
  args: [block]
  arms: []
  meaning: ""
  role: clear
  negated: false
  style: name_only
- name: nothing_atop
  args: [brick]
  arms: []
  meaning: ""
  role: clear
  negated: false
  style: name_only
- name: IsTopFree
  args: [cube]
  arms: []
  meaning: ""
  role: clear
  negated: false
  style: name_only
- name: uncovered
  args: [tile]
  arms: []
  meaning: ""
  role: clear
  negated: false
  style: name_only
- name: CellVacant
  args: [weigh_cell]
  arms: []
  meaning: ""
  role: empty
  negated: false
  style: name_only
- name: pad_bare
  args: [pad]
  arms: []
  meaning: ""
  role: empty
  negated: false
  style: name_only
- name: IsUnoccupied
  args: [square]
  arms: []
  meaning: ""
  role: empty
  negated: false
  style: name_only
- name: drained
  args: [vat]
  arms: []
  meaning: ""
  role: empty
  negated: false
  style: name_only
- name: BinIsNotEmpty
  args: [bin]
  arms: []
  meaning: ""
  role: empty
  negated: true
  style: name_only
- name: KettleBrimming
  args: [kettle]
  arms: []
  meaning: ""
  role: full
  negated: false
  style: name_only
- name: filled_to_brim
  args: [jug]
  arms: []
  meaning: ""
  role: full
  negated: false
  style: name_only
- name: topped_up
  args: [cask]
  arms: []
  meaning: ""
  role: full
  negated: false
  style: name_only
- name: ToTheBrim
  args: [ewer]
  arms: []
  meaning: ""
  role: full
  negated: false
  style: name_only
- name: JugHalfFilled
  args: [jug]
  arms: []
  meaning: ""
  role: halffull
  negated: false
  style: name_only
- name: partly_filled
  args: [beaker]
  arms: []
  meaning: ""
  role: halffull
  negated: false
  style: name_only
- name: HalfLevel
  args: [basin]
  arms: []
  meaning: ""
  role: halffull
  negated: false
  style: name_only
- name: lid_raised
  args: [casket]
  arms: []
  meaning: ""
  role: open
  negated: false
  style: name_only
- name: HatchAjar
  args: [hatch]
  arms: []
  meaning: ""
  role: open
  negated: false
  style: name_only
- name: drawer_pulled_out
  args: [drawer]
  arms: []
  meaning: ""
  role: open
  negated: false
  style: name_only
- name: SwungOpen
  args: [door]
  arms: []
  meaning: ""
  role: open
  negated: false
  style: name_only
- name: lid_lowered
  args: [casket]
  arms: []
  meaning: ""
  role: closed
  negated: false
  style: name_only
- name: HatchShut
  args: [hatch]
  arms: []
  meaning: ""
  role: closed
  negated: false
  style: name_only
- name: pushed_in
  args: [drawer]
  arms: []
  meaning: ""
  role: closed
  negated: false
  style: name_only
- name: IsLatched
  args: [gate]
  arms: []
  meaning: ""
  role: closed
  negated: false
  style: name_only
- name: toggled_on
  args: [lamp]
  arms: []
  meaning: ""
  role: switchedon
  negated: false
  style: name_only
- name: PoweredUp
  args: [kiln]
  arms: []
  meaning: ""
  role: switchedon
  negated: false
  style: name_only
- name: is_lit
  args: [lantern]
  arms: []
  meaning: ""
  role: switchedon
  negated: false
  style: name_only
- name: toggled_off
  args: [fan]
  arms: []
  meaning: ""
  role: switchedoff
  negated: false
  style: name_only
- name: PoweredDown
  args: [projector]
  arms: []
  meaning: ""
  role: switchedoff
  negated: false
  style: name_only
- name: lamp_unlit
  args: [lamp]
  arms: []
  meaning: ""
  role: switchedoff
  negated: false
  style: name_only
- name: CanReach
  args: [robot_arm, jar]
  arms: [robot_arm]
  meaning: ""
  role: none
  negated: false
  style: name_only
- name: IsFragile
  args: [teacup]
  arms: []
  meaning: ""
  role: none
  negated: false
  style: name_only
- name: belongs_to
  args: [key, casket]
  arms: []
  meaning: ""
  role: none
  negated: false
  style: name_only
- name: SameAs
  args: [piece, piece]
  arms: []
  meaning: ""
  role: none
  negated: false
  style: name_only
- name: home_square
  args: [pawn, square]
  arms: []
  meaning: ""
  role: none
  negated: false
  style: name_only
- name: needs_two_hands
  args: []
  arms: []
  meaning: ""
  role: none
  negated: false
  style: name_only
