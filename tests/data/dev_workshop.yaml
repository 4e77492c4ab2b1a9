version: 1
name: dev_workshop
description: >-
  Unseen vocabulary (single arm, three tables): tools are tidied from the workbench in front of
  the arm onto a shelf on its left and a rack on its right.
platform: single-arm
types:
  tool: object
  furniture: object
objects:
  hammer: {type: tool, description: a small hammer head}
  wrench: {type: tool, description: a wrench}
  chisel: {type: tool, description: a chisel}
  workbench: {type: furniture, description: the workbench in front of the arm}
  shelf: {type: furniture, description: a low shelf on the arm's left}
  rack: {type: furniture, description: a tool rack on the arm's right}
predicates:
  GripperOpen: {args: [], meaning: the gripper holds nothing}
  Gripping: {args: [tool], meaning: the gripper holds the tool}
  StoredOn: {args: [tool, furniture], meaning: the tool rests on the furniture}
init:
  - GripperOpen()
  - StoredOn(hammer, workbench)
  - StoredOn(wrench, workbench)
  - StoredOn(chisel, workbench)
goals:
  easy: ["StoredOn(hammer, shelf)"]
  medium: ["StoredOn(wrench, rack)", "StoredOn(chisel, shelf)"]
  hard: ["StoredOn(hammer, rack)", "StoredOn(wrench, shelf)", "StoredOn(chisel, rack)", "GripperOpen()"]
