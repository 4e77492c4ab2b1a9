version: 1
name: dev_kitchen
description: >-
  Unseen vocabulary (a mobile kitchen): a bowl of leftovers goes into the
  microwave, which is then started, and milk is poured from a jug into a mug.
platform: mobile
types:
  food: object
  crockery: object
  place_to_stand: object
  machine: object
objects:
  bowl: {type: food, description: a bowl of leftovers}
  jug: {type: crockery, description: a jug full of milk, size: [0.054, 0.054, 0.12]}
  mug: {type: crockery, description: an empty mug}
  counter: {type: place_to_stand, description: the kitchen counter}
  dining_table: {type: place_to_stand, description: the dining table}
  microwave: {type: machine, description: a microwave with a door and a start button}
predicates:
  HandFree: {args: [], meaning: the gripper holds nothing}
  Holds: {args: [object], meaning: the gripper holds the object}
  Atop: {args: [object, place_to_stand], meaning: the object stands on the furniture}
  Inside: {args: [food, machine], meaning: the food is inside the machine}
  DoorOpen: {args: [machine], meaning: the machine's door is open}
  DoorShut: {args: [machine], meaning: the machine's door is closed}
  Running: {args: [machine], meaning: the machine is switched on}
  Idle: {args: [machine], meaning: the machine is switched off}
  FullOfMilk: {args: [crockery], meaning: the vessel is full of milk}
  HalfOfMilk: {args: [crockery], meaning: the vessel is half full of milk}
  NoMilk: {args: [crockery], meaning: the vessel holds no milk}
init:
  - HandFree()
  - Atop(bowl, dining_table)
  - Atop(jug, counter)
  - Atop(mug, counter)
  - DoorShut(microwave)
  - Idle(microwave)
  - FullOfMilk(jug)
  - NoMilk(mug)
goals:
  easy: ["Inside(bowl, microwave)"]
  medium: ["HalfOfMilk(mug)"]
  hard: ["Inside(bowl, microwave)", "DoorShut(microwave)", "Running(microwave)", "HalfOfMilk(mug)"]
