version: 1
name: draughts
description: >-
  A draughts club. One robot arm stands at a gaming table covered in green
  baize. Four wooden draughts pieces lie on the cloth; two chalk circles are
  drawn on it. The pieces are moved onto the circles and crowned, that is
  stacked one on another.
platform: single-arm
types:
  footing: object
  draughtsman: footing
  roundel: footing
  furnishing: footing
objects:
  ebony: {type: draughtsman, description: "a black wooden draughts piece, a disc 4 cm across and 2 cm tall"}
  ivory: {type: draughtsman, description: "a cream wooden draughts piece, a disc 4 cm across and 2 cm tall"}
  onyx: {type: draughtsman, description: "a dark grey stone draughts piece, a disc 4 cm across and 2 cm tall"}
  amber: {type: draughtsman, description: "an orange resin draughts piece, a disc 4 cm across and 2 cm tall"}
  lozenge: {type: roundel, description: "a chalk circle drawn on the left half of the baize table"}
  rosette: {type: roundel, description: "a chalk circle drawn on the right half of the baize table"}
  baize: {type: furnishing, description: "the gaming table covered in green baize in front of the robot"}
predicates:
  Unencumbered: {args: [], meaning: "the gripper is not holding anything"}
  Clasps: {args: [draughtsman], meaning: "the piece is held between the gripper's fingers"}
  Uncrowned: {args: [draughtsman], meaning: "no other piece has been stacked on top of this piece"}
  Tenantless: {args: [roundel], meaning: "nothing has been put down on the chalk circle"}
  Reposes: {args: [draughtsman, footing], meaning: "the piece lies directly on top of the other piece, the chalk circle or the table"}
init:
  - Unencumbered()
  - Reposes(ebony, baize)
  - Reposes(ivory, baize)
  - Reposes(onyx, baize)
  - Reposes(amber, baize)
  - Uncrowned(ebony)
  - Uncrowned(ivory)
  - Uncrowned(onyx)
  - Uncrowned(amber)
  - Tenantless(lozenge)
  - Tenantless(rosette)
goals:
  easy: ["Reposes(ebony, lozenge)"]
  medium: ["Reposes(onyx, rosette)", "Reposes(ivory, onyx)"]
  hard: ["Reposes(amber, lozenge)", "Reposes(ebony, amber)", "Reposes(ivory, ebony)"]
