; Reference ("expert-designed") action models for task set T2 Blocks.
; Ground truth for tests and evaluation; never read by the grounding algorithms.
(define (domain blocks)
  (:requirements :strips :typing)
  (:types support - object
          block surface - support)
  (:predicates (IsHandEmpty) (IsHolding ?x - block) (Clear ?x - block)
               (On ?x - block ?y - support))
  (:action Pick
    :parameters (?x - block ?s - surface)
    :precondition (and (IsHandEmpty) (Clear ?x) (On ?x ?s))
    :effect (and (IsHolding ?x) (not (IsHandEmpty)) (not (Clear ?x)) (not (On ?x ?s))))
  (:action Unstack
    :parameters (?x - block ?y - block)
    :precondition (and (IsHandEmpty) (Clear ?x) (On ?x ?y))
    :effect (and (IsHolding ?x) (Clear ?y) (not (IsHandEmpty)) (not (Clear ?x)) (not (On ?x ?y))))
  (:action PutDown
    :parameters (?x - block ?s - surface)
    :precondition (IsHolding ?x)
    :effect (and (On ?x ?s) (Clear ?x) (IsHandEmpty) (not (IsHolding ?x))))
  (:action Stack
    :parameters (?x - block ?y - block)
    :precondition (and (IsHolding ?x) (Clear ?y))
    :effect (and (On ?x ?y) (Clear ?x) (IsHandEmpty) (not (IsHolding ?x)) (not (Clear ?y)))))
