(define (problem sort_fruit_0)
  (:domain igibson_fruit)
  (:objects apple_n_01_1 apple_n_01_2 - apple_n_01 pear_n_01_1 - pear_n_01 bin_n_01_1 - bin_n_01
            countertop_n_01_1 - countertop_n_01 floor_n_01_1 - floor_n_01)
  (:init (ontop apple_n_01_1 countertop_n_01_1) (ontop apple_n_01_2 countertop_n_01_1)
         (ontop pear_n_01_1 countertop_n_01_1) (onfloor bin_n_01_1 floor_n_01_1))
  (:goal (and (inside apple_n_01_1 bin_n_01_1) (inside apple_n_01_2 bin_n_01_1)))
)
