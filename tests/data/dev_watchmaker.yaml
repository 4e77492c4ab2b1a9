version: 1
name: dev_watchmaker
description: >-
  A watchmaker's bench (single-arm). A tweezer arm mounts watch parts on two
  brass stands and puts a spare wheel in a parts tray under a loupe lamp.
  Every object declares its kind, and the placement predicate names the
  support first.
platform: single-arm
types:
  tweezer: object
  rest: object
  bench_top: rest
  stand: rest
  part: object
  tray: object
  lamp: object
objects:
  tweezer_arm: {type: tweezer, kind: arm, description: a robot arm ending in fine steel tweezers}
  bench: {type: bench_top, kind: surface, description: the watchmaker's green baize bench}
  stand_a: {type: stand, kind: place, description: a brass movement stand on the bench with a cradle for one part}
  stand_b: {type: stand, kind: place, description: a second brass movement stand on the bench}
  balance_wheel: {type: part, kind: item, description: a tiny gilt balance wheel}
  mainspring: {type: part, kind: item, description: a coiled blue-steel mainspring}
  crown_wheel: {type: part, kind: item, description: a small toothed crown wheel}
  parts_tray: {type: tray, kind: box, description: an open parts tray with low walls at the side of the bench}
  loupe_lamp: {type: lamp, kind: switch, description: a magnifier lamp with a push button at the back of the bench}
predicates:
  Tends: {args: [tweezer, bench_top], meaning: the tweezer arm works at the bench}
  TipsBare: {args: [tweezer], meaning: the tweezer arm's tips hold nothing}
  Pinches: {args: [tweezer, part], meaning: the tweezer arm pinches the part between its tips}
  Cradles: {args: [rest, part], meaning: the stand cradles the part (the bench cradles a loose part)}
  StandFree: {args: [stand], meaning: the stand's cradle has nothing in it}
  Keeps: {args: [tray, part], meaning: the parts tray keeps the part inside it}
  Shines: {args: [lamp], meaning: the loupe lamp shines on the bench}
  Dark: {args: [lamp], meaning: the loupe lamp is switched off}
init:
  - Tends(tweezer_arm, bench)
  - TipsBare(tweezer_arm)
  - Cradles(bench, balance_wheel)
  - Cradles(bench, mainspring)
  - Cradles(bench, crown_wheel)
  - StandFree(stand_a)
  - StandFree(stand_b)
  - Dark(loupe_lamp)
goals:
  mount_balance: ["Cradles(stand_a, balance_wheel)"]
  spare_away: ["Keeps(parts_tray, crown_wheel)"]
  assemble:
    - Cradles(stand_a, balance_wheel)
    - Cradles(stand_b, mainspring)
    - Shines(loupe_lamp)
    - TipsBare(tweezer_arm)
