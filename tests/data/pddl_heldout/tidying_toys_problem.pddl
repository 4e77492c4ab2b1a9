(define (problem tidying_toys_0)
  (:domain household_tidying_toys)
  (:objects teddy_n_01_1 - teddy_n_01 ball_n_01_1 - ball_n_01 block_n_01_1 - block_n_01
            bin_n_01_1 - bin_n_01 table_n_02_1 - table_n_02 floor_n_01_1 - floor_n_01
            agent_n_01_1 - agent_n_01)
  (:init (ontop teddy_n_01_1 table_n_02_1) (ontop ball_n_01_1 table_n_02_1)
         (ontop block_n_01_1 table_n_02_1) (onfloor bin_n_01_1 floor_n_01_1)
         (onfloor agent_n_01_1 floor_n_01_1))
  (:goal (and (nextto ball_n_01_1 teddy_n_01_1) (inside block_n_01_1 bin_n_01_1)))
)
