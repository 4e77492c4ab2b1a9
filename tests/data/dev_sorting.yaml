version: 1
name: sorting
description: Four fruits on a counter; each goal puts fruits on labelled mats.
platform: single-arm
types:
  spot: object
  mat: spot
  counter: spot
  fruit: object
objects:
  apple: {type: fruit, description: a red apple}
  pear: {type: fruit, description: a green pear}
  plum: {type: fruit, description: a purple plum}
  lime: {type: fruit, description: a small lime}
  mat_1: {type: mat, description: a mat labelled 1}
  mat_2: {type: mat, description: a mat labelled 2}
  mat_3: {type: mat, description: a mat labelled 3}
  counter_top: {type: counter, description: the counter in front of the robot}
predicates:
  GripperFree: {args: [], meaning: the gripper holds nothing}
  Grasped: {args: [fruit], meaning: the gripper holds the fruit}
  Vacant: {args: [mat], meaning: nothing lies on the mat}
  At: {args: [fruit, spot], meaning: the fruit lies on the mat or counter}
init:
  - GripperFree()
  - Vacant(mat_1)
  - Vacant(mat_2)
  - Vacant(mat_3)
  - At(apple, counter_top)
  - At(pear, counter_top)
  - At(plum, counter_top)
  - At(lime, counter_top)
goals:
  one: ["At(lime, mat_2)"]
  swap: ["At(apple, mat_3)", "At(pear, mat_1)", "At(plum, mat_2)"]
