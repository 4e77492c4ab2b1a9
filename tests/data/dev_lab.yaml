version: 1
name: dev_lab
description: >-
  Unseen vocabulary (a single-arm lab bench): water is poured from a beaker into
  a flask and a test tube rack is moved to the shelf.
platform: single-arm
types:
  glassware: object
  equipment: object
  bench: object
objects:
  beaker: {type: glassware, description: a glass beaker full of water}
  flask: {type: glassware, description: an empty conical flask, size: [0.054, 0.054, 0.12]}
  rack: {type: equipment, description: a small test tube rack}
  lab_bench: {type: bench, description: the lab bench}
  shelf: {type: bench, description: a low shelf beside the bench}
predicates:
  GripperFree: {args: [], meaning: the gripper holds nothing}
  Carrying: {args: [object], meaning: the gripper holds the object}
  StandsOn: {args: [object, bench], meaning: the object stands on the bench}
  Brimming: {args: [glassware], meaning: the vessel is full of water}
  HalfFilled: {args: [glassware], meaning: the vessel is half full of water}
  Dry: {args: [glassware], meaning: the vessel holds no water}
init:
  - GripperFree()
  - StandsOn(beaker, lab_bench)
  - StandsOn(flask, lab_bench)
  - StandsOn(rack, lab_bench)
  - Brimming(beaker)
  - Dry(flask)
goals:
  easy: ["HalfFilled(flask)"]
  medium: ["StandsOn(rack, shelf)"]
  hard: ["HalfFilled(flask)", "StandsOn(rack, shelf)", "StandsOn(beaker, lab_bench)", "GripperFree()"]
