version: 1
name: dev_beside
description: Three cubes on a table are set side by side.
platform: single-arm
types:
  cube: object
  furniture: object
objects:
  red: {type: cube, description: a small red cube}
  green: {type: cube, description: a small green cube}
  blue: {type: cube, description: a small blue cube}
  table: {type: furniture, description: the table in front of the robot}
predicates:
  Empty: {args: [], meaning: the gripper holds nothing}
  Holding: {args: [cube], meaning: the gripper holds the cube}
  On: {args: [cube, furniture], meaning: the cube stands on the furniture}
  NextTo: {args: [cube, cube], meaning: the cube stands next to the other cube}
init: ["Empty()", "On(red, table)", "On(green, table)", "On(blue, table)"]
goals:
  pair: ["NextTo(red, green)"]
  row: ["NextTo(red, green)", "NextTo(green, blue)"]
