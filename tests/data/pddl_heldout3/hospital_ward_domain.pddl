(define (domain hospital_ward)
  (:requirements :strips :typing)
  (:types
    agent_n_01 floor_n_01 bed_n_01 nightstand_n_01 cart_n_01 cabinet_n_01
    tray_n_01 bandage_n_01 thermometer_n_01 clipboard_n_01 - object)
  (:predicates
    (placed_on ?o1 ?o2)
    (stored_in ?o1 ?o2)
    (adjacent_to ?o1 ?o2)
    (on_ground ?o1 ?o2)
    (is_open ?o1))
)
