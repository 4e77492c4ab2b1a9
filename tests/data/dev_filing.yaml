version: 1
name: dev_filing
description: >-
  Unseen vocabulary (single arm, a drawer): two folders are filed into the drawer of a filing
  cabinet, which slides out and back on a prismatic joint; a stapler stays on the desk.
platform: single-arm
types:
  paperwork: object
  furniture: object
  storage: object
objects:
  invoices: {type: paperwork, description: a folder of invoices}
  receipts: {type: paperwork, description: a folder of receipts}
  stapler: {type: paperwork, description: a stapler}
  desk: {type: furniture, description: the office desk}
  cabinet: {type: storage, description: a filing cabinet with one drawer that slides open and shut}
predicates:
  Free: {args: [], meaning: the gripper holds nothing}
  Carrying: {args: [paperwork], meaning: the gripper holds the paperwork}
  Lies: {args: [paperwork, furniture], meaning: the paperwork lies on the furniture}
  Filed: {args: [paperwork, storage], meaning: the paperwork is inside the storage}
  PulledOut: {args: [storage], meaning: the drawer is pulled out (open)}
  PushedIn: {args: [storage], meaning: the drawer is pushed in (closed)}
init:
  - Free()
  - Lies(invoices, desk)
  - Lies(receipts, desk)
  - Lies(stapler, desk)
  - PushedIn(cabinet)
goals:
  easy: ["PulledOut(cabinet)"]
  medium: ["Filed(invoices, cabinet)"]
  hard: ["Filed(invoices, cabinet)", "Filed(receipts, cabinet)", "PushedIn(cabinet)", "Lies(stapler, desk)"]
