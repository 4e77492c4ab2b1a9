version: 1
name: flytying
description: >-
  A fly-tying room with two robot arms, each at its own desk. Each arm reaches
  only its own desk, so a bobbin goes from one desk to the other only when the
  arms pass it from gripper to gripper.
platform: dual-arm
types:
  tackle: object
  appendage: tackle
  bobbin: tackle
  mooring: object
  escritoire: mooring
  dimple: mooring
objects:
  sinistral: {type: appendage, description: "the robot arm on the left"}
  dextral: {type: appendage, description: "the robot arm on the right"}
  sinistral_escritoire: {type: escritoire, description: "the fly-tying desk in front of the left arm, which only the left arm reaches"}
  dextral_escritoire: {type: escritoire, description: "the fly-tying desk in front of the right arm, which only the right arm reaches"}
  dextral_dimple: {type: dimple, description: "a marked spot on the right-hand fly-tying desk"}
  amber_bobbin: {type: bobbin, description: "a small bobbin of amber silk thread, 3 cm across and 4 cm tall"}
  ochre_bobbin: {type: bobbin, description: "a small bobbin of ochre wool thread, 3 cm across and 4 cm tall"}
  marabou: {type: bobbin, description: "a spool of white marabou feather, 4 cm across and 3 cm tall"}
predicates:
  Unhampered: {args: [appendage], meaning: "the arm has nothing in its gripper"}
  Wields: {args: [appendage, bobbin], meaning: "the arm is holding the spool in its gripper"}
  Stationed: {args: [tackle, mooring], meaning: "the spool stands on the desk or the marked spot (an arm stands at the desk it works at)"}
  Forsaken: {args: [dimple], meaning: "no spool is standing on the marked spot"}
init:
  - Unhampered(sinistral)
  - Unhampered(dextral)
  - Stationed(sinistral, sinistral_escritoire)
  - Stationed(dextral, dextral_escritoire)
  - Stationed(amber_bobbin, sinistral_escritoire)
  - Stationed(ochre_bobbin, sinistral_escritoire)
  - Stationed(marabou, dextral_escritoire)
  - Forsaken(dextral_dimple)
goals:
  easy: ["Stationed(amber_bobbin, dextral_escritoire)"]
  medium: ["Stationed(ochre_bobbin, dextral_dimple)", "Stationed(marabou, sinistral_escritoire)"]
  hard:
    - Stationed(amber_bobbin, dextral_dimple)
    - Wields(sinistral, marabou)
    - Unhampered(dextral)
