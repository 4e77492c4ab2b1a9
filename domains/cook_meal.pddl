; Reference ("expert-designed") action models for task set T7 Cook Meal.
; An appliance is switched on only with its door closed. Food is taken out of
; an open appliance (TakeOut; not in the paper's reference, shown in PyBullet
; by tests/test_pybullet.py).
; Ground truth for tests and evaluation; never read by the grounding algorithms.
(define (domain cook_meal)
  (:requirements :strips :typing)
  (:types item surface switchable - object
          appliance switch - switchable)
  (:predicates (IsHandEmpty) (IsHolding ?x - item) (On ?x - item ?s - surface)
               (In ?x - item ?a - appliance) (IsClosed ?a - appliance) (IsOpened ?a - appliance)
               (IsSwitchedOn ?d - switchable) (IsSwitchedOff ?d - switchable))
  (:action Pick
    :parameters (?x - item ?s - surface)
    :precondition (and (IsHandEmpty) (On ?x ?s))
    :effect (and (IsHolding ?x) (not (IsHandEmpty)) (not (On ?x ?s))))
  (:action Put
    :parameters (?x - item ?s - surface)
    :precondition (IsHolding ?x)
    :effect (and (On ?x ?s) (IsHandEmpty) (not (IsHolding ?x))))
  (:action PutIn
    :parameters (?x - item ?a - appliance)
    :precondition (and (IsHolding ?x) (IsOpened ?a))
    :effect (and (In ?x ?a) (IsHandEmpty) (not (IsHolding ?x))))
  (:action TakeOut
    :parameters (?x - item ?a - appliance)
    :precondition (and (IsHandEmpty) (In ?x ?a) (IsOpened ?a))
    :effect (and (IsHolding ?x) (not (IsHandEmpty)) (not (In ?x ?a))))
  (:action Open
    :parameters (?a - appliance)
    :precondition (and (IsHandEmpty) (IsClosed ?a))
    :effect (and (IsOpened ?a) (not (IsClosed ?a))))
  (:action Close
    :parameters (?a - appliance)
    :precondition (and (IsHandEmpty) (IsOpened ?a))
    :effect (and (IsClosed ?a) (not (IsOpened ?a))))
  (:action SwitchOnAppliance
    :parameters (?a - appliance)
    :precondition (and (IsHandEmpty) (IsClosed ?a) (IsSwitchedOff ?a))
    :effect (and (IsSwitchedOn ?a) (not (IsSwitchedOff ?a))))
  (:action SwitchOn
    :parameters (?d - switch)
    :precondition (and (IsHandEmpty) (IsSwitchedOff ?d))
    :effect (and (IsSwitchedOn ?d) (not (IsSwitchedOff ?d))))
  (:action SwitchOff
    :parameters (?d - switchable)
    :precondition (and (IsHandEmpty) (IsSwitchedOn ?d))
    :effect (and (IsSwitchedOff ?d) (not (IsSwitchedOn ?d)))))
