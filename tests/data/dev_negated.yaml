version: 1
name: dev_negated
description: >-
  A bicycle workshop's tool crib (single-arm) whose meanings are written as
  negations. Tools lie on the bench; a rag goes into the scrap bin, a spanner
  into a wall cupboard behind a hatch, and the desk lamp is switched on.
platform: single-arm
types:
  tool: object
  bench_top: object
  bin: object
  cupboard: object
  lamp: object
objects:
  spanner: {type: tool, description: a chrome cone spanner}
  tyre_lever: {type: tool, description: a blue plastic tyre lever}
  rag: {type: tool, description: an oily cotton rag}
  bench: {type: bench_top, description: the crib's wooden workbench in front of the robot}
  scrap_bin: {type: bin, description: an open-topped metal scrap bin beside the bench}
  wall_cupboard: {type: cupboard, description: a shallow wall cupboard behind a hinged hatch}
  desk_lamp: {type: lamp, description: an angled desk lamp with a push switch on its base}
predicates:
  NoLoad: {args: [], meaning: the gripper is not holding anything}
  Carries: {args: [tool], meaning: the gripper is carrying the tool}
  Lies: {args: [tool, bench_top], meaning: the tool lies on the bench}
  Binned: {args: [tool, bin], meaning: the tool has been dropped into the bin}
  Shelved: {args: [tool, cupboard], meaning: the tool is stored inside the cupboard}
  BinBare: {args: [bin], meaning: the bin does not contain anything}
  HatchNotOpen: {args: [cupboard], meaning: the hatch is not open}
  HatchOpen: {args: [cupboard], meaning: the hatch is open}
  LampDark: {args: [lamp], meaning: the lamp is not switched on}
  LampLit: {args: [lamp], meaning: the lamp is switched on}
init:
  - NoLoad()
  - Lies(spanner, bench)
  - Lies(tyre_lever, bench)
  - Lies(rag, bench)
  - BinBare(scrap_bin)
  - HatchNotOpen(wall_cupboard)
  - LampDark(desk_lamp)
goals:
  light_up: ["LampLit(desk_lamp)"]
  scrap_rag: ["Binned(rag, scrap_bin)"]
  stow_spanner: ["Shelved(spanner, wall_cupboard)", "HatchNotOpen(wall_cupboard)"]
  tidy:
    - Shelved(spanner, wall_cupboard)
    - Shelved(tyre_lever, wall_cupboard)
    - Binned(rag, scrap_bin)
    - LampLit(desk_lamp)
    - NoLoad()
