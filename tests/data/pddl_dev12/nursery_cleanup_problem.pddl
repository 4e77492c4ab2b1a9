(define (problem nursery_cleanup_0)
  (:domain nursery_cleanup)
  (:requirements :strips :typing :negative-preconditions)
  (:objects
    agent_n_01_1 - agent_n_01
    floor_n_01_1 - floor_n_01
    crib_n_01_1 - crib_n_01
    dresser_n_05_1 - dresser_n_05
    toy_box_n_01_1 - toy_box_n_01
    hamper_n_02_1 - hamper_n_02
    teddy_n_01_1 - teddy_n_01
    rattle_n_01_1 - rattle_n_01
    block_n_01_1 - block_n_01
    blanket_n_01_1 - blanket_n_01
    bib_n_02_1 - bib_n_02
    pacifier_n_01_1 - pacifier_n_01
    sock_n_01_1 - sock_n_01)
  (:init
    (onfloor agent_n_01_1 floor_n_01_1)
    (onfloor crib_n_01_1 floor_n_01_1)
    (onfloor dresser_n_05_1 floor_n_01_1)
    (onfloor toy_box_n_01_1 floor_n_01_1)
    (onfloor hamper_n_02_1 floor_n_01_1)
    (open toy_box_n_01_1)
    (open hamper_n_02_1)
    (onfloor teddy_n_01_1 floor_n_01_1)
    (atop rattle_n_01_1 crib_n_01_1)
    (onfloor block_n_01_1 floor_n_01_1)
    (onfloor blanket_n_01_1 floor_n_01_1)
    (atop bib_n_02_1 dresser_n_05_1)
    (atop pacifier_n_01_1 dresser_n_05_1)
    (onfloor sock_n_01_1 floor_n_01_1)
    (nextto hamper_n_02_1 dresser_n_05_1))
  (:goal (and
    (atop blanket_n_01_1 crib_n_01_1)
    (inside teddy_n_01_1 toy_box_n_01_1)
    (inside rattle_n_01_1 toy_box_n_01_1)
    (inside block_n_01_1 toy_box_n_01_1)
    (inside bib_n_02_1 hamper_n_02_1)
    (inside sock_n_01_1 hamper_n_02_1)
    (not (open toy_box_n_01_1)))))
