version: 1
name: tidy_home
description: >-
  T6 Tidy Home ("HomeRearrangement"; mobile manipulator). The robot drives
  between two tables, a fridge and a cabinet to put things away.
platform: mobile
types:
  item: object
  surface: object
  container: object
objects:
  fridge: {type: container, description: a fridge with a hinged door}
  cabinet: {type: container, description: a cabinet with a hinged door}
  pen: {type: item, description: a pen, size: [0.14, 0.02, 0.02]}
  book: {type: item, description: a paperback book, size: [0.12, 0.04, 0.08]}
  banana: {type: item, description: a banana, size: [0.14, 0.036, 0.036]}
  table: {type: surface, description: the living-room table}
  breakfast_table: {type: surface, description: the breakfast table}
predicates:
  IsHandEmpty: {args: [], meaning: the gripper holds nothing}
  IsHolding: {args: [item], meaning: the gripper holds the item}
  On: {args: [item, surface], meaning: the item lies on the surface}
  In: {args: [item, container], meaning: the item is inside the container}
  IsClosed: {args: [container], meaning: the container's door is closed}
  IsOpened: {args: [container], meaning: the container's door is open}
init:
  - IsHandEmpty()
  - On(pen, breakfast_table)
  - On(book, table)
  - On(banana, table)
  - IsClosed(fridge)
  - IsClosed(cabinet)
goals:
  easy: ["In(book, cabinet)", "IsOpened(cabinet)"]
  medium: ["On(book, breakfast_table)"]
  hard: ["In(banana, fridge)", "IsClosed(fridge)"]
scene:
  stations: {table: [1.0, 0.0], breakfast_table: [0.0, 1.2], fridge: [-1.0, 0.0], cabinet: [0.0, -1.2]}
