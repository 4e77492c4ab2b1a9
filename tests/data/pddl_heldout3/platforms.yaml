# The third held-out round: written by a helper that had read neither src/ nor tests/ (household
# style: untyped predicates, dictionary-sense types, no hand predicate, the robot and the floor as
# objects, furniture on the floor, next-to between furniture, negative goals, a shut chest of the
# type of an open one, four things into one container, things onto the floor; 6-12 objects, two per
# platform, one dual-arm with one agent object). Committed apart from any change to the import or
# the reader; a sixth, bathroom_tidy, made the reader change and is development data (pddl_dev3).
office_filing: single-arm
classroom_supplies: dual-arm
workshop_bench: dual-arm
campsite_pack: mobile
hospital_ward: mobile
