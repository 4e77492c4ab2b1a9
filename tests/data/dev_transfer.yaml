version: 1
name: transfer
description: Two arms, two tables; each arm reaches only its own table.
platform: dual-arm
types:
  thing: object
  arm: thing
  west_arm: arm
  east_arm: arm
  parcel: thing
  bench: object
objects:
  west: {type: west_arm, description: the arm on the left}
  east: {type: east_arm, description: the arm on the right}
  parcel_a: {type: parcel, description: a small parcel on the left bench}
  parcel_b: {type: parcel, description: a small parcel on the right bench}
  west_bench: {type: bench, description: the bench only the left arm reaches}
  east_bench: {type: bench, description: the bench only the right arm reaches}
predicates:
  ArmFree: {args: [arm], meaning: the arm's gripper holds nothing}
  Grasped: {args: [arm, parcel], meaning: the arm holds the parcel}
  At: {args: [thing, bench], meaning: the thing stands on the bench (an arm stands at the bench it reaches)}
init:
  - ArmFree(west)
  - ArmFree(east)
  - At(west, west_bench)
  - At(east, east_bench)
  - At(parcel_a, west_bench)
  - At(parcel_b, east_bench)
goals:
  across: ["At(parcel_a, east_bench)"]
  swap: ["At(parcel_a, east_bench)", "At(parcel_b, west_bench)"]
