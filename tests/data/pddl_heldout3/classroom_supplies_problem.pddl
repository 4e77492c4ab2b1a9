(define (problem classroom_supplies_0)
  (:domain classroom_supplies)
  (:objects
    agent_n_01_1 - agent_n_01
    floor_n_01_1 - floor_n_01
    table_n_02_1 table_n_02_2 - table_n_02
    bin_n_01_1 - bin_n_01
    marker_n_03_1 - marker_n_03
    eraser_n_01_1 - eraser_n_01
    ruler_n_02_1 - ruler_n_02
    scissors_n_01_1 - scissors_n_01
    globe_n_03_1 - globe_n_03)
  (:init
    (on_floor agent_n_01_1 floor_n_01_1)
    (on_floor table_n_02_1 floor_n_01_1)
    (on_floor table_n_02_2 floor_n_01_1)
    (on_floor bin_n_01_1 floor_n_01_1)
    (adjacent table_n_02_1 table_n_02_2)
    (adjacent table_n_02_2 table_n_02_1)
    (adjacent bin_n_01_1 table_n_02_2)
    (resting_on marker_n_03_1 table_n_02_1)
    (resting_on eraser_n_01_1 table_n_02_1)
    (resting_on ruler_n_02_1 table_n_02_2)
    (resting_on globe_n_03_1 table_n_02_2)
    (on_floor scissors_n_01_1 floor_n_01_1))
  (:goal
    (and
      (stored_in marker_n_03_1 bin_n_01_1)
      (stored_in eraser_n_01_1 bin_n_01_1)
      (stored_in ruler_n_02_1 bin_n_01_1)
      (stored_in scissors_n_01_1 bin_n_01_1)
      (resting_on globe_n_03_1 table_n_02_1)))
)
