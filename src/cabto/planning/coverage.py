"""Coverage: the share of the reachable states from which ticking a BT reaches its goal.

It is what reactivity buys: a BT that covers more states recovers from more disturbances without
replanning. The states reachable from the initial state (through the ground actions) are
enumerated breadth-first when there are at most ``enumerate_limit`` of them, else ``samples`` are
drawn by seeded random walks. Each state is ticked symbolically (:func:`cabto.bt.nodes.execute`);
a state in which no condition of the BT holds is uncovered without ticking (every action of a
planner's BT sits behind a condition, so such a tick fails at once).
"""

from __future__ import annotations

import random
from collections import deque
from typing import Any

from cabto.bt.nodes import Condition, Node, Status, execute, walk
from cabto.core import Atom
from cabto.planning.instantiate import GroundProblem


def reachable_states(problem: GroundProblem, *, enumerate_limit: int = 2000, samples: int = 300,
                     seed: int = 0, walk_length: int = 40) -> tuple[list[frozenset[Atom]], bool]:
    """(states, sampled): every reachable state when there are at most ``enumerate_limit``,
    else ``samples`` distinct ones found by random walks from the initial state."""
    init = frozenset(problem.task.init)
    seen = {init}
    queue = deque([init])
    while queue:
        s = queue.popleft()
        for a in problem.actions:
            if a.pre <= s:
                t = a.apply(s)
                if t not in seen:
                    if len(seen) >= enumerate_limit:
                        return _walks(problem, init, samples, seed, walk_length), True
                    seen.add(t)
                    queue.append(t)
    return sorted(seen, key=lambda s: sorted(s)), False


def _walks(problem: GroundProblem, init: frozenset[Atom], samples: int, seed: int,
           length: int) -> list[frozenset[Atom]]:
    rng = random.Random(seed)
    out: dict[frozenset[Atom], None] = {init: None}
    tries = 0
    while len(out) < samples and tries < 20 * samples:
        tries += 1
        s = init
        for _ in range(rng.randint(1, length)):
            options = [a for a in problem.actions if a.pre <= s]
            if not options:
                break
            s = rng.choice(options).apply(s)
        out.setdefault(s, None)
    return list(out)


def coverage(tree: Node | None, problem: GroundProblem, states: list[frozenset[Atom]] | None = None, *,
             sampled: bool = False, max_ticks: int = 2000, **options: Any) -> dict[str, Any]:
    """``{"states", "covered", "share", "sampled"}`` for ``tree`` on ``problem``'s goal."""
    if states is None:
        states, sampled = reachable_states(problem, **options)
    goal = problem.task.goal
    conditions = [n.atoms for n in walk(tree) if isinstance(n, Condition)] if tree is not None else []
    covered = 0
    for s in states:
        if tree is None or not any(c <= s for c in conditions):
            continue
        run = execute(tree, s, max_ticks=max_ticks)
        covered += run.status is Status.SUCCESS and goal <= run.state
    return {"states": len(states), "covered": covered,
            "share": round(covered / len(states), 4) if states else 0.0, "sampled": sampled}
