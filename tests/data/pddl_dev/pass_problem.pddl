(define (problem pass_tools_0)
  (:domain igibson_pass)
  (:objects agent_n_01_1 agent_n_01_2 - agent_n_01 screwdriver_n_01_1 - screwdriver_n_01 hammer_n_02_1 - hammer_n_02
            workbench_n_01_1 workbench_n_01_2 - workbench_n_01)
  (:init (ontop screwdriver_n_01_1 workbench_n_01_1) (ontop hammer_n_02_1 workbench_n_01_1)
         (nextto agent_n_01_1 workbench_n_01_1) (nextto agent_n_01_2 workbench_n_01_2))
  (:goal (and (ontop screwdriver_n_01_1 workbench_n_01_2) (ontop hammer_n_02_1 workbench_n_01_2)))
)
