version: 1
name: dev_chartroom
description: >-
  A ship's chart room (mobile robot). The robot drives between the chart table,
  the navigator's writing table, a wall cupboard with a hinged door and a wide
  sliding drawer, and puts the navigation instruments away.
platform: mobile
types:
  instrument: object
  furnishing: object
  depository: object
  aumbry: depository
  tiroir: depository
objects:
  plotter: {type: furnishing, description: "the big chart table in the middle of the chart room"}
  escritoire: {type: furnishing, description: "the navigator's writing table under the porthole"}
  aumbry: {type: aumbry, description: "a wall cupboard with a hinged door, beside the chart table"}
  tiroir: {type: tiroir, description: "a wide sliding drawer in a chest beside the writing table"}
  sextant: {type: instrument, description: "a small brass pocket sextant, 6 x 5 x 5 cm"}
  dividers: {type: instrument, description: "a pair of brass dividers, 15 x 3 x 1 cm"}
  chronometer: {type: instrument, description: "a small boxed chronometer, a 5 cm cube"}
  almanac: {type: instrument, description: "a thin pocket almanac, 9 x 5 x 2 cm"}
predicates:
  Unencumbered: {args: [], meaning: "the robot is not holding anything in its gripper"}
  Clutching: {args: [instrument], meaning: "the robot has the instrument in its gripper"}
  Upholds: {args: [furnishing, instrument], meaning: "the furnishing has the instrument lying on it"}
  Ensconced: {args: [instrument, depository], meaning: "the instrument has been put away inside the cupboard or drawer"}
  Unbarred: {args: [depository], meaning: "the cupboard's door is swung back or the drawer is pulled out, so it stands open"}
  Battened: {args: [depository], meaning: "the cupboard or drawer is closed"}
init:
  - Unencumbered()
  - Upholds(plotter, sextant)
  - Upholds(plotter, dividers)
  - Upholds(escritoire, chronometer)
  - Upholds(escritoire, almanac)
  - Battened(aumbry)
  - Battened(tiroir)
goals:
  stow_sextant: ["Ensconced(sextant, aumbry)"]
  stow_dividers: ["Ensconced(dividers, tiroir)", "Battened(tiroir)"]
  clear_up:
    - Ensconced(chronometer, aumbry)
    - Battened(aumbry)
    - Upholds(plotter, almanac)
