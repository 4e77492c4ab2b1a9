version: 1
name: dev_bindery
description: >-
  A bookbinder's workshop (single arm). Four sewn quires lie side by side on the
  binder's writing table; the goals pile them into stacks before they are
  pressed.
platform: single-arm
types:
  footing: object
  quire: footing
  bureau: footing
objects:
  quire_russet: {type: quire, description: "a 5 cm square bundle of folded russet vellum sheets, sewn tight like a small block"}
  quire_ochre: {type: quire, description: "a 5 cm square bundle of folded ochre paper, sewn tight like a small block"}
  quire_jade: {type: quire, description: "a 5 cm square bundle of folded green paper, sewn tight like a small block"}
  quire_umber: {type: quire, description: "a 5 cm square bundle of folded brown paper, sewn tight like a small block"}
  escritoire: {type: bureau, description: "the binder's broad writing table in front of the robot"}
predicates:
  Unencumbered: {args: [], meaning: "the robot's gripper is not holding anything"}
  Clutching: {args: [quire], meaning: "the gripper has the quire in its grasp"}
  Uppermost: {args: [quire], meaning: "no other quire has been stacked on top of this quire"}
  Reposes: {args: [quire, footing], meaning: "the quire lies directly on the footing below it, another quire or the writing table"}
init:
  - Unencumbered()
  - Reposes(quire_russet, escritoire)
  - Reposes(quire_ochre, escritoire)
  - Reposes(quire_jade, escritoire)
  - Reposes(quire_umber, escritoire)
  - Uppermost(quire_russet)
  - Uppermost(quire_ochre)
  - Uppermost(quire_jade)
  - Uppermost(quire_umber)
goals:
  pair: ["Reposes(quire_russet, quire_ochre)"]
  two_piles: ["Reposes(quire_jade, quire_umber)", "Reposes(quire_russet, quire_ochre)"]
  tall_pile:
    - Reposes(quire_umber, quire_jade)
    - Reposes(quire_jade, quire_ochre)
    - Reposes(quire_ochre, quire_russet)
