(define (problem stocking_pantry_0)
  (:domain household_stocking_pantry)
  (:objects apple_n_01_1 apple_n_01_2 - apple_n_01 can_n_01_1 - can_n_01 lamp_n_02_1 - lamp_n_02
            shelf_n_01_1 - shelf_n_01 table_n_02_1 - table_n_02 floor_n_01_1 - floor_n_01
            agent_n_01_1 - agent_n_01)
  (:init (ontop apple_n_01_1 table_n_02_1) (ontop apple_n_01_2 table_n_02_1)
         (ontop can_n_01_1 table_n_02_1) (onfloor agent_n_01_1 floor_n_01_1))
  (:goal (and (ontop apple_n_01_1 shelf_n_01_1) (ontop can_n_01_1 shelf_n_01_1)
              (toggled_on lamp_n_02_1)))
)
