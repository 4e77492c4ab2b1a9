(define (problem garage_tidy_0)
  (:domain garage_tidy)
  (:objects
    agent_n_01_1 - agent_n_01
    floor_n_01_1 - floor_n_01
    shelf_n_01_1 - shelf_n_01
    workbench_n_01_1 - workbench_n_01
    toolbox_n_01_1 - toolbox_n_01
    cabinet_n_01_1 - cabinet_n_01
    hammer_n_02_1 - hammer_n_02
    screwdriver_n_01_1 - screwdriver_n_01
    wrench_n_03_1 - wrench_n_03
    tape_measure_n_01_1 - tape_measure_n_01
    paintbrush_n_01_1 - paintbrush_n_01
    rag_n_01_1 - rag_n_01
    flashlight_n_01_1 - flashlight_n_01)
  (:init
    (onfloor agent_n_01_1 floor_n_01_1)
    (onfloor shelf_n_01_1 floor_n_01_1)
    (onfloor workbench_n_01_1 floor_n_01_1)
    (onfloor toolbox_n_01_1 floor_n_01_1)
    (onfloor cabinet_n_01_1 floor_n_01_1)
    (open toolbox_n_01_1)
    (ontop hammer_n_02_1 workbench_n_01_1)
    (onfloor screwdriver_n_01_1 floor_n_01_1)
    (ontop wrench_n_03_1 workbench_n_01_1)
    (stowed_in tape_measure_n_01_1 toolbox_n_01_1)
    (onfloor paintbrush_n_01_1 floor_n_01_1)
    (ontop rag_n_01_1 workbench_n_01_1)
    (onfloor flashlight_n_01_1 floor_n_01_1)
    (nextto toolbox_n_01_1 workbench_n_01_1))
  (:goal (and
    (stowed_in hammer_n_02_1 toolbox_n_01_1)
    (stowed_in screwdriver_n_01_1 toolbox_n_01_1)
    (stowed_in wrench_n_03_1 toolbox_n_01_1)
    (ontop paintbrush_n_01_1 shelf_n_01_1)
    (ontop flashlight_n_01_1 shelf_n_01_1)
    (inside rag_n_01_1 cabinet_n_01_1))))
