(define (domain office_filing)
  (:requirements :strips :typing)
  (:types
    agent_n_01 floor_n_01 desk_n_01 filing_cabinet_n_01 wastebasket_n_01
    folder_n_02 stapler_n_01 envelope_n_01 pencil_n_01 - object)
  (:predicates
    (ontop ?o1 ?o2)
    (inside ?o1 ?o2)
    (nextto ?o1 ?o2)
    (onfloor ?o1 ?o2)
    (open ?o1))
)
