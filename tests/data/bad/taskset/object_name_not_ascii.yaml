version: 1
name: mini
platform: single-arm
types:
  item: object
  surface: object
objects:
  würfel: {type: item, description: a cube}
  table: {type: surface, description: a table}
predicates:
  On: {args: [item, surface], meaning: the item is on the surface}
  IsHandEmpty: {args: [], meaning: the hand is empty}
init:
  - IsHandEmpty()
  - On(würfel, table)
goals:
  hard: ["On(würfel, table)"]
