(define (domain campsite_pack)
  (:requirements :strips :typing)
  (:types
    agent_n_01 floor_n_01 picnic_table_n_01 cooler_n_01 backpack_n_01
    lantern_n_01 sleeping_bag_n_01 canteen_n_01 flashlight_n_01 - object)
  (:predicates
    (ontop ?o1 ?o2)
    (within ?o1 ?o2)
    (nextto ?o1 ?o2)
    (onfloor ?o1 ?o2)
    (open ?o1))
)
