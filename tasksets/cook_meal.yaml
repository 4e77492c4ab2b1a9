version: 1
name: cook_meal
description: >-
  T7 Cook Meal ("MealPreparation"; mobile manipulator). Food goes into the oven
  and microwave, which are switched on; the light and radio are switched on.
platform: mobile
types:
  item: object
  surface: object
  switchable: object
  appliance: switchable
  switch: switchable
objects:
  oven: {type: appliance, description: an oven with a door and an on/off button}
  microwave: {type: appliance, description: a microwave with a door and an on/off button}
  light: {type: switch, description: a ceiling light with a wall switch}
  radio: {type: switch, description: a radio with an on/off button}
  chickenleg: {type: item, description: a raw chicken leg on a plate}
  soup: {type: item, description: a bowl of soup}
  pie: {type: item, description: a small pie}
  table: {type: surface, description: the kitchen table}
  breakfast_table: {type: surface, description: the breakfast table}
predicates:
  IsHandEmpty: {args: [], meaning: the gripper holds nothing}
  IsHolding: {args: [item], meaning: the gripper holds the item}
  On: {args: [item, surface], meaning: the item lies on the surface}
  In: {args: [item, appliance], meaning: the item is inside the appliance}
  IsClosed: {args: [appliance], meaning: the appliance's door is closed}
  IsOpened: {args: [appliance], meaning: the appliance's door is open}
  IsSwitchedOn: {args: [switchable], meaning: the device is switched on}
  IsSwitchedOff: {args: [switchable], meaning: the device is switched off}
init:
  - IsHandEmpty()
  - On(chickenleg, table)
  - On(soup, table)
  - On(pie, table)
  - IsSwitchedOff(oven)
  - IsSwitchedOff(microwave)
  - IsSwitchedOff(light)
  - IsSwitchedOff(radio)
  - IsClosed(oven)
  - IsClosed(microwave)
goals:
  easy: ["In(chickenleg, oven)", "IsSwitchedOn(oven)", "In(pie, oven)"]
  medium: ["IsSwitchedOn(microwave)", "In(soup, microwave)"]
  hard:
    - IsOpened(microwave)
    - IsOpened(oven)
    - IsSwitchedOn(light)
    - IsSwitchedOn(radio)
    - On(pie, breakfast_table)
scene:
  stations: {table: [1.0, 0.0], breakfast_table: [0.0, 1.2], oven: [-1.0, 0.4], microwave: [-1.0, -0.4], light: [0.0, -1.2], radio: [0.6, -1.0]}
