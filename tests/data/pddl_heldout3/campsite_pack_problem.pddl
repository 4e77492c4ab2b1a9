(define (problem campsite_pack_0)
  (:domain campsite_pack)
  (:objects
    agent_n_01_1 - agent_n_01
    floor_n_01_1 - floor_n_01
    picnic_table_n_01_1 - picnic_table_n_01
    cooler_n_01_1 - cooler_n_01
    backpack_n_01_1 - backpack_n_01
    lantern_n_01_1 - lantern_n_01
    sleeping_bag_n_01_1 - sleeping_bag_n_01
    canteen_n_01_1 - canteen_n_01
    flashlight_n_01_1 - flashlight_n_01)
  (:init
    (onfloor agent_n_01_1 floor_n_01_1)
    (onfloor picnic_table_n_01_1 floor_n_01_1)
    (onfloor cooler_n_01_1 floor_n_01_1)
    (onfloor backpack_n_01_1 floor_n_01_1)
    (nextto cooler_n_01_1 picnic_table_n_01_1)
    (open cooler_n_01_1)
    (ontop lantern_n_01_1 picnic_table_n_01_1)
    (ontop sleeping_bag_n_01_1 picnic_table_n_01_1)
    (ontop canteen_n_01_1 picnic_table_n_01_1)
    (within flashlight_n_01_1 backpack_n_01_1))
  (:goal
    (and
      (onfloor lantern_n_01_1 floor_n_01_1)
      (onfloor sleeping_bag_n_01_1 floor_n_01_1)
      (within canteen_n_01_1 cooler_n_01_1)))
)
