version: 1
name: blocks
description: >-
  T2 Blocks (single-arm Franka). Four blocks on a table are stacked into towers.
  The init lists every observable fact of the start scene, Clear facts included.
platform: single-arm
types:
  support: object
  block: support
  surface: support
objects:
  a: {type: block, description: a red 4 cm cube}
  b: {type: block, description: a green 4 cm cube}
  c: {type: block, description: a blue 4 cm cube}
  d: {type: block, description: a yellow 4 cm cube}
  table: {type: surface, description: the table in front of the robot}
predicates:
  IsHandEmpty: {args: [], meaning: the gripper holds nothing}
  IsHolding: {args: [block], meaning: the gripper holds the block}
  Clear: {args: [block], meaning: nothing stands on the block}
  On: {args: [block, support], meaning: the block rests directly on the block or surface}
init:
  - IsHandEmpty()
  - On(a, table)
  - On(b, table)
  - On(c, table)
  - On(d, table)
  - Clear(a)
  - Clear(b)
  - Clear(c)
  - Clear(d)
goals:
  easy: ["On(a, b)"]
  medium: ["On(c, b)", "On(b, a)"]
  hard: ["On(a, c)", "On(c, b)", "On(b, d)"]
scene:
  block_size: 0.04
  blocks: {a: [0.45, -0.2], b: [0.45, -0.07], c: [0.45, 0.07], d: [0.45, 0.2]}
