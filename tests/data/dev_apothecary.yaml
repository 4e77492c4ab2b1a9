version: 1
name: apothecary
description: >-
  An old apothecary's dispensing room with twin robot arms, Castor on the left
  and Pollux on the right, each at its own dispensing table. A remedy on one
  table reaches the other table only by being handed from one arm to the
  other. Pill boxes can be stacked; an open wooden coffret waits on Pollux's
  table.
platform: dual-arm
types:
  ware: object
  automaton: ware
  ampoule: ware
  coffret: ware
  underlay: ware
  pillbox: underlay
  dispensary: underlay
objects:
  castor: {type: automaton, description: "the robot arm on the left"}
  pollux: {type: automaton, description: "the robot arm on the right"}
  castor_dispensary: {type: dispensary, description: "the dispensing table in front of the left arm; only the left arm reaches it"}
  pollux_dispensary: {type: dispensary, description: "the dispensing table in front of the right arm; only the right arm reaches it"}
  ampoule: {type: ampoule, description: "a sealed glass ampoule of tincture standing in a small cork foot, 2 cm across and 6 cm tall"}
  camphor_pillbox: {type: pillbox, description: "a round pill box of camphor pastilles, 5 cm across and 2 cm tall"}
  menthol_pillbox: {type: pillbox, description: "a round pill box of menthol pastilles, 5 cm across and 2 cm tall"}
  coffret: {type: coffret, description: "an open-topped wooden coffret, 22 x 16 x 8 cm, too wide for the gripper"}
predicates:
  Leisured: {args: [automaton], meaning: "the arm's gripper is not holding anything"}
  Hoisted: {args: [ware, automaton], meaning: "the item is held in the arm's gripper"}
  Upholds: {args: [underlay, ware], meaning: "the table or pill box supports the item resting directly on it (a table also supports the arm that works at it)"}
  Harbours: {args: [coffret, ware], meaning: "the coffret has the item lying inside it"}
  Unsurmounted: {args: [pillbox], meaning: "nothing is stacked on the lid of the pill box"}
init:
  - Leisured(castor)
  - Leisured(pollux)
  - Upholds(castor_dispensary, castor)
  - Upholds(pollux_dispensary, pollux)
  - Upholds(castor_dispensary, ampoule)
  - Upholds(castor_dispensary, camphor_pillbox)
  - Upholds(pollux_dispensary, menthol_pillbox)
  - Upholds(pollux_dispensary, coffret)
  - Unsurmounted(camphor_pillbox)
  - Unsurmounted(menthol_pillbox)
goals:
  easy: ["Harbours(coffret, ampoule)"]
  medium: ["Upholds(menthol_pillbox, camphor_pillbox)", "Hoisted(ampoule, castor)"]
  hard:
    - Harbours(coffret, ampoule)
    - Upholds(castor_dispensary, menthol_pillbox)
    - Upholds(menthol_pillbox, camphor_pillbox)
