(define (problem workshop_bench_0)
  (:domain workshop_bench)
  (:objects
    arm_n_01_1 arm_n_01_2 - arm_n_01
    floor_n_01_1 - floor_n_01
    workbench_n_01_1 - workbench_n_01
    sawhorse_n_01_1 - sawhorse_n_01
    toolbox_n_01_1 - toolbox_n_01
    hammer_n_02_1 - hammer_n_02
    screwdriver_n_01_1 - screwdriver_n_01
    wrench_n_03_1 - wrench_n_03
    tape_measure_n_01_1 - tape_measure_n_01)
  (:init
    (on_ground arm_n_01_1 floor_n_01_1)
    (on_ground arm_n_01_2 floor_n_01_1)
    (on_ground workbench_n_01_1 floor_n_01_1)
    (on_ground sawhorse_n_01_1 floor_n_01_1)
    (beside sawhorse_n_01_1 workbench_n_01_1)
    (atop toolbox_n_01_1 workbench_n_01_1)
    (opened toolbox_n_01_1)
    (atop hammer_n_02_1 sawhorse_n_01_1)
    (atop screwdriver_n_01_1 workbench_n_01_1)
    (on_ground wrench_n_03_1 floor_n_01_1)
    (inside tape_measure_n_01_1 toolbox_n_01_1))
  (:goal
    (and
      (inside hammer_n_02_1 toolbox_n_01_1)
      (inside screwdriver_n_01_1 toolbox_n_01_1)
      (atop wrench_n_03_1 workbench_n_01_1)
      (not (opened toolbox_n_01_1))))
)
