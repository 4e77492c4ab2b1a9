version: 1
name: dev_dairy
description: >-
  Unseen vocabulary (single arm, a cream jug and a glass, "holds no cream"): the glass is filled
  to the level each goal asks (half full, full) and the jug emptied.
platform: single-arm
types: {crockery: object, furniture: object}
objects:
  jug: {type: crockery, description: a jug full of cream, size: [0.054, 0.054, 0.12]}
  glass: {type: crockery, description: an empty glass}
  counter: {type: furniture, description: the counter}
predicates:
  HandFree: {args: [], meaning: the gripper holds nothing}
  Holds: {args: [crockery], meaning: the gripper holds the vessel}
  Atop: {args: [crockery, furniture], meaning: the vessel stands on the furniture}
  Brim: {args: [crockery], meaning: the vessel is full of cream}
  Half: {args: [crockery], meaning: the vessel is half full of cream}
  Dry: {args: [crockery], meaning: the vessel holds no cream}
init: ["HandFree()", "Atop(jug, counter)", "Atop(glass, counter)", "Brim(jug)", "Dry(glass)"]
goals:
  half: ["Half(glass)"]
  full: ["Brim(glass)"]
  emptied: ["Dry(jug)", "Atop(jug, counter)", "HandFree()"]
