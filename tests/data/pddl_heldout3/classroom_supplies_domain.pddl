(define (domain classroom_supplies)
  (:requirements :strips :typing)
  (:types
    agent_n_01 floor_n_01 table_n_02 bin_n_01 marker_n_03 eraser_n_01
    ruler_n_02 scissors_n_01 globe_n_03 - object)
  (:predicates
    (resting_on ?o1 ?o2)
    (stored_in ?o1 ?o2)
    (adjacent ?o1 ?o2)
    (on_floor ?o1 ?o2))
)
