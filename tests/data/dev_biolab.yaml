version: 1
name: biolab
description: >-
  Unseen vocabulary (single arm, an appliance and a drawer beside it, a pour): a single arm at a biology bench: sample vials are loaded into a centrifuge that is then spun,
  pipette tips are kept in a cold-store drawer, and buffer is decanted from a flask into a tube.
platform: single-arm
types:
  labware: object
  vial: labware
  tip: labware
  glass: labware
  bench: object
  machine: object
  cold_store: object
objects:
  vial_1: {type: vial, description: a capped sample vial}
  vial_2: {type: vial, description: a second capped sample vial}
  vial_3: {type: vial, description: a third capped sample vial}
  vial_4: {type: vial, description: a fourth capped sample vial}
  tip_box: {type: tip, description: a small box of pipette tips}
  marker: {type: tip, description: a lab marker pen}
  flask: {type: glass, description: an Erlenmeyer flask full of buffer, size: [0.054, 0.054, 0.12]}
  tube: {type: glass, description: an empty conical tube}
  rack_bench: {type: bench, description: the bench in front of the arm}
  side_bench: {type: bench, description: a side bench}
  centrifuge: {type: machine, description: a centrifuge with a hinged door and a start button}
  cryo: {type: cold_store, description: a cold store with a sliding drawer}
predicates:
  Idle: {args: [], meaning: the gripper is free}
  Gripping: {args: [labware], meaning: the gripper grips the labware}
  Sits: {args: [labware, bench], meaning: the labware sits on the bench}
  Loaded: {args: [labware, object], meaning: the labware is inside the centrifuge or the cold-store drawer}
  Ajar: {args: [object], meaning: the centrifuge door or the cold-store drawer is open}
  Sealed: {args: [object], meaning: the centrifuge door or the cold-store drawer is shut}
  Spinning: {args: [machine], meaning: the centrifuge runs}
  Stopped: {args: [machine], meaning: the centrifuge is off}
  Brimming: {args: [glass], meaning: the glass is full of buffer}
  PartFilled: {args: [glass], meaning: the glass is half full of buffer}
  Dry: {args: [glass], meaning: the glass holds no buffer}
init:
  - Idle()
  - Sits(vial_1, rack_bench)
  - Sits(vial_2, rack_bench)
  - Sits(vial_3, side_bench)
  - Sits(vial_4, side_bench)
  - Sits(tip_box, rack_bench)
  - Sits(marker, side_bench)
  - Sits(flask, rack_bench)
  - Sits(tube, side_bench)
  - Sealed(centrifuge)
  - Stopped(centrifuge)
  - Sealed(cryo)
  - Brimming(flask)
  - Dry(tube)
goals:
  spin: ["Loaded(vial_1, centrifuge)", "Loaded(vial_2, centrifuge)", "Sealed(centrifuge)", "Spinning(centrifuge)"]
  store: ["Loaded(tip_box, cryo)", "Sealed(cryo)"]
  decant: ["PartFilled(tube)"]
  tidy: ["Sits(vial_3, rack_bench)", "Sits(marker, rack_bench)", "Sits(vial_4, rack_bench)"]
