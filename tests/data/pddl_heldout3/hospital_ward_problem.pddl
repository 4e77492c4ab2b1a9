(define (problem hospital_ward_0)
  (:domain hospital_ward)
  (:objects
    agent_n_01_1 - agent_n_01
    floor_n_01_1 - floor_n_01
    bed_n_01_1 - bed_n_01
    nightstand_n_01_1 - nightstand_n_01
    cart_n_01_1 - cart_n_01
    cabinet_n_01_1 - cabinet_n_01
    tray_n_01_1 - tray_n_01
    bandage_n_01_1 - bandage_n_01
    thermometer_n_01_1 - thermometer_n_01
    clipboard_n_01_1 - clipboard_n_01)
  (:init
    (on_ground agent_n_01_1 floor_n_01_1)
    (on_ground bed_n_01_1 floor_n_01_1)
    (on_ground nightstand_n_01_1 floor_n_01_1)
    (on_ground cart_n_01_1 floor_n_01_1)
    (on_ground cabinet_n_01_1 floor_n_01_1)
    (adjacent_to nightstand_n_01_1 bed_n_01_1)
    (adjacent_to bed_n_01_1 nightstand_n_01_1)
    (is_open cabinet_n_01_1)
    (placed_on tray_n_01_1 cart_n_01_1)
    (placed_on bandage_n_01_1 cart_n_01_1)
    (placed_on thermometer_n_01_1 nightstand_n_01_1)
    (placed_on clipboard_n_01_1 bed_n_01_1))
  (:goal
    (and
      (placed_on tray_n_01_1 nightstand_n_01_1)
      (stored_in bandage_n_01_1 cabinet_n_01_1)
      (stored_in thermometer_n_01_1 cabinet_n_01_1)
      (placed_on clipboard_n_01_1 cart_n_01_1)))
)
