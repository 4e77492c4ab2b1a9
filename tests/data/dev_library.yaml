version: 1
name: library
description: >-
  Unseen vocabulary (one arm the task set names, a predicate that names the support first:
  Supports(desk, book), a drawer that "slides out" and is "pushed in"): a library desk: one arm shelves returned books, files index cards in the card catalogue's drawer,
  drops damaged books in the repair bin and switches the reading lamp on.
platform: single-arm
types:
  item: object
  book: item
  card: item
  fixture: object
  furniture: fixture
  cabinet: fixture
  bin: fixture
  lamp: fixture
  manipulator: object
objects:
  arm: {type: manipulator, description: the librarian robot arm}
  atlas: {type: book, description: a large atlas}
  novel: {type: book, description: a paperback novel}
  poems: {type: book, description: a book of poems}
  manual: {type: book, description: a damaged manual}
  card_a: {type: card, description: an index card}
  card_b: {type: card, description: another index card}
  desk: {type: furniture, description: the returns desk}
  shelf: {type: furniture, description: the bookshelf}
  catalogue: {type: cabinet, description: "the card catalogue: a cabinet with a drawer that slides out"}
  repair_bin: {type: bin, description: an open bin for books to repair}
  lamp: {type: lamp, description: the reading lamp}
predicates:
  Idle: {args: [manipulator], meaning: the arm's gripper holds nothing}
  Carries: {args: [manipulator, item], meaning: the arm holds the item in its gripper}
  Supports: {args: [furniture, item], meaning: the item lies on top of the furniture}
  FiledIn: {args: [item, cabinet], meaning: the item is inside the cabinet's drawer}
  Binned: {args: [item, bin], meaning: the item lies inside the bin}
  SlidOut: {args: [cabinet], meaning: the drawer is pulled out}
  SlidIn: {args: [cabinet], meaning: the drawer is pushed in}
  Glowing: {args: [lamp], meaning: the lamp is switched on}
  Dark: {args: [lamp], meaning: the lamp is switched off}
init:
  - Idle(arm)
  - Supports(desk, atlas)
  - Supports(desk, novel)
  - Supports(desk, poems)
  - Supports(desk, manual)
  - Supports(desk, card_a)
  - Supports(shelf, card_b)
  - SlidIn(catalogue)
  - Dark(lamp)
goals:
  shelve: ["Supports(shelf, atlas)", "Supports(shelf, novel)", "Supports(shelf, poems)"]
  repair: ["Binned(manual, repair_bin)"]
  index: ["FiledIn(card_a, catalogue)", "FiledIn(card_b, catalogue)", "SlidIn(catalogue)"]
  light: ["Glowing(lamp)"]
