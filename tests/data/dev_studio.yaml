version: 1
name: dev_studio
description: >-
  A glassblowing studio (mobile robot). The robot drives between a steel
  rolling table, a wooden side table, a small annealing oven and an extraction
  fan; finished glass goes into the oven to cool slowly.
platform: mobile
types:
  trinket: object
  furnishing: object
  apparatus: object
  annealer: apparatus
  blower: apparatus
objects:
  annealer_great: {type: annealer, description: "a small electric annealing oven for glass with a hinged front door and an on/off button"}
  blower_fume: {type: blower, description: "an extraction fan on the wall with an on/off button"}
  marver: {type: furnishing, description: "a steel-topped work table where hot glass is rolled"}
  credenza: {type: furnishing, description: "a wooden side table by the studio window"}
  bauble_cobalt: {type: trinket, description: "a small blue glass bauble 5 cm across"}
  paperweight: {type: trinket, description: "a round glass paperweight 6 cm across"}
  bead_amber: {type: trinket, description: "a tiny amber glass bead"}
predicates:
  Unencumbered: {args: [], meaning: "the robot's gripper holds nothing"}
  Clutching: {args: [trinket], meaning: "the robot grips the trinket"}
  Reposes: {args: [trinket, furnishing], meaning: "the trinket sits on the table"}
  Ensconced: {args: [trinket, annealer], meaning: "the trinket has been placed inside the oven"}
  Yawning: {args: [annealer], meaning: "the oven's hinged door has been swung open"}
  Shuttered: {args: [annealer], meaning: "the oven's door is shut"}
  Kindled: {args: [apparatus], meaning: "the device is switched on"}
  Doused: {args: [apparatus], meaning: "the device is not switched on"}
init:
  - Unencumbered()
  - Reposes(bauble_cobalt, marver)
  - Reposes(paperweight, marver)
  - Reposes(bead_amber, credenza)
  - Shuttered(annealer_great)
  - Doused(annealer_great)
  - Doused(blower_fume)
goals:
  fan_on: ["Kindled(blower_fume)"]
  anneal_bauble: ["Ensconced(bauble_cobalt, annealer_great)", "Kindled(annealer_great)"]
  full_firing:
    - Ensconced(paperweight, annealer_great)
    - Shuttered(annealer_great)
    - Kindled(annealer_great)
    - Reposes(bauble_cobalt, credenza)
