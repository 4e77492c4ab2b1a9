(define (problem office_filing_0)
  (:domain office_filing)
  (:objects
    agent_n_01_1 - agent_n_01
    floor_n_01_1 - floor_n_01
    desk_n_01_1 - desk_n_01
    filing_cabinet_n_01_1 filing_cabinet_n_01_2 - filing_cabinet_n_01
    wastebasket_n_01_1 - wastebasket_n_01
    folder_n_02_1 folder_n_02_2 - folder_n_02
    stapler_n_01_1 - stapler_n_01
    envelope_n_01_1 - envelope_n_01
    pencil_n_01_1 - pencil_n_01)
  (:init
    (onfloor agent_n_01_1 floor_n_01_1)
    (onfloor desk_n_01_1 floor_n_01_1)
    (onfloor filing_cabinet_n_01_1 floor_n_01_1)
    (onfloor filing_cabinet_n_01_2 floor_n_01_1)
    (onfloor wastebasket_n_01_1 floor_n_01_1)
    (nextto filing_cabinet_n_01_1 desk_n_01_1)
    (nextto filing_cabinet_n_01_2 filing_cabinet_n_01_1)
    (nextto wastebasket_n_01_1 desk_n_01_1)
    (open filing_cabinet_n_01_1)
    (ontop folder_n_02_1 desk_n_01_1)
    (ontop folder_n_02_2 desk_n_01_1)
    (ontop envelope_n_01_1 desk_n_01_1)
    (ontop pencil_n_01_1 desk_n_01_1)
    (onfloor stapler_n_01_1 floor_n_01_1))
  (:goal
    (and
      (inside folder_n_02_1 filing_cabinet_n_01_1)
      (inside envelope_n_01_1 filing_cabinet_n_01_1)
      (inside folder_n_02_2 filing_cabinet_n_01_2)
      (ontop stapler_n_01_1 desk_n_01_1)))
)
