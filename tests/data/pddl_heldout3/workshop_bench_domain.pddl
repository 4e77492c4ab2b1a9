(define (domain workshop_bench)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    arm_n_01 floor_n_01 workbench_n_01 sawhorse_n_01 toolbox_n_01
    hammer_n_02 screwdriver_n_01 wrench_n_03 tape_measure_n_01 - object)
  (:predicates
    (atop ?o1 ?o2)
    (inside ?o1 ?o2)
    (beside ?o1 ?o2)
    (on_ground ?o1 ?o2)
    (opened ?o1))
)
