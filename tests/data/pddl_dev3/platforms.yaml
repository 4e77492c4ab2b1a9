# Written with the third held-out round (pddl_heldout3); its failure (no pick from the floor: a rule
# of next-to put constants into a pick's effects) made the reader change, so it is development data.
bathroom_tidy: single-arm
