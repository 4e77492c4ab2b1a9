(define (problem p1) (:domain minigrip)
  (:objects r1 r2 - room b1 - ball)
  (:init (robot-at r1) (free) (at b1 r1))
  )
