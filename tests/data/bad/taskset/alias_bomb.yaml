version: 1
name: mini
platform: single-arm
types:
  item: object
  surface: object
objects:
  a: {type: item, description: a cube}
  table: {type: surface, description: a table}
predicates:
  On: {args: [item, surface], meaning: the item is on the surface}
  IsHandEmpty: {args: [], meaning: the hand is empty}
init:
  - IsHandEmpty()
  - On(a, table)
goals:
  easy: ["On(a, table)"]
scene:
  l0: &l0 ["x","x","x","x","x","x","x","x","x"]
  l1: &l1 [*l0,*l0,*l0,*l0,*l0,*l0,*l0,*l0,*l0]
  l2: &l2 [*l1,*l1,*l1,*l1,*l1,*l1,*l1,*l1,*l1]
  l3: &l3 [*l2,*l2,*l2,*l2,*l2,*l2,*l2,*l2,*l2]
  l4: &l4 [*l3,*l3,*l3,*l3,*l3,*l3,*l3,*l3,*l3]
  l5: &l5 [*l4,*l4,*l4,*l4,*l4,*l4,*l4,*l4,*l4]
  l6: &l6 [*l5,*l5,*l5,*l5,*l5,*l5,*l5,*l5,*l5]
  l7: &l7 [*l6,*l6,*l6,*l6,*l6,*l6,*l6,*l6,*l6]
  l8: &l8 [*l7,*l7,*l7,*l7,*l7,*l7,*l7,*l7,*l7]
