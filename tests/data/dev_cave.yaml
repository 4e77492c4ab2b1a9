version: 1
name: dev_cave
description: >-
  A cheese cave (two arms). Each arm works at its own aging plank and reaches
  only that one. A narrow-necked bottle of salt wash stands on the left plank
  beside an empty wooden cup and a waxed cheese; another empty cup waits on the
  right plank. A thing reaches the other plank only by a hand-over.
platform: dual-arm
types:
  corporeal: object
  automaton: corporeal
  portable: corporeal
  crock: portable
  carboy: crock
  noggin: crock
  truckle: portable
  plank: object
objects:
  automaton_ochre: {type: automaton, description: "the robot arm on the left, which works at the left-hand plank"}
  automaton_umber: {type: automaton, description: "the robot arm on the right, which works at the right-hand plank"}
  plank_ochre: {type: plank, description: "the wooden aging table in front of the left arm"}
  plank_umber: {type: plank, description: "the wooden aging table in front of the right arm"}
  carboy_wash: {type: carboy, description: "a glass bottle full of salt wash, 6 x 6 x 14 cm, with a narrow neck for pouring"}
  noggin_ochre: {type: noggin, description: "an empty small wooden cup on the left-hand plank"}
  noggin_umber: {type: noggin, description: "an empty small wooden cup on the right-hand plank"}
  truckle_waxed: {type: truckle, description: "a small wax-coated cheese, 5 cm across and 4 cm high"}
predicates:
  Unencumbered: {args: [automaton], meaning: "the automaton's hand is not holding anything"}
  Wielded: {args: [portable, automaton], meaning: "the portable thing is held by the automaton's hand"}
  Reposes: {args: [corporeal, plank], meaning: "the thing stands on the plank; an automaton stands at the plank it works on"}
  Brimmed: {args: [crock], meaning: "the vessel is full to the top with salt wash"}
  Semifull: {args: [crock], meaning: "the vessel is about half full of salt wash"}
  Bereft: {args: [crock], meaning: "there is no liquid at all in the vessel"}
init:
  - Unencumbered(automaton_ochre)
  - Unencumbered(automaton_umber)
  - Reposes(automaton_ochre, plank_ochre)
  - Reposes(automaton_umber, plank_umber)
  - Reposes(carboy_wash, plank_ochre)
  - Reposes(noggin_ochre, plank_ochre)
  - Reposes(noggin_umber, plank_umber)
  - Reposes(truckle_waxed, plank_ochre)
  - Brimmed(carboy_wash)
  - Bereft(noggin_ochre)
  - Bereft(noggin_umber)
goals:
  wash_near: ["Semifull(noggin_ochre)"]
  send_cheese: ["Reposes(truckle_waxed, plank_umber)"]
  wash_far:
    - Semifull(noggin_ochre)
    - Reposes(truckle_waxed, plank_umber)
    - Unencumbered(automaton_ochre)
