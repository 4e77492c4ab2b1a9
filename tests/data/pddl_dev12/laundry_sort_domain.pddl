(define (domain laundry_sort)
  (:requirements :strips :typing)
  (:types agent_n_01 floor_n_01 table_n_02 washer_n_03 basket_n_01
          shirt_n_01 towel_n_01 jean_n_01 detergent_n_02 sock_n_01)
  (:predicates
    (ontop ?o1 ?o2)
    (laid_on ?o1 ?o2)
    (inside ?o1 ?o2)
    (nextto ?o1 ?o2)
    (open ?o1)
    (onfloor ?o1 ?o2))
  (:action navigate_to
    :parameters (?a ?o ?f)
    :precondition (onfloor ?a ?f)
    :effect (nextto ?a ?o))
  (:action grasp
    :parameters (?a ?o ?s)
    :precondition (and (nextto ?a ?o) (ontop ?o ?s))
    :effect (not (ontop ?o ?s)))
  (:action lay_on
    :parameters (?a ?o ?s)
    :precondition (nextto ?a ?s)
    :effect (laid_on ?o ?s))
  (:action place_ontop
    :parameters (?a ?o ?s)
    :precondition (nextto ?a ?s)
    :effect (ontop ?o ?s))
  (:action place_inside
    :parameters (?a ?o ?c)
    :precondition (and (nextto ?a ?c) (open ?c))
    :effect (inside ?o ?c))
  (:action open
    :parameters (?a ?c)
    :precondition (nextto ?a ?c)
    :effect (open ?c)))
