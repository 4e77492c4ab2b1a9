"""BT Expansion guided by a classical plan: a sound, reactive BT at the scale of a classical planner.

Given a valid plan a1..an for a goal, goal regression along it gives conditions
c_n = goal, c_{k-1} = pre(a_k) ∪ (c_k \\ add(a_k)), with c_0 true in the initial state; each
(c_{k-1}, a_k) is a correct condition-action pair (from any state satisfying c_{k-1}, a_k runs and
c_k holds after it), so the chain of these pairs is a sound BT that reaches the goal from the
initial state (PPA-style backchaining: Colledanchise, Almeida and Ögren, "Towards Blended
Reactive Planning and Acting using Behavior Trees", ICRA 2019).

The regressed conditions then seed BT Expansion (Cai et al., AAAI 2021) as its first explored
conditions, in the plan's order from the goal, and the remaining budget expands around them
breadth-first: every new condition-action pair is again correct by BT Expansion's construction,
so the tree stays sound while it covers states off the plan's path. Ordering the expansion by a
path so that the conditions that matter come first is the idea of HBTP (Cai et al., "Efficient
Behavior Tree Planning with Commonsense Pruning and Heuristic", 2024); here the path is the
classical planner's.
"""

from __future__ import annotations

import time
from collections import deque
from typing import Literal
from collections.abc import Sequence

from cabto.core import Atom, GroundAction
from cabto.planning.bitsets import AtomIndex, SubsetIndex, adders_index, candidates
from cabto.planning.expansion import ExpansionResult, PlanningStatus, result_of
from cabto.planning.instantiate import GroundProblem


def regress(plan: Sequence[GroundAction], goal: frozenset[Atom]) -> list[frozenset[Atom]] | None:
    """The conditions c_0 .. c_n of goal regression along ``plan`` (c_n the goal), or ``None`` when
    an action deletes an atom the rest of the plan needs (the plan is not valid for the goal)."""
    conds = [frozenset(goal)]
    for a in reversed(plan):
        c = conds[-1]
        if (a.delete - a.add) & c:
            return None
        conds.append(a.pre | (c - a.add))
    conds.reverse()
    return conds


def valid_plan(plan: Sequence[GroundAction], init: frozenset[Atom], goal: frozenset[Atom]) -> bool:
    """Whether ``plan`` runs from ``init`` (every precondition holds in turn) and ends in ``goal``."""
    s = frozenset(init)
    for a in plan:
        if not a.pre <= s:
            return False
        s = a.apply(s)
    return goal <= s


def expand_along(problem: GroundProblem, plan: Sequence[GroundAction], *, max_expanded: int | None = None,
                 time_limit: float | None = None, output: Literal["chain", "full"] = "chain") -> ExpansionResult:
    """The BT of ``plan`` (a valid plan for ``problem.task``), grown by BT Expansion around its path
    within the budget. ``output="chain"`` is the plan's own backchaining BT; ``"full"`` adds every
    branch the budget explored."""
    t0 = time.perf_counter()
    task = problem.task
    conds = regress(plan, task.goal)
    if conds is None or not conds[0] <= task.init:
        raise ValueError("expand_along needs a plan that is valid for the task")
    actions = problem.actions
    index = {a: i for i, a in enumerate(actions)}
    if any(a not in index for a in plan):
        raise ValueError("expand_along needs a plan of the problem's own actions")
    plan_ix = [index[a] for a in plan]
    idx = AtomIndex(problem.atoms)
    mask = idx.mask
    n = len(plan)
    # Explored conditions: the path first, goal side first (index k holds c_{n-k}).
    masks = [mask(conds[n - k]) for k in range(n + 1)]
    parent = [(-1, -1)] + [(k - 1, plan_ix[n - k]) for k in range(1, n + 1)]
    flags = [False] * (n + 1)
    seen = SubsetIndex()
    for m in masks:
        seen.add(m)
    add = [mask(a.add) for a in actions]
    pre = [mask(a.pre) for a in actions]
    dele = [mask(a.delete) for a in actions]  # as BT Expansion: an action that deletes an atom of c is not used for c
    adders = adders_index(add)
    queue: deque[int] = deque(range(n + 1)) if output == "full" else deque()
    n_expanded = 0
    status = PlanningStatus.SOLVED
    while queue:
        if (max_expanded is not None and n_expanded >= max_expanded) or (
                time_limit is not None and time.perf_counter() - t0 > time_limit):
            break
        ci = queue.popleft()
        n_expanded += 1
        flags[ci] = True
        c = masks[ci]
        for ai in candidates(c, adders):
            if dele[ai] & c:
                continue
            cp = pre[ai] | (c & ~add[ai])
            if seen.has_subset_of(cp):
                continue
            masks.append(cp)
            seen.add(cp)
            parent.append((ci, ai))
            flags.append(False)
            queue.append(len(masks) - 1)
    return result_of(problem, lambda k: idx.unmask(masks[k]), len(masks), parent, flags, n, status, list(queue),
                     n_expanded, output, t0, 40, 10)
