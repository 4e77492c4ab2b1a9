version: 1
name: heldout_mews
description: >-
  A falconry mews (two arms). Each arm works at its own small round table and
  reaches only that one; falconry gear goes from one table to the other only by
  a hand-over between the arms. A felt roundel on the right-hand table marks
  where one piece of gear may be laid out.
platform: dual-arm
types:
  corporeal: object
  talon: corporeal
  trinket: corporeal
  footing: object
  gueridon: footing
  roundel: footing
objects:
  talon_ochre: {type: talon, description: "the robot arm on the left, which works at the left-hand table"}
  talon_umber: {type: talon, description: "the robot arm on the right, which works at the right-hand table"}
  gueridon_ochre: {type: gueridon, description: "the small round table on the left that only the left arm reaches"}
  gueridon_umber: {type: gueridon, description: "the small round table on the right that only the right arm reaches"}
  roundel_umber: {type: roundel, description: "a felt roundel marked on the right-hand table, where one piece of gear may be laid"}
  lure: {type: trinket, description: "a small leather lure, 6 x 4 x 3 cm, stuffed with feathers"}
  jess: {type: trinket, description: "a pair of soft leather jesses coiled into a 4 cm bundle"}
  bewit: {type: trinket, description: "a tiny bell on a leather strap, folded into a 3 cm bundle"}
predicates:
  Unencumbered: {args: [talon], meaning: "the talon's fingers grasp nothing"}
  Clutching: {args: [talon, trinket], meaning: "the talon grips the trinket"}
  Reposes: {args: [corporeal, footing], meaning: "the trinket lies on the table or roundel; for a talon, the talon stands at that table and works there"}
  Vacated: {args: [roundel], meaning: "no trinket has been laid on the roundel"}
init:
  - Unencumbered(talon_ochre)
  - Unencumbered(talon_umber)
  - Reposes(talon_ochre, gueridon_ochre)
  - Reposes(talon_umber, gueridon_umber)
  - Reposes(lure, gueridon_ochre)
  - Reposes(jess, gueridon_ochre)
  - Reposes(bewit, gueridon_umber)
  - Vacated(roundel_umber)
goals:
  pass_lure: ["Reposes(lure, gueridon_umber)"]
  trade_gear: ["Reposes(jess, roundel_umber)", "Reposes(bewit, gueridon_ochre)"]
  both_busy:
    - Clutching(talon_umber, lure)
    - Clutching(talon_ochre, bewit)
    - Reposes(jess, gueridon_umber)
