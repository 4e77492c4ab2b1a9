version: 1
name: bakery
description: >-
  Unseen vocabulary (two arms, fixtures beside each): two arms at a bakery bench: the left arm bakes a bun in the oven beside it, the right arm files a
  knife in the drawer beside it, and a roll is handed from the right arm's table to the left's.
platform: dual-arm
types:
  hand: object
  food: object
  tool: object
  counter: object
  oven_t: object
  cabinet_t: object
objects:
  lefty: {type: hand, description: the left Franka arm}
  righty: {type: hand, description: the right Franka arm}
  bun: {type: food, description: a bun}
  roll: {type: food, description: a bread roll}
  knife: {type: tool, description: a butter knife}
  left_counter: {type: counter, description: the counter in front of the left arm}
  right_counter: {type: counter, description: the counter in front of the right arm}
  oven: {type: oven_t, description: an oven with a door and a start button}
  knife_drawer: {type: cabinet_t, description: a cabinet with a sliding drawer}
predicates:
  Free: {args: [hand], meaning: the arm holds nothing}
  Holds: {args: [hand, object], meaning: the arm holds the thing}
  Lies: {args: [object, counter], meaning: the thing lies on the counter}
  Works: {args: [hand, object], meaning: the arm stands at the counter or beside the fixture}
  Inside: {args: [object, object], meaning: the thing is inside the oven or the drawer}
  Opened: {args: [object], meaning: the door or drawer is open}
  Shut: {args: [object], meaning: the door or drawer is closed}
  Baking: {args: [oven_t], meaning: the oven is switched on}
  Off: {args: [oven_t], meaning: the oven is switched off}
init:
  - Free(lefty)
  - Free(righty)
  - Works(lefty, left_counter)
  - Works(righty, right_counter)
  - Works(lefty, oven)
  - Works(righty, knife_drawer)
  - Lies(bun, left_counter)
  - Lies(roll, right_counter)
  - Lies(knife, right_counter)
  - Shut(oven)
  - Off(oven)
  - Shut(knife_drawer)
goals:
  bake: ["Inside(bun, oven)", "Shut(oven)", "Baking(oven)"]
  file: ["Inside(knife, knife_drawer)", "Shut(knife_drawer)"]
  pass: ["Lies(roll, left_counter)"]
