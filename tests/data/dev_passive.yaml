version: 1
name: dev_passive
description: >-
  A ship's mail room (dual-arm) whose meanings are passive or name the
  support first. Each claw reaches only its own bench; a parcel crosses by a
  hand-over between the claws, and parcels are locked in the starboard locker.
platform: dual-arm
types:
  claw: object
  port_arm: claw
  starboard_arm: claw
  parcel: object
  station: object
  bench: station
  locker: station
objects:
  port_claw: {type: port_arm, description: the robot claw on the port side}
  starboard_claw: {type: starboard_arm, description: the robot claw on the starboard side}
  port_bench: {type: bench, description: the sorting bench only the port claw reaches}
  starboard_bench: {type: bench, description: the sorting bench only the starboard claw reaches}
  mail_locker: {type: locker, description: a steel locker with a hinged door beside the starboard bench}
  parcel_a: {type: parcel, description: a brown paper parcel tied with string}
  parcel_b: {type: parcel, description: a small padded envelope}
  parcel_c: {type: parcel, description: a flat cardboard parcel on the starboard bench}
predicates:
  HeldBy: {args: [parcel, claw], meaning: the parcel is held by the claw}
  Unladen: {args: [claw], meaning: nothing is held by the claw}
  Supports: {args: [bench, parcel], meaning: the bench supports the parcel}
  Encloses: {args: [locker, parcel], meaning: the locker encloses the parcel}
  TendedBy: {args: [station, claw], meaning: the bench or locker is tended by the claw (the claw is stationed at it)}
  DoorSwungOpen: {args: [locker], meaning: the locker's door has been swung open}
  DoorShut: {args: [locker], meaning: the locker's door has been shut}
init:
  - Unladen(port_claw)
  - Unladen(starboard_claw)
  - TendedBy(port_bench, port_claw)
  - TendedBy(starboard_bench, starboard_claw)
  - TendedBy(mail_locker, starboard_claw)
  - Supports(port_bench, parcel_a)
  - Supports(port_bench, parcel_b)
  - Supports(starboard_bench, parcel_c)
  - DoorShut(mail_locker)
goals:
  cross_over: ["Supports(starboard_bench, parcel_a)"]
  hand_over: ["HeldBy(parcel_b, starboard_claw)"]
  lock_up: ["Encloses(mail_locker, parcel_c)", "DoorShut(mail_locker)"]
  swap_and_lock:
    - Encloses(mail_locker, parcel_a)
    - Supports(port_bench, parcel_c)
    - DoorShut(mail_locker)
    - Unladen(port_claw)
    - Unladen(starboard_claw)
