; Reference ("expert-designed") action models for task set T3 Storage.
; A robot reaches the table it stands at (On ?r ?s) and the center table.
; Ground truth for tests and evaluation; never read by the grounding algorithms.
(define (domain storage)
  (:requirements :strips :typing)
  (:types thing - object
          robot item box surface - thing
          left_arm right_arm - robot)
  (:predicates (IsHandEmpty ?r - robot) (IsHolding ?r - robot ?x - thing)
               (On ?x - thing ?s - surface) (In ?x - item ?b - box)
               (BigBoxNeedTwoFrankaHoldTogether))
  (:action Pick
    :parameters (?r - robot ?x - item ?s - surface)
    :precondition (and (IsHandEmpty ?r) (On ?r ?s) (On ?x ?s))
    :effect (and (IsHolding ?r ?x) (not (IsHandEmpty ?r)) (not (On ?x ?s))))
  (:action PutIn
    :parameters (?r - robot ?x - item ?b - box)
    :precondition (IsHolding ?r ?x)
    :effect (and (In ?x ?b) (IsHandEmpty ?r) (not (IsHolding ?r ?x))))
  (:action Put
    :parameters (?r - robot ?x - item ?s - surface)
    :precondition (and (IsHolding ?r ?x) (On ?r ?s))
    :effect (and (On ?x ?s) (IsHandEmpty ?r) (not (IsHolding ?r ?x))))
  (:action LiftTogether
    :parameters (?l - left_arm ?r - right_arm ?b - box ?s - surface)
    :precondition (and (BigBoxNeedTwoFrankaHoldTogether) (IsHandEmpty ?l) (IsHandEmpty ?r) (On ?b ?s))
    :effect (and (IsHolding ?l ?b) (IsHolding ?r ?b)
                 (not (IsHandEmpty ?l)) (not (IsHandEmpty ?r)) (not (On ?b ?s))))
  (:action PlaceTogether
    :parameters (?l - left_arm ?r - right_arm ?b - box ?s - surface)
    :precondition (and (IsHolding ?l ?b) (IsHolding ?r ?b))
    :effect (and (On ?b ?s) (IsHandEmpty ?l) (IsHandEmpty ?r)
                 (not (IsHolding ?l ?b)) (not (IsHolding ?r ?b)))))
