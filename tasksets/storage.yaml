version: 1
name: storage
description: >-
  T3 Storage ("Clean" in the authors' code; dual-arm Franka). Each arm puts the
  lego from its own table into the big box on the center table; the big box
  needs both arms to lift it onto the box board.
platform: dual-arm
types:
  thing: object
  robot: thing
  left_arm: robot
  right_arm: robot
  item: thing
  box: thing
  surface: thing
objects:
  left_franka: {type: left_arm, description: the Franka arm on the left}
  right_franka: {type: right_arm, description: the Franka arm on the right}
  left_lego: {type: item, description: a lego brick on the left table, size: [0.032, 0.048, 0.024]}
  right_lego: {type: item, description: a lego brick on the right table, size: [0.032, 0.048, 0.024]}
  center_big_box: {type: box, description: an open box too big and heavy for one arm}
  box_board: {type: surface, description: a board on the center table where the box is stored}
  left_table: {type: surface, description: the table in front of the left arm}
  right_table: {type: surface, description: the table in front of the right arm}
  center_table: {type: surface, description: the table between the two arms}
predicates:
  IsHandEmpty: {args: [robot], meaning: the robot's gripper holds nothing}
  IsHolding: {args: [robot, thing], meaning: the robot's gripper holds the thing}
  On: {args: [thing, surface], meaning: the thing stands on the surface (a robot stands at its table)}
  In: {args: [item, box], meaning: the item lies inside the box}
  BigBoxNeedTwoFrankaHoldTogether: {args: [], meaning: the big box can only be lifted by both arms together}
init:
  - IsHandEmpty(left_franka)
  - IsHandEmpty(right_franka)
  - On(left_franka, left_table)
  - On(right_franka, right_table)
  - On(left_lego, left_table)
  - On(right_lego, right_table)
  - On(center_big_box, center_table)
  - On(box_board, center_table)
  - BigBoxNeedTwoFrankaHoldTogether()
goals:
  easy: ["In(left_lego, center_big_box)"]
  medium: ["In(right_lego, center_big_box)"]
  hard: ["On(center_big_box, box_board)"]
scene:
  arm_spacing: 0.7
  reach: {left_franka: [left_table, center_table], right_franka: [right_table, center_table]}
