"""The default planner, ``auto``: BT Expansion's guarantees at the scale of a classical planner.

1. BT Expansion with a small budget. Most goals of real task sets finish here, and then ``auto``
   returns exactly BT Expansion's BT (the paper's task sets keep their BTs byte for byte).
2. A proof of unsolvability, when there is one cheaply: the goal is not reachable even when
   deletes are ignored (the instantiation's fixpoint).
3. Fast Downward (through unified-planning) on the rest, with the remaining time. A plan is
   checked step by step, then regressed into a sound backchaining BT and grown by BT Expansion
   around its path (:mod:`cabto.planning.guided`). A proof of unsolvability from Fast Downward
   is unsolvable; anything else that stops it is ``limit reached``, never unsolvable.

The verdicts are therefore *sound* (every condition-action pair of a returned BT is correct) and
*complete* (unsolvable only with a proof: BT Expansion exhausted, delete-relaxed
unreachability, or Fast Downward's). A goal that hits a limit keeps the planning context of the
BT Expansion attempt (unsupported atoms, sketch), so feedback stays as useful.
"""

from __future__ import annotations

import time
from typing import Literal

from cabto.core import Domain, Task
from cabto.planning.expansion import ExpansionResult, PlanningStatus, bt_expansion
from cabto.planning.guided import expand_along, valid_plan
from cabto.planning.instantiate import GroundProblem, instantiate

#: The first attempt's budget: plain BT Expansion up to this many expansions. A count, not a time,
#: so that the route taken (and the BT) does not depend on the machine's speed: about 0.5 s here.
QUICK_EXPANSIONS = 5_000
#: ... and at most this much work (pruning tests, see ``bt_expansion``'s ``max_work``; about 0.2 s
#: here), also a count: an expansion's cost grows with the problem (its candidates, and the scan of
#: the conditions they make), so a problem of hundreds of actions hands over to the classical
#: planner sooner (Cover with 12 items, 444 actions: 100 expansions already made 2,390 conditions
#: and took 1.4 s). The paper's goals need at most 1.1 million (Blocks hard), measured.
QUICK_WORK = 5_000_000
#: Around a classical plan, BT Expansion expands (with ``output="full"``) each condition of the path
#: and then as many more as the path has, at most this many and within the time left: every
#: condition on the path gets its alternatives, and the tree stays a size a BT runtime can tick.
GUIDED_EXPANSIONS = 1_000


class AutoResult(ExpansionResult):
    """An :class:`ExpansionResult` that also says which route found it (``method``, ``note``)."""

    def __init__(self, base: ExpansionResult, method: str, note: str = "",
                 status: PlanningStatus | None = None):
        if status is None or status is base.status:
            super().__init__(base.status, base.tree, base.expanded, lambda: base.context)
        else:  # a verdict the first attempt could not reach (a proof found afterwards)
            super().__init__(status, None, base.expanded,
                             lambda: base.context.model_copy(update={"status": status}))
        self.method = method
        self.note = note


def plan_auto(domain: Domain, task: Task, *, time_limit: float | None = 60.0, max_expanded: int | None = None,
              output: Literal["chain", "full"] = "chain", distinct: bool = False,
              problem: GroundProblem | None = None, engine: str = "fast-downward") -> AutoResult:
    """Plan a BT for ``task`` over ``domain`` (see the module's doc). ``max_expanded`` bounds the
    BT Expansion attempt; ``time_limit`` the whole call."""
    t0 = time.perf_counter()
    problem = problem or instantiate(domain, task, distinct=distinct)
    quick_n = QUICK_EXPANSIONS if max_expanded is None else min(max_expanded, QUICK_EXPANSIONS)
    first = bt_expansion(problem, max_expanded=quick_n, time_limit=time_limit, output=output, max_work=QUICK_WORK)
    if first.status is not PlanningStatus.LIMIT:
        return AutoResult(first, "bt-expansion")
    if not task.goal <= problem.reachable:
        missing = ", ".join(map(str, sorted(task.goal - problem.reachable)))
        return AutoResult(first, "relaxed-reachability", f"not reachable even ignoring deletes: {missing}",
                          PlanningStatus.UNSOLVABLE)
    left = None if time_limit is None else max(0.0, time_limit - (time.perf_counter() - t0))
    if left is not None and left < 0.05:
        return AutoResult(first, "bt-expansion", "the time limit was spent on BT Expansion")
    from cabto.errors import CabtoError
    from cabto.planning.compile import solve_classical

    try:
        found = solve_classical(domain, task, engine, timeout=left)
    except CabtoError as e:  # the engine could not run on this problem: the attempt's verdict stands
        return AutoResult(first, f"bt-expansion+{engine}", f"{engine} failed: {e.message}")
    if found.solved and not set(found.plan) <= set(problem.actions):
        # The plan uses an action this problem leaves out (one given up on, or one binding two
        # parameters to one object where the models are distinct): not a plan for this problem.
        return AutoResult(first, f"bt-expansion+{engine}", f"{engine}'s plan uses actions outside the problem")
    if found.solved and valid_plan(found.plan, task.init, task.goal):
        left = None if time_limit is None else max(0.0, time_limit - (time.perf_counter() - t0))
        budget = min(GUIDED_EXPANSIONS, 2 * (len(found.plan) + 1))
        tree = expand_along(problem, found.plan, max_expanded=budget, time_limit=left, output=output)
        return AutoResult(tree, f"{engine}+bt-expansion", f"a {len(found.plan)}-step plan of {engine}, regressed")
    if found.status == "unsolvable_proven":
        return AutoResult(first, engine, f"{engine} proved it unsolvable", PlanningStatus.UNSOLVABLE)
    return AutoResult(first, f"bt-expansion+{engine}", f"{engine}: {found.status}")
