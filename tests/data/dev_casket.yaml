version: 1
name: dev_casket
description: >-
  A jeweller's bench (single-arm). Three rings lie on the bench; a walnut
  casket with a hinged lid stands on it, and a velvet pad displays one piece.
  Rings are put into the casket, which must be opened first and shut after.
platform: single-arm
types:
  piece: object
  jewel: piece
  casket_box: piece
  rest: object
  bench_top: rest
  pad: rest
objects:
  signet: {type: jewel, description: a heavy gold signet ring}
  opal: {type: jewel, description: a silver ring set with an opal}
  garnet: {type: jewel, description: a thin ring with a dark red garnet}
  casket: {type: casket_box, description: a small walnut casket with a hinged lid}
  bench: {type: bench_top, description: the jeweller's leather-topped bench in front of the robot}
  velvet_pad: {type: pad, description: a square of black velvet on the bench for showing one ring}
predicates:
  HandBare: {args: [], meaning: the robot's fingers are not holding anything}
  Pinches: {args: [piece], meaning: the robot's fingers pinch the piece}
  LiesOn: {args: [piece, rest], meaning: the piece lies on the bench or on the velvet pad}
  Nestled: {args: [jewel, casket_box], meaning: the ring is nestled inside the casket}
  PadBare: {args: [pad], meaning: nothing lies on the velvet pad}
  lid_raised: {args: [casket_box], meaning: casket open}
  lid_lowered: {args: [casket_box], meaning: casket closed}
init:
  - HandBare()
  - LiesOn(signet, bench)
  - LiesOn(opal, bench)
  - LiesOn(garnet, bench)
  - LiesOn(casket, bench)
  - PadBare(velvet_pad)
  - lid_lowered(casket)
goals:
  display: ["LiesOn(opal, velvet_pad)"]
  stow_signet: ["Nestled(signet, casket)"]
  lock_away: ["Nestled(signet, casket)", "Nestled(garnet, casket)", "lid_lowered(casket)"]
  open_show: ["lid_raised(casket)", "LiesOn(garnet, velvet_pad)", "HandBare()"]
