(define (problem shelve_books_0)
  (:domain igibson_books)
  (:objects book_n_02_1 book_n_02_2 book_n_02_3 book_n_02_4 - book_n_02
            shelf_n_01_1 - shelf_n_01 table_n_02_1 - table_n_02 floor_n_01_1 - floor_n_01 agent_n_01_1 - agent_n_01)
  (:init (ontop book_n_02_1 table_n_02_1) (ontop book_n_02_2 table_n_02_1) (ontop book_n_02_3 table_n_02_1)
         (ontop book_n_02_4 table_n_02_1) (onfloor agent_n_01_1 floor_n_01_1))
  (:goal (and (ontop book_n_02_1 shelf_n_01_1) (ontop book_n_02_2 shelf_n_01_1)))
)
