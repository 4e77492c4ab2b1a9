(define (problem sorting_stationery_0)
  (:domain household_sorting_stationery)
  (:objects notebook_n_01_1 - notebook_n_01 pencil_n_01_1 - pencil_n_01 stapler_n_01_1 - stapler_n_01
            table_n_02_1 table_n_02_2 - table_n_02 agent_n_01_1 agent_n_01_2 - agent_n_01)
  (:init (nextto agent_n_01_1 table_n_02_1) (nextto agent_n_01_2 table_n_02_2)
         (ontop notebook_n_01_1 table_n_02_1) (ontop pencil_n_01_1 table_n_02_1)
         (ontop stapler_n_01_1 table_n_02_2))
  (:goal (and (ontop notebook_n_01_1 table_n_02_2) (ontop stapler_n_01_1 table_n_02_1)))
)
