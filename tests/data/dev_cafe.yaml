version: 1
name: cafe
description: >-
  A mobile robot in a cafe: pastries go into the oven, which is then started;
  cutlery is filed in a drawer; tea is poured from a teapot into two cups.
platform: mobile
types:
  stuff: object
  pastry: stuff
  utensil: stuff
  vessel_thing: stuff
  furniture: object
  appliance_thing: object
  storage: object
objects:
  croissant: {type: pastry, description: a croissant on a plate}
  muffin: {type: pastry, description: a blueberry muffin}
  fork: {type: utensil, description: a fork}
  spoon: {type: utensil, description: a teaspoon}
  teapot: {type: vessel_thing, description: a teapot full of tea}
  cup_a: {type: vessel_thing, description: an empty teacup}
  cup_b: {type: vessel_thing, description: another empty teacup}
  bar: {type: furniture, description: the bar counter}
  side_table: {type: furniture, description: a small side table}
  window_table: {type: furniture, description: the table by the window}
  oven: {type: appliance_thing, description: an oven with a door and a start button}
  dresser: {type: storage, description: a dresser with a sliding drawer}
predicates:
  Unladen: {args: [], meaning: the gripper holds nothing}
  Carrying: {args: [stuff], meaning: the gripper holds the thing}
  Placed: {args: [stuff, furniture], meaning: the thing stands on the furniture}
  Stowed: {args: [stuff, object], meaning: the thing is inside the oven or the dresser drawer}
  Unlatched: {args: [object], meaning: the oven door or the drawer is open}
  Latched: {args: [object], meaning: the oven door or the drawer is closed}
  Heating: {args: [appliance_thing], meaning: the oven is switched on}
  Cold: {args: [appliance_thing], meaning: the oven is switched off}
  Topped: {args: [vessel_thing], meaning: the vessel is full of tea}
  Halfway: {args: [vessel_thing], meaning: the vessel is half full of tea}
  Drained: {args: [vessel_thing], meaning: the vessel holds no tea}
init:
  - Unladen()
  - Placed(croissant, bar)
  - Placed(muffin, side_table)
  - Placed(fork, window_table)
  - Placed(spoon, bar)
  - Placed(teapot, bar)
  - Placed(cup_a, side_table)
  - Placed(cup_b, window_table)
  - Latched(oven)
  - Cold(oven)
  - Latched(dresser)
  - Topped(teapot)
  - Drained(cup_a)
  - Drained(cup_b)
goals:
  bake: ["Stowed(croissant, oven)", "Latched(oven)", "Heating(oven)"]
  file: ["Stowed(fork, dresser)", "Latched(dresser)"]
  tea: ["Halfway(cup_a)"]
  all:
    - Stowed(croissant, oven)
    - Stowed(muffin, oven)
    - Latched(oven)
    - Heating(oven)
    - Stowed(fork, dresser)
    - Stowed(spoon, dresser)
    - Latched(dresser)
    - Halfway(cup_a)
    - Unladen()
