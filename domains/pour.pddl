; Reference ("expert-designed") action models for task set T5 Pour.
; A robot reaches the table it stands at (On ?r ?s); a full bottle pours half
; into an empty cup, a half-full one pours the rest. The pour moves half a bottle:
; into a half-full cup it fills the cup (TopUp), into a full one it spills
; (Overflow). The paper's reference has only the two pours into an empty cup;
; tests/test_pybullet.py shows the other four in PyBullet.
; Ground truth for tests and evaluation; never read by the grounding algorithms.
(define (domain pour)
  (:requirements :strips :typing)
  (:types thing surface - object
          robot vessel - thing
          left_arm right_arm - robot
          cup bottle - vessel)
  (:predicates (IsHandEmpty ?r - robot) (IsHolding ?r - robot ?x - vessel)
               (On ?x - thing ?s - surface) (IsFull ?v - vessel) (IsHalfFull ?v - vessel)
               (IsEmpty ?v - vessel) (CanGrasp ?r - robot ?v - vessel) (CupNeedGraspAndSupport))
  (:action Pick
    :parameters (?r - robot ?x - vessel ?s - surface)
    :precondition (and (IsHandEmpty ?r) (CanGrasp ?r ?x) (On ?r ?s) (On ?x ?s))
    :effect (and (IsHolding ?r ?x) (not (IsHandEmpty ?r)) (not (On ?x ?s))))
  (:action Put
    :parameters (?r - robot ?x - vessel ?s - surface)
    :precondition (and (IsHolding ?r ?x) (On ?r ?s))
    :effect (and (On ?x ?s) (IsHandEmpty ?r) (not (IsHolding ?r ?x))))
  (:action PourHalf
    :parameters (?r - robot ?from - vessel ?to - cup ?s - surface)
    :precondition (and (CupNeedGraspAndSupport) (IsHolding ?r ?from) (IsFull ?from)
                       (IsEmpty ?to) (On ?r ?s) (On ?to ?s))
    :effect (and (IsHalfFull ?from) (IsHalfFull ?to) (not (IsFull ?from)) (not (IsEmpty ?to))))
  (:action PourRest
    :parameters (?r - robot ?from - vessel ?to - cup ?s - surface)
    :precondition (and (CupNeedGraspAndSupport) (IsHolding ?r ?from) (IsHalfFull ?from)
                       (IsEmpty ?to) (On ?r ?s) (On ?to ?s))
    :effect (and (IsEmpty ?from) (IsHalfFull ?to) (not (IsHalfFull ?from)) (not (IsEmpty ?to))))
  (:action PourHalfTopUp
    :parameters (?r - robot ?from - vessel ?to - cup ?s - surface)
    :precondition (and (CupNeedGraspAndSupport) (IsHolding ?r ?from) (IsFull ?from)
                       (IsHalfFull ?to) (On ?r ?s) (On ?to ?s))
    :effect (and (IsHalfFull ?from) (IsFull ?to) (not (IsFull ?from)) (not (IsHalfFull ?to))))
  (:action PourRestTopUp
    :parameters (?r - robot ?from - vessel ?to - cup ?s - surface)
    :precondition (and (CupNeedGraspAndSupport) (IsHolding ?r ?from) (IsHalfFull ?from)
                       (IsHalfFull ?to) (On ?r ?s) (On ?to ?s))
    :effect (and (IsEmpty ?from) (IsFull ?to) (not (IsHalfFull ?from)) (not (IsHalfFull ?to))))
  (:action PourHalfOverflow
    :parameters (?r - robot ?from - vessel ?to - cup ?s - surface)
    :precondition (and (CupNeedGraspAndSupport) (IsHolding ?r ?from) (IsFull ?from)
                       (IsFull ?to) (On ?r ?s) (On ?to ?s))
    :effect (and (IsHalfFull ?from) (not (IsFull ?from))))
  (:action PourRestOverflow
    :parameters (?r - robot ?from - vessel ?to - cup ?s - surface)
    :precondition (and (CupNeedGraspAndSupport) (IsHolding ?r ?from) (IsHalfFull ?from)
                       (IsFull ?to) (On ?r ?s) (On ?to ?s))
    :effect (and (IsEmpty ?from) (not (IsHalfFull ?from)))))
