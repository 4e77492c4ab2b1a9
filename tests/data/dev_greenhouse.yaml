version: 1
name: greenhouse
description: >-
  Unseen vocabulary (mobile, a shed with a door, a grow light, a watering can and a planter that
  only their fill levels say are vessels): a mobile robot in a greenhouse: seedlings are potted on
  at the potting bench, tools go into the shed, the grow light is switched on, and a watering can
  waters a planter.
platform: mobile
types:
  thing: object
  plant: thing
  tool: thing
  container: thing
  furniture: object
  building: object
  device: object
objects:
  basil: {type: plant, description: a basil seedling}
  mint: {type: plant, description: a mint seedling}
  thyme: {type: plant, description: a thyme seedling}
  trowel: {type: tool, description: a hand trowel}
  shears: {type: tool, description: pruning shears}
  can: {type: container, description: a watering can full of water}
  planter: {type: container, description: a dry planter}
  potting_bench: {type: furniture, description: the potting bench}
  rack: {type: furniture, description: the seedling rack}
  trolley: {type: furniture, description: a garden trolley}
  shed: {type: building, description: a tool shed with a door}
  grow_light: {type: device, description: the grow light}
predicates:
  HandsFree: {args: [], meaning: the gripper holds nothing}
  Toting: {args: [thing], meaning: the robot holds the thing}
  SetOn: {args: [thing, furniture], meaning: the thing stands on the furniture}
  Kept: {args: [thing, building], meaning: the thing lies inside the shed}
  DoorOpen: {args: [building], meaning: the shed door is open}
  DoorShut: {args: [building], meaning: the shed door is closed}
  Lit: {args: [device], meaning: the grow light is switched on}
  Unlit: {args: [device], meaning: the grow light is switched off}
  Soaked: {args: [container], meaning: the container is full of water}
  Moist: {args: [container], meaning: the container is half full of water}
  Parched: {args: [container], meaning: the container holds no water}
init:
  - HandsFree()
  - SetOn(basil, rack)
  - SetOn(mint, rack)
  - SetOn(thyme, trolley)
  - SetOn(trowel, potting_bench)
  - SetOn(shears, trolley)
  - SetOn(can, trolley)
  - SetOn(planter, potting_bench)
  - DoorShut(shed)
  - Unlit(grow_light)
  - Soaked(can)
  - Parched(planter)
goals:
  pot: ["SetOn(basil, potting_bench)", "SetOn(mint, potting_bench)", "SetOn(thyme, potting_bench)"]
  tools: ["Kept(trowel, shed)", "DoorShut(shed)"]
  light: ["Lit(grow_light)"]
  water: ["Moist(planter)"]
