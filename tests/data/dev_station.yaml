version: 1
name: dev_station
description: >-
  A German hospital ward (dual-arm); names are German, meanings English. The
  left gripper works at the nurses' table, the right one at the bedside table,
  the medicine cabinet and the reading lamp; a tray crosses by a hand-over.
platform: dual-arm
types:
  Greifer: object
  linker_Greifer: Greifer
  rechter_Greifer: Greifer
  Platz: object
  Tisch: Platz
  Schrank: Platz
  Lampe: Platz
  Gegenstand: object
objects:
  Greifer_links: {type: linker_Greifer, description: the robot gripper on the left}
  Greifer_rechts: {type: rechter_Greifer, description: the robot gripper on the right}
  Stationstisch: {type: Tisch, description: the nurses' table in front of the left gripper}
  Nachttisch: {type: Tisch, description: the patient's bedside table in front of the right gripper}
  Medikamentenschrank: {type: Schrank, description: a wall-mounted medicine cabinet with a hinged door beside the bedside table}
  Leselampe: {type: Lampe, description: a reading lamp over the bed with a push button}
  Tablett: {type: Gegenstand, description: a light plastic serving tray}
  Becher: {type: Gegenstand, description: a plastic drinking cup with a lid}
  Pillendose: {type: Gegenstand, description: a small weekly pill box}
  Fieberthermometer: {type: Gegenstand, description: a digital fever thermometer}
predicates:
  Greifer_leer: {args: [Greifer], meaning: the gripper holds nothing}
  haelt_fest: {args: [Greifer, Gegenstand], meaning: the gripper has a firm hold of the item}
  arbeitet_an: {args: [Greifer, Platz], meaning: "the gripper works at the table, cabinet or lamp"}
  liegt_auf: {args: [Gegenstand, Tisch], meaning: the item lies on the table}
  liegt_im: {args: [Gegenstand, Schrank], meaning: the item is put away inside the cabinet}
  Schrank_offen: {args: [Schrank], meaning: the cabinet door is open}
  Schrank_zu: {args: [Schrank], meaning: the cabinet door is closed}
  Lampe_an: {args: [Lampe], meaning: the lamp is lit}
  Lampe_aus: {args: [Lampe], meaning: the lamp is off}
init:
  - Greifer_leer(Greifer_links)
  - Greifer_leer(Greifer_rechts)
  - arbeitet_an(Greifer_links, Stationstisch)
  - arbeitet_an(Greifer_rechts, Nachttisch)
  - arbeitet_an(Greifer_rechts, Medikamentenschrank)
  - arbeitet_an(Greifer_rechts, Leselampe)
  - liegt_auf(Tablett, Stationstisch)
  - liegt_auf(Becher, Stationstisch)
  - liegt_auf(Pillendose, Stationstisch)
  - liegt_auf(Fieberthermometer, Nachttisch)
  - Schrank_zu(Medikamentenschrank)
  - Lampe_aus(Leselampe)
goals:
  Tablett_bringen: ["liegt_auf(Tablett, Nachttisch)"]
  Thermometer_wegraeumen: ["liegt_im(Fieberthermometer, Medikamentenschrank)", "Schrank_zu(Medikamentenschrank)"]
  Licht_an: ["Lampe_an(Leselampe)"]
  Abendrunde:
    - liegt_auf(Becher, Nachttisch)
    - liegt_im(Pillendose, Medikamentenschrank)
    - Schrank_zu(Medikamentenschrank)
    - Lampe_an(Leselampe)
