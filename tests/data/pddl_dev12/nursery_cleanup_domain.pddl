(define (domain nursery_cleanup)
  (:requirements :strips :typing :negative-preconditions)
  (:types agent_n_01 floor_n_01 crib_n_01 dresser_n_05 toy_box_n_01 hamper_n_02
          teddy_n_01 rattle_n_01 block_n_01 blanket_n_01 bib_n_02 pacifier_n_01 sock_n_01)
  (:predicates
    (atop ?o1 ?o2)
    (inside ?o1 ?o2)
    (nextto ?o1 ?o2)
    (open ?o1)
    (onfloor ?o1 ?o2))
  (:action navigate_to
    :parameters (?a ?o ?f)
    :precondition (onfloor ?a ?f)
    :effect (nextto ?a ?o))
  (:action grasp
    :parameters (?a ?o ?f)
    :precondition (and (nextto ?a ?o) (onfloor ?o ?f))
    :effect (not (onfloor ?o ?f)))
  (:action place_atop
    :parameters (?a ?o ?s)
    :precondition (nextto ?a ?s)
    :effect (atop ?o ?s))
  (:action place_inside
    :parameters (?a ?o ?c)
    :precondition (and (nextto ?a ?c) (open ?c))
    :effect (inside ?o ?c))
  (:action open
    :parameters (?a ?c)
    :precondition (and (nextto ?a ?c) (not (open ?c)))
    :effect (open ?c))
  (:action close
    :parameters (?a ?c)
    :precondition (and (nextto ?a ?c) (open ?c))
    :effect (not (open ?c))))
