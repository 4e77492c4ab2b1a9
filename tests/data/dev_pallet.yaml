version: 1
name: dev_pallet
description: >-
  Unseen vocabulary (two arms named by letters, typed manipulator; Grips, Free
  and RestsOn): both arms lift a heavy crate onto a pallet on the table between
  them; one arm also handles a small wrench on its own bench.
platform: dual-arm
types:
  thing: object
  manipulator: thing
  load: thing
  tool: thing
  station: object
objects:
  arm_a: {type: manipulator, description: the first Franka arm}
  arm_b: {type: manipulator, description: the second Franka arm}
  crate: {type: load, description: a heavy wooden crate too big for one gripper}
  wrench: {type: tool, description: a small wrench on the first bench}
  bench_a: {type: station, description: the bench in front of the first arm}
  bench_b: {type: station, description: the bench in front of the second arm}
  floor_table: {type: station, description: the low table between the arms where the crate starts}
  pallet: {type: station, description: a pallet on the table between the arms}
predicates:
  Grips: {args: [manipulator, thing], meaning: the arm's gripper holds the thing}
  Free: {args: [manipulator], meaning: the arm's gripper holds nothing}
  RestsOn: {args: [object, station], meaning: the thing rests on the station (an arm rests at its bench)}
init:
  - Free(arm_a)
  - Free(arm_b)
  - RestsOn(arm_a, bench_a)
  - RestsOn(arm_b, bench_b)
  - RestsOn(crate, floor_table)
  - RestsOn(pallet, floor_table)
  - RestsOn(wrench, bench_a)
goals:
  easy: ["RestsOn(crate, pallet)"]
  medium: ["RestsOn(crate, pallet)", "Grips(arm_a, wrench)"]
  hard: ["RestsOn(crate, pallet)", "RestsOn(wrench, bench_a)", "Free(arm_a)", "Free(arm_b)"]
