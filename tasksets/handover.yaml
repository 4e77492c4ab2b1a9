version: 1
name: handover
description: >-
  T4 Handover (dual-arm Franka). Each arm reaches only its own table, so a box
  goes to the other table by a handover between the arms.
platform: dual-arm
types:
  thing: object
  robot: thing
  left_arm: robot
  right_arm: robot
  item: thing
  surface: object
objects:
  left_franka: {type: left_arm, description: the Franka arm on the left}
  right_franka: {type: right_arm, description: the Franka arm on the right}
  left_box1: {type: item, description: a small box on the left table, size: 0.05}
  left_box2: {type: item, description: a second small box on the left table, size: 0.05}
  right_box: {type: item, description: a small box on the right table, size: 0.05}
  left_table: {type: surface, description: the table only the left arm reaches}
  right_table: {type: surface, description: the table only the right arm reaches}
predicates:
  IsHandEmpty: {args: [robot], meaning: the robot's gripper holds nothing}
  IsHolding: {args: [robot, item], meaning: the robot's gripper holds the item}
  On: {args: [thing, surface], meaning: the thing stands on the surface (a robot stands at the table it reaches)}
init:
  - IsHandEmpty(left_franka)
  - IsHandEmpty(right_franka)
  - On(left_franka, left_table)
  - On(right_franka, right_table)
  - On(left_box1, left_table)
  - On(left_box2, left_table)
  - On(right_box, right_table)
goals:
  easy: ["On(left_box1, right_table)"]
  medium: ["On(left_box2, right_table)", "On(right_box, left_table)"]
  hard: ["IsHolding(left_franka, left_box1)", "IsHolding(right_franka, right_box)"]
scene:
  arm_spacing: 0.7
  reach: {left_franka: [left_table], right_franka: [right_table]}
