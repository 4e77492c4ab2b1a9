(define (domain pantry_restock)
  (:requirements :strips :typing)
  (:types agent_n_01 floor_n_01 countertop_n_01 cabinet_n_01 bin_n_01
          can_n_01 carton_n_02 bottle_n_01 spoon_n_01 sack_n_01 jar_n_01)
  (:predicates
    (ontop ?o1 ?o2)
    (inside ?o1 ?o2)
    (contained_in ?o1 ?o2)
    (nextto ?o1 ?o2)
    (open ?o1)
    (onfloor ?o1 ?o2))
  (:action grasp
    :parameters (?a ?o ?s)
    :precondition (and (nextto ?a ?s) (ontop ?o ?s))
    :effect (not (ontop ?o ?s)))
  (:action place_in_cabinet
    :parameters (?a ?o ?c)
    :precondition (and (nextto ?a ?c) (open ?c))
    :effect (contained_in ?o ?c))
  (:action place_inside
    :parameters (?a ?o ?c)
    :precondition (and (nextto ?a ?c) (open ?c))
    :effect (inside ?o ?c))
  (:action open
    :parameters (?a ?c)
    :precondition (nextto ?a ?c)
    :effect (open ?c)))
