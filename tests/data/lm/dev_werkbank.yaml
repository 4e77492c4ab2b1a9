version: 1
name: werkbank
description: >-
  Drei Würfel stehen auf der Werkbank; jedes Ziel verlangt, dass Würfel auf
  markierte Felder gestellt werden.
platform: single-arm
types:
  ort: object
  feld: ort
  bank: ort
  wuerfel: object
objects:
  rot: {type: wuerfel, description: ein kleiner roter Würfel}
  gruen: {type: wuerfel, description: ein kleiner grüner Würfel}
  blau: {type: wuerfel, description: ein kleiner blauer Würfel}
  feld_1: {type: feld, description: ein markiertes Feld auf der Werkbank}
  feld_2: {type: feld, description: ein markiertes Feld auf der Werkbank}
  feld_3: {type: feld, description: ein markiertes Feld auf der Werkbank}
  werkbank: {type: bank, description: die Werkbank vor dem Roboter}
predicates:
  Greifer_leer: {args: [], meaning: der Greifer hält nichts}
  Greift: {args: [wuerfel], meaning: der Greifer hält den Würfel}
  Frei: {args: [feld], meaning: auf dem Feld steht nichts}
  Steht_auf: {args: [wuerfel, ort], meaning: der Würfel steht auf dem Feld oder der Werkbank}
init:
  - Greifer_leer()
  - Frei(feld_1)
  - Frei(feld_2)
  - Frei(feld_3)
  - Steht_auf(rot, werkbank)
  - Steht_auf(gruen, werkbank)
  - Steht_auf(blau, werkbank)
goals:
  leicht: ["Steht_auf(rot, feld_1)"]
  mittel: ["Steht_auf(gruen, feld_2)", "Steht_auf(blau, feld_3)"]
  schwer: ["Steht_auf(gruen, feld_1)", "Steht_auf(rot, feld_3)", "Steht_auf(blau, feld_2)"]
