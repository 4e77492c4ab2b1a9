# The platform each held-out problem was written for (the writer said which). Written by a helper
# that had read neither src/ nor tests/data, 10-12 objects each, committed apart from any change to
# the import or the reader (issue 38).
garage_tidy: mobile
nursery_cleanup: mobile
laundry_sort: dual-arm
pantry_restock: single-arm
