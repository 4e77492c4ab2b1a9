(define (problem putting_away_dishes_0)
  (:domain household_putting_away_dishes)
  (:objects mug_n_04_1 - mug_n_04 bowl_n_01_1 - bowl_n_01 cabinet_n_01_1 - cabinet_n_01
            table_n_02_1 - table_n_02 floor_n_01_1 - floor_n_01 agent_n_01_1 - agent_n_01)
  (:init (ontop mug_n_04_1 table_n_02_1) (ontop bowl_n_01_1 table_n_02_1)
         (onfloor agent_n_01_1 floor_n_01_1))
  (:goal (and (inside mug_n_04_1 cabinet_n_01_1) (inside bowl_n_01_1 cabinet_n_01_1)))
)
