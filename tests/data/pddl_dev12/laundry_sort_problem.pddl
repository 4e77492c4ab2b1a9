(define (problem laundry_sort_0)
  (:domain laundry_sort)
  (:objects
    agent_n_01_1 - agent_n_01
    floor_n_01_1 - floor_n_01
    table_n_02_1 table_n_02_2 - table_n_02
    washer_n_03_1 - washer_n_03
    basket_n_01_1 - basket_n_01
    shirt_n_01_1 shirt_n_01_2 - shirt_n_01
    towel_n_01_1 towel_n_01_2 - towel_n_01
    jean_n_01_1 - jean_n_01
    detergent_n_02_1 - detergent_n_02
    sock_n_01_1 sock_n_01_2 - sock_n_01)
  (:init
    (onfloor agent_n_01_1 floor_n_01_1)
    (onfloor table_n_02_1 floor_n_01_1)
    (onfloor table_n_02_2 floor_n_01_1)
    (onfloor washer_n_03_1 floor_n_01_1)
    (onfloor basket_n_01_1 floor_n_01_1)
    (open basket_n_01_1)
    (ontop shirt_n_01_1 table_n_02_1)
    (ontop shirt_n_01_2 table_n_02_1)
    (ontop towel_n_01_1 table_n_02_1)
    (inside towel_n_01_2 basket_n_01_1)
    (ontop jean_n_01_1 table_n_02_1)
    (ontop detergent_n_02_1 table_n_02_2)
    (ontop sock_n_01_1 table_n_02_1)
    (onfloor sock_n_01_2 floor_n_01_1)
    (nextto table_n_02_1 table_n_02_2)
    (nextto washer_n_03_1 table_n_02_2))
  (:goal (and
    (laid_on shirt_n_01_1 table_n_02_2)
    (laid_on shirt_n_01_2 table_n_02_2)
    (laid_on jean_n_01_1 table_n_02_2)
    (inside towel_n_01_1 washer_n_03_1)
    (inside towel_n_01_2 washer_n_03_1)
    (inside sock_n_01_1 basket_n_01_1)
    (inside sock_n_01_2 basket_n_01_1))))
