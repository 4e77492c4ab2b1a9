(define (problem bathroom_tidy_0)
  (:domain bathroom_tidy)
  (:objects
    agent_n_01_1 - agent_n_01
    floor_n_01_1 - floor_n_01
    sink_n_01_1 - sink_n_01
    cabinet_n_01_1 - cabinet_n_01
    hamper_n_02_1 - hamper_n_02
    toothbrush_n_01_1 - toothbrush_n_01
    toothpaste_n_01_1 - toothpaste_n_01
    towel_n_01_1 - towel_n_01
    soap_n_01_1 - soap_n_01)
  (:init
    (on_ground agent_n_01_1 floor_n_01_1)
    (on_ground sink_n_01_1 floor_n_01_1)
    (on_ground cabinet_n_01_1 floor_n_01_1)
    (on_ground hamper_n_02_1 floor_n_01_1)
    (beside cabinet_n_01_1 sink_n_01_1)
    (beside sink_n_01_1 cabinet_n_01_1)
    (beside hamper_n_02_1 sink_n_01_1)
    (open cabinet_n_01_1)
    (atop toothbrush_n_01_1 sink_n_01_1)
    (atop toothpaste_n_01_1 sink_n_01_1)
    (atop soap_n_01_1 sink_n_01_1)
    (on_ground towel_n_01_1 floor_n_01_1))
  (:goal
    (and
      (within toothbrush_n_01_1 cabinet_n_01_1)
      (within toothpaste_n_01_1 cabinet_n_01_1)
      (within towel_n_01_1 hamper_n_02_1)
      (not (open cabinet_n_01_1))))
)
