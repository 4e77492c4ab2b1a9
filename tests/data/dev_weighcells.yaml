version: 1
name: dev_weighcells
description: >-
  A seed-packing line (single-arm). Seed sachets come along a conveyor; the
  robot sets them on two weigh cells, each a steel pan for one sachet, and
  drops a torn sachet into a reject tub.
platform: single-arm
types:
  station: object
  belt: station
  cell: station
  sachet: object
  tub: object
objects:
  conveyor: {type: belt, description: the flat conveyor surface running past the robot}
  cell_a: {type: cell, description: "a steel pan for one sachet: the left weigh cell beside the conveyor"}
  cell_b: {type: cell, description: "a steel pan for one sachet: the right weigh cell beside the conveyor"}
  basil: {type: sachet, description: a paper sachet of basil seed}
  dill: {type: sachet, description: a paper sachet of dill seed}
  chervil: {type: sachet, description: a torn paper sachet of chervil seed}
  reject_tub: {type: tub, description: an open plastic tub at the end of the line for spoilt sachets}
predicates:
  SuckerFree: {args: [], meaning: the suction gripper carries no sachet}
  SuckerLifts: {args: [sachet], meaning: the suction gripper has hold of the sachet}
  Sits: {args: [sachet, station], meaning: the sachet sits flat on the conveyor or on a weigh cell}
  CellVacant: {args: [cell], meaning: nothing rests on the weigh cell}
  Rejected: {args: [sachet, tub], meaning: the sachet has been dropped into the tub}
init:
  - SuckerFree()
  - Sits(basil, conveyor)
  - Sits(dill, conveyor)
  - Sits(chervil, conveyor)
  - CellVacant(cell_a)
  - CellVacant(cell_b)
goals:
  weigh_basil: ["Sits(basil, cell_a)"]
  weigh_pair: ["Sits(basil, cell_a)", "Sits(dill, cell_b)"]
  reject_torn: ["Rejected(chervil, reject_tub)"]
  full_run: ["Sits(dill, cell_a)", "Sits(basil, cell_b)", "Rejected(chervil, reject_tub)", "SuckerFree()"]
