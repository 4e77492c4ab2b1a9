version: 1
name: dev_perfumery
description: >-
  A perfumer's organ (single arm). Three small flacons of essence stand on the
  organ's desk; two lace doilies mark where a flacon may be displayed, and a
  shallow sliding drawer under the desk keeps flacons out of the light.
platform: single-arm
types:
  footing: object
  organ: footing
  roundel: footing
  flacon: object
  tiroir: object
objects:
  organ_oak: {type: organ, description: "the perfumer's oak desk in front of the robot, with tiers of bottles behind it"}
  roundel_neroli: {type: roundel, description: "a round lace doily marked on the organ's desk where one flacon may stand"}
  roundel_vetiver: {type: roundel, description: "a second round lace doily marked on the organ's desk where one flacon may stand"}
  flacon_neroli: {type: flacon, description: "a small 3 x 3 x 7 cm glass flacon of neroli essence"}
  flacon_vetiver: {type: flacon, description: "a small 3 x 3 x 7 cm glass flacon of vetiver essence"}
  flacon_orris: {type: flacon, description: "a small 3 x 3 x 7 cm amber glass flacon of orris butter"}
  tiroir: {type: tiroir, description: "a shallow sliding drawer under the organ's desk"}
predicates:
  Unencumbered: {args: [], meaning: "nothing is held in the gripper"}
  Clutching: {args: [flacon], meaning: "the gripper is holding the flacon"}
  Reposes: {args: [flacon, footing], meaning: "the flacon stands on the doily or on the desk"}
  Vacated: {args: [roundel], meaning: "nothing stands on the doily"}
  Ensconced: {args: [flacon, tiroir], meaning: "the flacon lies inside the drawer"}
  Extended: {args: [tiroir], meaning: "the drawer has been slid out so that it stands open"}
  Retracted: {args: [tiroir], meaning: "the drawer is pushed all the way in and closed"}
init:
  - Unencumbered()
  - Reposes(flacon_neroli, organ_oak)
  - Reposes(flacon_vetiver, organ_oak)
  - Reposes(flacon_orris, organ_oak)
  - Vacated(roundel_neroli)
  - Vacated(roundel_vetiver)
  - Retracted(tiroir)
goals:
  display_one: ["Reposes(flacon_neroli, roundel_neroli)"]
  store_orris: ["Ensconced(flacon_orris, tiroir)", "Retracted(tiroir)"]
  swap_and_store:
    - Reposes(flacon_neroli, roundel_vetiver)
    - Reposes(flacon_vetiver, roundel_neroli)
    - Ensconced(flacon_orris, tiroir)
    - Extended(tiroir)
