version: 1
name: dev_tea
description: >-
  A tea ceremony (dual-arm). The right arm pours hot water from the iron
  kettle into the tea bowl on its low table; the tea caddy and the whisk are
  handed from the left arm to the right one.
platform: dual-arm
types:
  ude: object
  hidari: ude
  migi: ude
  dogu: object
  utsuwa: dogu
  zen: object
objects:
  hidari_ude: {type: hidari, description: the robot arm kneeling on the left of the host's mat}
  migi_ude: {type: migi, description: the robot arm kneeling on the right of the host's mat}
  hidari_zen: {type: zen, description: the low lacquered table in front of the left arm}
  migi_zen: {type: zen, description: the low lacquered table in front of the right arm}
  tetsubin: {type: utsuwa, description: a cast-iron kettle full of hot water with a spout and a bail handle}
  chawan: {type: utsuwa, description: a wide glazed tea bowl that is still dry}
  natsume: {type: dogu, description: a round black-lacquer caddy of powdered green tea}
  chasen: {type: dogu, description: a bamboo tea whisk with fine curled tines}
predicates:
  Grips: {args: [ude, dogu], meaning: the arm grips the utensil}
  ArmFree: {args: [ude], meaning: the arm's hand carries nothing}
  RestsOn: {args: [object, zen], meaning: the thing rests on the low table (an arm kneels at the table it reaches)}
  Brimming: {args: [utsuwa], meaning: the vessel is full to the brim with hot water}
  HalfWater: {args: [utsuwa], meaning: the vessel holds hot water about halfway up}
  Dry: {args: [utsuwa], meaning: the vessel holds no water}
init:
  - ArmFree(hidari_ude)
  - ArmFree(migi_ude)
  - RestsOn(hidari_ude, hidari_zen)
  - RestsOn(migi_ude, migi_zen)
  - RestsOn(tetsubin, migi_zen)
  - RestsOn(chawan, migi_zen)
  - RestsOn(natsume, hidari_zen)
  - RestsOn(chasen, hidari_zen)
  - Brimming(tetsubin)
  - Dry(chawan)
goals:
  pour_water: ["HalfWater(chawan)"]
  pass_caddy: ["Grips(migi_ude, natsume)"]
  caddy_across: ["RestsOn(natsume, migi_zen)", "ArmFree(hidari_ude)"]
  prepare:
    - HalfWater(chawan)
    - RestsOn(natsume, migi_zen)
    - RestsOn(chasen, migi_zen)
    - ArmFree(hidari_ude)
    - ArmFree(migi_ude)
