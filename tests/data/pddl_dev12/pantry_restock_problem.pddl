(define (problem pantry_restock_0)
  (:domain pantry_restock)
  (:objects
    agent_n_01_1 - agent_n_01
    floor_n_01_1 - floor_n_01
    countertop_n_01_1 - countertop_n_01
    cabinet_n_01_1 cabinet_n_01_2 - cabinet_n_01
    bin_n_01_1 - bin_n_01
    can_n_01_1 can_n_01_2 - can_n_01
    carton_n_02_1 - carton_n_02
    bottle_n_01_1 - bottle_n_01
    spoon_n_01_1 - spoon_n_01
    sack_n_01_1 - sack_n_01
    jar_n_01_1 - jar_n_01)
  (:init
    (onfloor agent_n_01_1 floor_n_01_1)
    (onfloor countertop_n_01_1 floor_n_01_1)
    (onfloor cabinet_n_01_1 floor_n_01_1)
    (onfloor cabinet_n_01_2 floor_n_01_1)
    (onfloor bin_n_01_1 floor_n_01_1)
    (open cabinet_n_01_1)
    (open bin_n_01_1)
    (nextto agent_n_01_1 countertop_n_01_1)
    (nextto cabinet_n_01_1 countertop_n_01_1)
    (nextto cabinet_n_01_2 countertop_n_01_1)
    (nextto bin_n_01_1 countertop_n_01_1)
    (ontop can_n_01_1 countertop_n_01_1)
    (ontop can_n_01_2 countertop_n_01_1)
    (ontop carton_n_02_1 countertop_n_01_1)
    (ontop bottle_n_01_1 countertop_n_01_1)
    (ontop spoon_n_01_1 countertop_n_01_1)
    (ontop sack_n_01_1 countertop_n_01_1)
    (contained_in jar_n_01_1 cabinet_n_01_1))
  (:goal (and
    (contained_in can_n_01_1 cabinet_n_01_1)
    (contained_in can_n_01_2 cabinet_n_01_1)
    (contained_in carton_n_02_1 cabinet_n_01_2)
    (contained_in sack_n_01_1 cabinet_n_01_2)
    (inside spoon_n_01_1 bin_n_01_1))))
