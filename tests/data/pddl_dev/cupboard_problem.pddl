(define (problem put_away_jars_0)
  (:domain igibson_cupboard)
  (:objects jar_n_01_1 jar_n_01_2 - jar_n_01 cabinet_n_01_1 - cabinet_n_01 countertop_n_01_1 - countertop_n_01
            floor_n_01_1 - floor_n_01 agent_n_01_1 - agent_n_01)
  (:init (ontop jar_n_01_1 countertop_n_01_1) (ontop jar_n_01_2 countertop_n_01_1) (onfloor agent_n_01_1 floor_n_01_1))
  (:goal (and (inside jar_n_01_1 cabinet_n_01_1) (inside jar_n_01_2 cabinet_n_01_1) (not (open cabinet_n_01_1))))
)
