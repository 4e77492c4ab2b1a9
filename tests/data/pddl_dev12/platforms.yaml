# The platform each problem was written for (the writer said which). Written by a helper that had
# read neither src/ nor tests/data, 10-12 objects each, committed apart from any change to the
# import or the reader as the second held-out round (issue 38); development data since: the floor
# as the ground, peer chests, closed lids, the movable type and the learner's aimed probes were
# built to make three of them ground.
garage_tidy: mobile
nursery_cleanup: mobile
laundry_sort: dual-arm
pantry_restock: single-arm
