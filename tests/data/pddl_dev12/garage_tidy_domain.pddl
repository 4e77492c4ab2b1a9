(define (domain garage_tidy)
  (:requirements :strips :typing)
  (:types agent_n_01 floor_n_01 shelf_n_01 workbench_n_01 toolbox_n_01 cabinet_n_01
          hammer_n_02 screwdriver_n_01 wrench_n_03 tape_measure_n_01 paintbrush_n_01
          rag_n_01 flashlight_n_01)
  (:predicates
    (ontop ?o1 ?o2)
    (inside ?o1 ?o2)
    (stowed_in ?o1 ?o2)
    (nextto ?o1 ?o2)
    (open ?o1)
    (onfloor ?o1 ?o2))
  (:action navigate_to
    :parameters (?a ?o ?f)
    :precondition (onfloor ?a ?f)
    :effect (nextto ?a ?o))
  (:action grasp_from_floor
    :parameters (?a ?o ?f)
    :precondition (and (nextto ?a ?o) (onfloor ?o ?f))
    :effect (not (onfloor ?o ?f)))
  (:action grasp_from_top
    :parameters (?a ?o ?s)
    :precondition (and (nextto ?a ?o) (ontop ?o ?s))
    :effect (not (ontop ?o ?s)))
  (:action place_ontop
    :parameters (?a ?o ?s)
    :precondition (nextto ?a ?s)
    :effect (ontop ?o ?s))
  (:action place_inside
    :parameters (?a ?o ?c)
    :precondition (and (nextto ?a ?c) (open ?c))
    :effect (inside ?o ?c))
  (:action stow_in
    :parameters (?a ?o ?c)
    :precondition (and (nextto ?a ?c) (open ?c))
    :effect (stowed_in ?o ?c))
  (:action open
    :parameters (?a ?c)
    :precondition (nextto ?a ?c)
    :effect (open ?c))
  (:action close
    :parameters (?a ?c)
    :precondition (and (nextto ?a ?c) (open ?c))
    :effect (not (open ?c))))
