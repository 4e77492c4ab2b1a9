version: 1
name: bar
description: >-
  Unseen vocabulary (a named arm, Supports(counter, glass) and Contains(fridge, lemon) naming the
  support and container first, a tray that things stand on): a bar counter: one robot arm pours juice from a bottle into a glass, takes a lemon out of the
  fridge, and sets the glasses on a tray.
platform: single-arm
types:
  thing: object
  drinkware: thing
  fruit: thing
  furniture: object
  fridge: object
  robot: object
objects:
  robot: {type: robot, description: the bar robot arm}
  bottle: {type: drinkware, description: a bottle full of juice, size: [0.054, 0.054, 0.12]}
  glass_1: {type: drinkware, description: an empty glass}
  glass_2: {type: drinkware, description: another empty glass}
  lemon: {type: fruit, description: a lemon}
  lime: {type: fruit, description: a lime}
  counter: {type: furniture, description: the bar counter}
  tray: {type: furniture, description: a serving tray table}
  fridge: {type: fridge, description: a small fridge with a door}
predicates:
  HandsFree: {args: [robot], meaning: the robot's gripper holds nothing}
  Grasps: {args: [robot, thing], meaning: the robot holds the thing}
  Supports: {args: [furniture, thing], meaning: the furniture supports the thing}
  Contains: {args: [fridge, thing], meaning: the fridge contains the thing}
  DoorOpen: {args: [fridge], meaning: the fridge door is open}
  DoorClosed: {args: [fridge], meaning: the fridge door is closed}
  Full: {args: [drinkware], meaning: it is full of juice}
  HalfFull: {args: [drinkware], meaning: it is half full of juice}
  Empty: {args: [drinkware], meaning: it holds no juice}
init:
  - HandsFree(robot)
  - Supports(counter, bottle)
  - Supports(counter, glass_1)
  - Supports(counter, glass_2)
  - Contains(fridge, lemon)
  - Supports(tray, lime)
  - DoorClosed(fridge)
  - Full(bottle)
  - Empty(glass_1)
  - Empty(glass_2)
goals:
  pour: ["HalfFull(glass_1)"]
  lemon: ["Supports(counter, lemon)", "DoorClosed(fridge)"]
  serve: ["Supports(tray, glass_1)", "Supports(tray, glass_2)"]
