; Reference ("expert-designed") action models for task set T1 Cover.
; Ground truth for tests and evaluation; never read by the grounding algorithms.
(define (domain cover)
  (:requirements :strips :typing)
  (:types location item - object
          place surface - location)
  (:predicates (IsHandEmpty) (IsHolding ?x - item) (IsEmpty ?p - place)
               (On ?x - item ?l - location))
  (:action PickFromSurface
    :parameters (?x - item ?s - surface)
    :precondition (and (IsHandEmpty) (On ?x ?s))
    :effect (and (IsHolding ?x) (not (IsHandEmpty)) (not (On ?x ?s))))
  (:action PickFromPlace
    :parameters (?x - item ?p - place)
    :precondition (and (IsHandEmpty) (On ?x ?p))
    :effect (and (IsHolding ?x) (IsEmpty ?p) (not (IsHandEmpty)) (not (On ?x ?p))))
  (:action PlaceOnPlace
    :parameters (?x - item ?p - place)
    :precondition (and (IsHolding ?x) (IsEmpty ?p))
    :effect (and (On ?x ?p) (IsHandEmpty) (not (IsHolding ?x)) (not (IsEmpty ?p))))
  (:action PlaceOnSurface
    :parameters (?x - item ?s - surface)
    :precondition (IsHolding ?x)
    :effect (and (On ?x ?s) (IsHandEmpty) (not (IsHolding ?x)))))
