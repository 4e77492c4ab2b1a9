(define (domain bathroom_tidy)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    agent_n_01 floor_n_01 sink_n_01 cabinet_n_01 hamper_n_02
    toothbrush_n_01 toothpaste_n_01 towel_n_01 soap_n_01 - object)
  (:predicates
    (atop ?o1 ?o2)
    (within ?o1 ?o2)
    (beside ?o1 ?o2)
    (on_ground ?o1 ?o2)
    (open ?o1))
)
