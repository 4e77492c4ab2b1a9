version: 1
name: pour
description: >-
  T5 Pour (dual-arm Franka). Each arm can grasp the milk bottle on its side and
  pour half of it into the cup on its own table.
platform: dual-arm
types:
  thing: object
  robot: thing
  left_arm: robot
  right_arm: robot
  vessel: thing
  cup: vessel
  bottle: vessel
  surface: object
objects:
  left_franka: {type: left_arm, description: the Franka arm on the left}
  right_franka: {type: right_arm, description: the Franka arm on the right}
  left_cup: {type: cup, description: an empty cup on the left table}
  right_cup: {type: cup, description: an empty cup on the right table}
  left_milk: {type: bottle, description: a full milk bottle on the left table, size: [0.054, 0.054, 0.12]}
  right_milk: {type: bottle, description: a full milk bottle on the right table, size: [0.054, 0.054, 0.12]}
  left_table: {type: surface, description: the table in front of the left arm}
  right_table: {type: surface, description: the table in front of the right arm}
predicates:
  IsHandEmpty: {args: [robot], meaning: the robot's gripper holds nothing}
  IsHolding: {args: [robot, vessel], meaning: the robot's gripper holds the vessel}
  On: {args: [thing, surface], meaning: the thing stands on the surface (a robot stands at the table it reaches)}
  IsFull: {args: [vessel], meaning: the vessel is full of liquid}
  IsHalfFull: {args: [vessel], meaning: the vessel is about half full}
  IsEmpty: {args: [vessel], meaning: the vessel holds no liquid}
  CanGrasp: {args: [robot, vessel], meaning: the robot can grasp the vessel}
  CupNeedGraspAndSupport: {args: [], meaning: pouring needs the source grasped and the cup standing supported on a table}
init:
  - IsHandEmpty(left_franka)
  - IsHandEmpty(right_franka)
  - On(left_franka, left_table)
  - On(right_franka, right_table)
  - On(left_cup, left_table)
  - On(right_cup, right_table)
  - On(left_milk, left_table)
  - On(right_milk, right_table)
  - IsFull(left_milk)
  - IsFull(right_milk)
  - IsEmpty(left_cup)
  - IsEmpty(right_cup)
  - CupNeedGraspAndSupport()
  - CanGrasp(left_franka, left_milk)
  - CanGrasp(right_franka, right_milk)
goals:
  easy: ["IsHalfFull(right_cup)"]
  medium: ["IsHalfFull(right_cup)", "IsHalfFull(left_cup)"]
  hard:
    - IsHalfFull(right_cup)
    - IsHalfFull(left_cup)
    - IsHandEmpty(left_franka)
    - IsHandEmpty(right_franka)
    - On(left_milk, left_table)
    - On(right_milk, right_table)
scene:
  arm_spacing: 0.7
  particles_per_bottle: 12
