version: 1
name: chocolatier
description: >-
  A chocolatier's counter. One robot arm works at a cold marble worktop with
  three chocolates on it, a small warming cabinet with a glass door and a
  power button, and a shallow drawer under the marble.
platform: single-arm
types:
  sweetmeat: object
  stowage: object
  contraption: stowage
  furnishing: object
objects:
  praline: {type: sweetmeat, description: "a hazelnut praline, 3 cm across"}
  truffle: {type: sweetmeat, description: "a round dark chocolate truffle, 3 cm across"}
  nougat: {type: sweetmeat, description: "a bar of nougat, 6 x 2.5 x 2 cm"}
  temperer: {type: contraption, description: "a small warming cabinet with a hinged glass door and an on/off button, standing at the back of the marble"}
  tiroir: {type: stowage, description: "a shallow sliding drawer built in under the marble worktop"}
  marble: {type: furnishing, description: "the cold marble worktop in front of the robot"}
predicates:
  Freehanded: {args: [], meaning: "there is nothing in the gripper"}
  Pinches: {args: [sweetmeat], meaning: "the robot has picked up the chocolate and holds it in its gripper"}
  Lounges: {args: [sweetmeat, furnishing], meaning: "the chocolate is lying on the worktop"}
  Ensconced: {args: [sweetmeat, stowage], meaning: "the chocolate has been put inside the cabinet or the drawer"}
  Yawning: {args: [stowage], meaning: "the cabinet door is swung open, or the drawer is pulled out"}
  Snug: {args: [stowage], meaning: "the cabinet door is shut, or the drawer is pushed all the way in"}
  Humming: {args: [contraption], meaning: "the warming cabinet has been switched on"}
  Quiescent: {args: [contraption], meaning: "the warming cabinet is turned off"}
init:
  - Freehanded()
  - Lounges(praline, marble)
  - Lounges(truffle, marble)
  - Lounges(nougat, marble)
  - Snug(temperer)
  - Snug(tiroir)
  - Quiescent(temperer)
goals:
  easy: ["Ensconced(praline, tiroir)"]
  medium: ["Ensconced(truffle, temperer)", "Humming(temperer)"]
  hard:
    - Ensconced(nougat, temperer)
    - Ensconced(praline, tiroir)
    - Snug(temperer)
    - Snug(tiroir)
