; Reference ("expert-designed") action models for task set T6 Tidy Home.
; Driving to the object is part of each skill of the mobile manipulator.
; Ground truth for tests and evaluation; never read by the grounding algorithms.
(define (domain tidy_home)
  (:requirements :strips :typing)
  (:types item surface container - object)
  (:predicates (IsHandEmpty) (IsHolding ?x - item) (On ?x - item ?s - surface)
               (In ?x - item ?c - container) (IsClosed ?c - container) (IsOpened ?c - container))
  (:action Pick
    :parameters (?x - item ?s - surface)
    :precondition (and (IsHandEmpty) (On ?x ?s))
    :effect (and (IsHolding ?x) (not (IsHandEmpty)) (not (On ?x ?s))))
  (:action Put
    :parameters (?x - item ?s - surface)
    :precondition (IsHolding ?x)
    :effect (and (On ?x ?s) (IsHandEmpty) (not (IsHolding ?x))))
  (:action PutIn
    :parameters (?x - item ?c - container)
    :precondition (and (IsHolding ?x) (IsOpened ?c))
    :effect (and (In ?x ?c) (IsHandEmpty) (not (IsHolding ?x))))
  (:action TakeOut
    :parameters (?x - item ?c - container)
    :precondition (and (IsHandEmpty) (In ?x ?c) (IsOpened ?c))
    :effect (and (IsHolding ?x) (not (IsHandEmpty)) (not (In ?x ?c))))
  (:action Open
    :parameters (?c - container)
    :precondition (and (IsHandEmpty) (IsClosed ?c))
    :effect (and (IsOpened ?c) (not (IsClosed ?c))))
  (:action Close
    :parameters (?c - container)
    :precondition (and (IsHandEmpty) (IsOpened ?c))
    :effect (and (IsClosed ?c) (not (IsOpened ?c)))))
