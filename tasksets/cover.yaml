version: 1
name: cover
description: >-
  T1 Cover (single-arm Franka). Three items stand on the table; each goal asks
  for items to cover given places (marked squares on the table).
platform: single-arm
types:
  location: object
  place: location
  surface: location
  item: object
objects:
  a: {type: item, description: a small red cube}
  b: {type: item, description: a small green cube}
  c: {type: item, description: a small blue cube}
  place_a: {type: place, description: a marked square on the table labelled A}
  place_b: {type: place, description: a marked square on the table labelled B}
  place_c: {type: place, description: a marked square on the table labelled C}
  table: {type: surface, description: the table in front of the robot}
predicates:
  IsHandEmpty: {args: [], meaning: the gripper holds nothing}
  IsHolding: {args: [item], meaning: the gripper holds the item}
  IsEmpty: {args: [place], meaning: nothing stands on the place}
  On: {args: [item, location], meaning: the item rests on the place or surface}
init:
  - IsHandEmpty()
  - IsEmpty(place_a)
  - IsEmpty(place_b)
  - IsEmpty(place_c)
  - On(a, table)
  - On(b, table)
  - On(c, table)
goals:
  easy: ["On(a, place_a)"]
  medium: ["On(b, place_b)", "On(c, place_c)"]
  hard: ["On(b, place_a)", "On(a, place_c)", "On(c, place_b)"]
scene:
  table_height: 0.0
  places: {place_a: [0.55, -0.15], place_b: [0.55, 0.0], place_c: [0.55, 0.15]}
  items: {a: [0.4, -0.15], b: [0.4, 0.0], c: [0.4, 0.15]}
  item_size: 0.04
