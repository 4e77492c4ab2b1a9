version: 1
name: mailroom
description: >-
  Unseen vocabulary (Pinches, Ready, Lies, Filed, Vacant, Serves; pigeonholes that only an "empty"
  predicate and their words say are places, on the desk their descriptions name): a mailroom: two
  sorting robots; letters arrive on the intake desk at the left robot and are filed into the
  pigeonholes on the dispatch desk at the right robot.
platform: dual-arm
types:
  robot: object
  letter: object
  desk: object
  slot: object
objects:
  sorter_l: {type: robot, description: the left sorting robot}
  sorter_r: {type: robot, description: the right sorting robot}
  intake: {type: desk, description: the intake desk}
  dispatch: {type: desk, description: the dispatch desk}
  slot_1: {type: slot, description: a pigeonhole on the dispatch desk}
  slot_2: {type: slot, description: a pigeonhole on the dispatch desk}
  slot_3: {type: slot, description: a pigeonhole on the dispatch desk}
  slot_4: {type: slot, description: a pigeonhole on the dispatch desk}
  letter_a: {type: letter, description: an envelope}
  letter_b: {type: letter, description: an envelope}
  letter_c: {type: letter, description: an envelope}
  letter_d: {type: letter, description: an envelope}
predicates:
  Ready: {args: [robot], meaning: the robot's gripper is empty}
  Pinches: {args: [robot, letter], meaning: the robot holds the letter}
  Lies: {args: [letter, desk], meaning: the letter lies on the desk}
  Filed: {args: [letter, slot], meaning: the letter lies on the pigeonhole}
  Vacant: {args: [slot], meaning: nothing lies on the pigeonhole}
  Serves: {args: [robot, desk], meaning: the robot stands at the desk}
init:
  - Ready(sorter_l)
  - Ready(sorter_r)
  - Serves(sorter_l, intake)
  - Serves(sorter_r, dispatch)
  - Lies(letter_a, intake)
  - Lies(letter_b, intake)
  - Lies(letter_c, intake)
  - Lies(letter_d, intake)
  - Vacant(slot_1)
  - Vacant(slot_2)
  - Vacant(slot_3)
  - Vacant(slot_4)
goals:
  one: ["Filed(letter_a, slot_1)"]
  all: ["Filed(letter_a, slot_1)", "Filed(letter_b, slot_2)", "Filed(letter_c, slot_3)", "Filed(letter_d, slot_4)"]
