version: 1
name: mini
platform: single-arm
types:
  item: object
  surface: object
objects:
  a: {type: item, description: a cube}
  table: {type: surface, description: a table}
init:
  - IsHandEmpty()
  - On(a, table)
goals:
  easy: ["On(a, table)"]
