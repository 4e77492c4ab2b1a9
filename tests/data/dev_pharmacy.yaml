version: 1
name: pharmacy
description: >-
  Unseen vocabulary (Clutches, Unoccupied, Stocked, Chilled, Ajar, Sealed; a picker typed as such): a
  pharmacy back room: one arm restocks twelve medicine packs from the counter onto two shelves and
  four into a cooler with a door (a twelve-atom goal among them).
platform: single-arm
types:
  medicine: object
  furniture: object
  cooler: object
  picker: object
objects:
  picker: {type: picker, description: the restocking arm}
  counter: {type: furniture, description: the delivery counter}
  shelf_a: {type: furniture, description: the left shelf}
  shelf_b: {type: furniture, description: the right shelf}
  cooler: {type: cooler, description: a medicine cooler with a door}
  pack_1: {type: medicine, description: a pack of aspirin}
  pack_2: {type: medicine, description: a pack of ibuprofen}
  pack_3: {type: medicine, description: a pack of antacid}
  pack_4: {type: medicine, description: a pack of vitamins}
  pack_5: {type: medicine, description: a pack of cough drops}
  pack_6: {type: medicine, description: a pack of plasters}
  pack_7: {type: medicine, description: a box of insulin}
  pack_8: {type: medicine, description: a box of vaccine}
  pack_9: {type: medicine, description: a pack of lozenges}
  pack_10: {type: medicine, description: a pack of antihistamine}
  pack_11: {type: medicine, description: a pack of eye drops}
  pack_12: {type: medicine, description: a pack of zinc}
predicates:
  Unoccupied: {args: [picker], meaning: the picker holds nothing}
  Clutches: {args: [picker, medicine], meaning: the picker holds the medicine pack}
  Stocked: {args: [medicine, furniture], meaning: the medicine pack lies on the furniture}
  Chilled: {args: [medicine, cooler], meaning: the medicine pack is inside the cooler}
  Ajar: {args: [cooler], meaning: the cooler door is open}
  Sealed: {args: [cooler], meaning: the cooler door is closed}
init:
  - Unoccupied(picker)
  - Sealed(cooler)
  - Stocked(pack_1, counter)
  - Stocked(pack_2, counter)
  - Stocked(pack_3, counter)
  - Stocked(pack_4, counter)
  - Stocked(pack_5, counter)
  - Stocked(pack_6, counter)
  - Stocked(pack_7, counter)
  - Stocked(pack_8, counter)
  - Stocked(pack_9, counter)
  - Stocked(pack_10, counter)
  - Stocked(pack_11, counter)
  - Stocked(pack_12, counter)
goals:
  cold: ["Chilled(pack_7, cooler)", "Chilled(pack_8, cooler)", "Chilled(pack_9, cooler)", "Chilled(pack_12, cooler)",
         "Sealed(cooler)"]
  left: ["Stocked(pack_1, shelf_a)", "Stocked(pack_2, shelf_a)", "Stocked(pack_3, shelf_a)"]
  right: ["Stocked(pack_4, shelf_b)", "Stocked(pack_5, shelf_b)", "Stocked(pack_6, shelf_b)"]
  restock: ["Chilled(pack_7, cooler)", "Chilled(pack_8, cooler)", "Chilled(pack_9, cooler)", "Chilled(pack_12, cooler)",
            "Sealed(cooler)", "Stocked(pack_1, shelf_a)", "Stocked(pack_2, shelf_a)", "Stocked(pack_3, shelf_a)",
            "Stocked(pack_10, shelf_a)", "Stocked(pack_4, shelf_b)", "Stocked(pack_5, shelf_b)", "Stocked(pack_6, shelf_b)"]
