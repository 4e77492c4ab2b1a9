; Reference ("expert-designed") action models for task set T3 Storage.
; A robot reaches the table it stands at (On ?r ?s) and the center table.
; Two arms can place what they carry together only where both reach: the
; center table and the box board on it (tests/test_pybullet.py shows the other
; arm cannot reach a side table). An item can be handed from one arm to the
; other, and put down on the center table, at a spot the arm reaches (both
; shown there); the paper's reference has neither. Items are not picked from
; the center table: one there may stand beyond the acting arm's reach.
; Ground truth for tests and evaluation; never read by the grounding algorithms.
(define (domain storage)
  (:requirements :strips :typing)
  (:types thing - object
          robot item box surface - thing
          left_arm right_arm - robot)
  (:constants center_table box_board - surface)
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
  (:action PutOnCenterTable
    :parameters (?r - robot ?x - item)
    :precondition (IsHolding ?r ?x)
    :effect (and (On ?x center_table) (IsHandEmpty ?r) (not (IsHolding ?r ?x))))
  (:action Handover
    :parameters (?from - robot ?to - robot ?x - item)
    :precondition (and (IsHolding ?from ?x) (IsHandEmpty ?to))
    :effect (and (IsHolding ?to ?x) (IsHandEmpty ?from)
                 (not (IsHolding ?from ?x)) (not (IsHandEmpty ?to))))
  (:action PlaceTogetherOnCenterTable
    :parameters (?l - left_arm ?r - right_arm ?b - box)
    :precondition (and (IsHolding ?l ?b) (IsHolding ?r ?b))
    :effect (and (On ?b center_table) (IsHandEmpty ?l) (IsHandEmpty ?r)
                 (not (IsHolding ?l ?b)) (not (IsHolding ?r ?b))))
  (:action PlaceTogetherOnBoxBoard
    :parameters (?l - left_arm ?r - right_arm ?b - box)
    :precondition (and (IsHolding ?l ?b) (IsHolding ?r ?b))
    :effect (and (On ?b box_board) (IsHandEmpty ?l) (IsHandEmpty ?r)
                 (not (IsHolding ?l ?b)) (not (IsHolding ?r ?b)))))
