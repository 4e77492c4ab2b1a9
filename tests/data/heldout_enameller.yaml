version: 1
name: enameller
description: >-
  An enameller's workshop. A mobile robot drives between a small round table,
  the work stand, an enamelling furnace with a door and a power button, and a
  chiffonier whose top drawer slides out. Small pieces of jewellery are fired
  in the furnace or put away in the drawer.
platform: mobile
types:
  trinket: object
  recess: object
  forge: recess
  furnishing: object
objects:
  brooch: {type: trinket, description: "an enamelled copper brooch, 4 x 3 x 1 cm"}
  locket: {type: trinket, description: "a small oval silver locket, 3 x 2.5 x 1 cm"}
  cameo: {type: trinket, description: "a carved shell cameo, 4 x 3 x 1 cm"}
  muffle: {type: forge, description: "a small enamelling furnace with a hinged front door and an on/off button"}
  chiffonier: {type: recess, description: "the top drawer of a tall chiffonier, which slides out"}
  gueridon: {type: furnishing, description: "a small round table by the window"}
  workstand: {type: furnishing, description: "the enameller's work stand with a leather top"}
predicates:
  Unemployed: {args: [], meaning: "the robot's gripper is holding nothing"}
  Hefts: {args: [trinket], meaning: "the robot has lifted the piece and holds it in its gripper"}
  Reclines: {args: [trinket, furnishing], meaning: "the piece is lying on the table"}
  Lodged: {args: [trinket, recess], meaning: "the piece is inside the furnace or the drawer"}
  Unshuttered: {args: [recess], meaning: "the furnace door is not closed, or the drawer has been pulled out"}
  Secured: {args: [recess], meaning: "the furnace door is shut, or the drawer is pushed in"}
  Kindled: {args: [forge], meaning: "the furnace is switched on"}
  Doused: {args: [forge], meaning: "the furnace has been switched off"}
init:
  - Unemployed()
  - Reclines(brooch, gueridon)
  - Reclines(locket, gueridon)
  - Reclines(cameo, workstand)
  - Secured(muffle)
  - Secured(chiffonier)
  - Doused(muffle)
goals:
  easy: ["Lodged(brooch, muffle)", "Kindled(muffle)"]
  medium: ["Lodged(cameo, chiffonier)", "Secured(chiffonier)"]
  hard:
    - Lodged(locket, muffle)
    - Lodged(cameo, chiffonier)
    - Reclines(brooch, workstand)
    - Kindled(muffle)
