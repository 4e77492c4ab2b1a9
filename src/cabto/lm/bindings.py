"""Argument tuples for the learner's probes: all of them where there are few, else a spread sample."""

from __future__ import annotations

import itertools
import random
from collections.abc import Sequence

#: Bindings enumerated in full before sampling from them, as a multiple of the limit.
ENUMERATE = 4


def spread_bindings(pools: Sequence[Sequence[str]], limit: int, need: set[str], salt: str) -> list[tuple[str, ...]]:
    """Up to ``limit`` tuples of distinct objects, one of each pool, that include ``need``, sorted. All
    of them when there are no more; else a sample drawn with a generator seeded by ``salt`` (the same
    in every process), from all of them when there are few enough to list, else by drawing tuples."""
    def valid(combo: tuple[str, ...]) -> bool:
        return len(set(combo)) == len(combo) and need <= set(combo)

    total = 1
    for p in pools:
        total *= len(p)
    rng = random.Random(salt)
    if total <= ENUMERATE * max(limit, 1):
        every = [c for c in itertools.product(*pools) if valid(c)]
        return every if len(every) <= limit else sorted(rng.sample(every, limit))
    found: set[tuple[str, ...]] = set()
    for _ in range(20 * limit):
        combo: list[str | None] = [None] * len(pools)
        for x in sorted(need):  # each needed object in a place that takes it
            free = [i for i, p in enumerate(pools) if combo[i] is None and x in p]
            if free:
                combo[rng.choice(free)] = x
        drawn = tuple(c if c is not None else rng.choice(p) for c, p in zip(combo, pools))
        if valid(drawn):
            found.add(drawn)
            if len(found) >= limit:
                break
    if found:
        return sorted(found)
    out = []  # rare tuples the draws missed: the first ones in order, as before
    for c in itertools.product(*pools):
        if valid(c):
            out.append(c)
            if len(out) >= limit:
                break
    return out
