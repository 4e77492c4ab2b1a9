; Reference ("expert-designed") action models for task set T4 Handover.
; A robot reaches only the table it stands at (On ?r ?s).
; Ground truth for tests and evaluation; never read by the grounding algorithms.
(define (domain handover)
  (:requirements :strips :typing)
  (:types thing surface - object
          robot item - thing
          left_arm right_arm - robot)
  (:predicates (IsHandEmpty ?r - robot) (IsHolding ?r - robot ?x - item)
               (On ?x - thing ?s - surface))
  (:action Pick
    :parameters (?r - robot ?x - item ?s - surface)
    :precondition (and (IsHandEmpty ?r) (On ?r ?s) (On ?x ?s))
    :effect (and (IsHolding ?r ?x) (not (IsHandEmpty ?r)) (not (On ?x ?s))))
  (:action Put
    :parameters (?r - robot ?x - item ?s - surface)
    :precondition (and (IsHolding ?r ?x) (On ?r ?s))
    :effect (and (On ?x ?s) (IsHandEmpty ?r) (not (IsHolding ?r ?x))))
  (:action Handover
    :parameters (?from - robot ?to - robot ?x - item)
    :precondition (and (IsHolding ?from ?x) (IsHandEmpty ?to))
    :effect (and (IsHolding ?to ?x) (IsHandEmpty ?from)
                 (not (IsHolding ?from ?x)) (not (IsHandEmpty ?to)))))
