# The platform each held-out problem was written for (the writer said which).
putting_away_dishes: single-arm
stocking_pantry: mobile
tidying_toys: single-arm
putting_away_laundry: mobile
