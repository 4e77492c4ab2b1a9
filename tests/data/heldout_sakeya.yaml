version: 1
name: sakeya
description: >-
  A small sake house. A mobile robot drives between the serving bar, a low
  table in the tatami room and a wall cupboard with a hinged door. Two flasks
  of sake wait on the bar; two empty cups stand on the low table.
platform: mobile
types:
  crockery: object
  furnishing: object
  ambry: object
objects:
  tokkuri: {type: crockery, description: "a slender ceramic sake flask, full, 5.5 cm across and 13 cm tall"}
  choshi: {type: crockery, description: "a slim pewter sake flask, full, 5 cm across and 12 cm tall"}
  ochoko: {type: crockery, description: "a small empty sake cup, 5 cm across and 4 cm tall"}
  guinomi: {type: crockery, description: "a wider empty sake cup, 6 cm across and 5 cm tall"}
  hinoki: {type: furnishing, description: "the cypress-wood serving bar"}
  chabudai: {type: furnishing, description: "the low table in the tatami room"}
  todana: {type: ambry, description: "a wall cupboard with a hinged wooden door"}
predicates:
  Carefree: {args: [], meaning: "nothing is in the robot's gripper"}
  Totes: {args: [crockery], meaning: "the robot is carrying the vessel in its gripper"}
  Perched: {args: [crockery, furnishing], meaning: "the vessel stands on the table"}
  Tucked: {args: [crockery, ambry], meaning: "the vessel has been put away inside the cupboard"}
  Brims: {args: [crockery], meaning: "the vessel is filled to the top with sake"}
  Moiety: {args: [crockery], meaning: "the vessel is about half full of sake"}
  Thirsting: {args: [crockery], meaning: "there is no sake in the vessel"}
  Unbarred: {args: [ambry], meaning: "the cupboard door is open"}
  Fastened: {args: [ambry], meaning: "the cupboard door has been closed"}
init:
  - Carefree()
  - Perched(tokkuri, hinoki)
  - Perched(choshi, hinoki)
  - Perched(ochoko, chabudai)
  - Perched(guinomi, chabudai)
  - Brims(tokkuri)
  - Brims(choshi)
  - Thirsting(ochoko)
  - Thirsting(guinomi)
  - Fastened(todana)
goals:
  easy: ["Moiety(ochoko)"]
  medium: ["Moiety(guinomi)", "Perched(choshi, chabudai)"]
  hard:
    - Moiety(ochoko)
    - Moiety(guinomi)
    - Tucked(tokkuri, todana)
    - Fastened(todana)
