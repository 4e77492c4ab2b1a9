version: 1
name: dev_chess
description: >-
  A chess reset (single-arm). Ten white pieces stand on a spares ledge beside
  the chessboard and go back to their home squares, which start empty.
platform: single-arm
types:
  man: object
  base: object
  square: base
  ledge: base
  board: object
objects:
  rook_a: {type: man, description: "a small chess piece (the white queen's rook)"}
  knight_b: {type: man, description: "a small chess piece (the white queen's knight)"}
  bishop_c: {type: man, description: "a small chess piece (the white dark-squared bishop)"}
  queen: {type: man, description: "a small chess piece (the white queen)"}
  king: {type: man, description: "a small chess piece (the white king)"}
  bishop_f: {type: man, description: "a small chess piece (the white light-squared bishop)"}
  knight_g: {type: man, description: "a small chess piece (the white king's knight)"}
  rook_h: {type: man, description: "a small chess piece (the white king's rook)"}
  pawn_d: {type: man, description: "a small chess piece (the white d-pawn)"}
  pawn_e: {type: man, description: "a small chess piece (the white e-pawn)"}
  sq_a1: {type: square, description: square a1 on the chessboard}
  sq_b1: {type: square, description: square b1 on the chessboard}
  sq_c1: {type: square, description: square c1 on the chessboard}
  sq_d1: {type: square, description: square d1 on the chessboard}
  sq_e1: {type: square, description: square e1 on the chessboard}
  sq_f1: {type: square, description: square f1 on the chessboard}
  sq_g1: {type: square, description: square g1 on the chessboard}
  sq_h1: {type: square, description: square h1 on the chessboard}
  sq_d2: {type: square, description: square d2 on the chessboard}
  sq_e2: {type: square, description: square e2 on the chessboard}
  chessboard: {type: board, description: a wooden chessboard lying flat on the table in front of the robot}
  spares_ledge: {type: ledge, description: a narrow wooden ledge beside the chessboard where loose pieces wait}
predicates:
  FingersFree: {args: [], meaning: the robot has no piece between its fingers}
  Lifts: {args: [man], meaning: the robot has the piece raised between its fingers}
  StandsOn: {args: [man, base], meaning: the piece stands upright on the square or the ledge}
  Unoccupied: {args: [square], meaning: no piece stands on the square}
init:
  - FingersFree()
  - StandsOn(rook_a, spares_ledge)
  - StandsOn(knight_b, spares_ledge)
  - StandsOn(bishop_c, spares_ledge)
  - StandsOn(queen, spares_ledge)
  - StandsOn(king, spares_ledge)
  - StandsOn(bishop_f, spares_ledge)
  - StandsOn(knight_g, spares_ledge)
  - StandsOn(rook_h, spares_ledge)
  - StandsOn(pawn_d, spares_ledge)
  - StandsOn(pawn_e, spares_ledge)
  - Unoccupied(sq_a1)
  - Unoccupied(sq_b1)
  - Unoccupied(sq_c1)
  - Unoccupied(sq_d1)
  - Unoccupied(sq_e1)
  - Unoccupied(sq_f1)
  - Unoccupied(sq_g1)
  - Unoccupied(sq_h1)
  - Unoccupied(sq_d2)
  - Unoccupied(sq_e2)
goals:
  king_home: ["StandsOn(king, sq_e1)"]
  royals: ["StandsOn(queen, sq_d1)", "StandsOn(king, sq_e1)", "FingersFree()"]
  centre_pawns: ["StandsOn(pawn_d, sq_d2)", "StandsOn(pawn_e, sq_e2)"]
  full_reset:
    - StandsOn(rook_a, sq_a1)
    - StandsOn(knight_b, sq_b1)
    - StandsOn(bishop_c, sq_c1)
    - StandsOn(queen, sq_d1)
    - StandsOn(king, sq_e1)
    - StandsOn(bishop_f, sq_f1)
    - StandsOn(knight_g, sq_g1)
    - StandsOn(rook_h, sq_h1)
    - StandsOn(pawn_d, sq_d2)
    - StandsOn(pawn_e, sq_e2)
