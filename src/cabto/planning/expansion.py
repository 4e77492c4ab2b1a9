"""BT Expansion (Cai et al., AAAI 2021): a sound and complete BT planner.

Starting from the goal condition, each unexpanded condition c (breadth-first,
in a deterministic order) is expanded by every action a that adds an atom of c
and deletes none: c' = pre(a) ∪ (c \\ add(a)), unless an explored condition is
a subset of c' (pruning). In the tree, c becomes Fallback(c, Sequence(c', a), ...).
The search stops as soon as the initial state satisfies a condition (solved),
or when nothing is left to expand (unsolvable: the completeness proof).

Conditions and states are bitsets (Python ints) over the grounded atoms, so
the subset tests of the hot loop are two integer operations; a search starts on
the actions' own frozensets and converts to bitsets only once it has explored
more than a few dozen conditions (most searches never do). With
``cost_aware=True`` the cheapest condition (by summed action cost from the
goal) is expanded first, in the spirit of the authors' OBTEA.
"""

from __future__ import annotations

import heapq
import time
from collections import deque
from collections.abc import Callable, Iterable, Sequence as Seq
from itertools import compress
from operator import attrgetter
from enum import Enum
from functools import partial
from typing import Literal

from pydantic import BaseModel, Field

from cabto.bt.nodes import Action, Condition, Fallback, Node, Sequence
from cabto.core import Atom, GroundAction
from cabto.errors import ModelError
from cabto.planning.bitsets import AtomIndex, SubsetIndex, actions_by_atom, h2_compatible, set_bits
from cabto.planning.instantiate import GroundProblem


_FEW_ACTIONS = 48  # up to this many ground actions, candidates come from scanning every add mask
# Searches start on frozensets and hand over to the bitsets past this many explored conditions
# (measured, benchmarks/bench_expansion.py: on small searches converting every action to bitsets
# was most of the time; past that, the bitsets win). The hand-over keeps the search's state, so
# nothing is searched twice.
_SET_CONDITIONS = 64
# Up to this many actions, the part of a search done on frozensets is not counted towards
# ``max_work`` (such problems always started on sets, uncounted; before the hand-over, one that
# outgrew them was searched again on bitsets from the start, counted in full).
_SET_ACTIONS = 24
_ADD = attrgetter("add")
_DEL = attrgetter("delete")
_NEG_PRE = attrgetter("neg_pre")
MUTEX_AFTER = 200  # expansions before h² mutexes are computed (tiny problems never need them)
TRIE_WORK = 2048  # a trie query costs about a scan of this many sets (SubsetIndex.SCAN, measured)


class PlanningStatus(str, Enum):
    SOLVED = "solved"
    UNSOLVABLE = "unsolvable"
    LIMIT = "limit reached"


# _search_sets's two answers: the search finished, or stopped for the bitsets to go on (its docstring)
_SetsFinished = tuple[PlanningStatus, list[frozenset[Atom]], list[tuple[int, int]], int, int, range, int]
_Resume = tuple[list[frozenset[Atom]], list[tuple[int, int]], int, int]  # (conds, parent, n_expanded, work)
_SetsStopped = tuple[None, list[frozenset[Atom]], list[tuple[int, int]], int, int]


class PlanningContext(BaseModel):
    """What BT planning found out about one goal: the paper's planning context (Eq. 3).

    ``unsupported`` are the atoms in the goal or in expanded conditions that no
    action adds and the initial state does not hold: the gaps that a model
    proposer must fill.
    """

    goal: list[str]
    status: PlanningStatus
    expanded: int = Field(description="conditions expanded")
    explored: int = Field(description="conditions in the tree")
    sketch: str = Field(description="the BT explored so far, as a bounded ASCII tree")
    frontier: list[list[str]] = Field(description="unexpanded conditions (bounded)")
    frontier_size: int
    unsupported: list[str]
    time_s: float

    def to_text(self) -> str:
        """Compact text for LM prompts."""
        lines = [
            f"goal: {' & '.join(self.goal)}",
            f"status: {self.status.value}; expanded {self.expanded} conditions, {self.explored} in the tree",
        ]
        if self.unsupported:
            lines.append("unsupported atoms (no action adds them, the initial state lacks them): "
                         + ", ".join(self.unsupported))
        if self.frontier:
            lines.append(f"unexpanded conditions ({self.frontier_size}):")
            lines += [f"  {' & '.join(c) or 'True'}" for c in self.frontier]
        lines.append("BT sketch:")
        lines += ["  " + s for s in self.sketch.splitlines()]
        return "\n".join(lines)


class ExpansionResult:
    """The outcome of BT Expansion; the planning context is built on first use."""

    __slots__ = ("status", "tree", "expanded", "_make_context", "_context")

    def __init__(self, status: PlanningStatus, tree: Node | None, expanded: int,
                 make_context: Callable[[], PlanningContext]):
        self.status = status
        self.tree = tree
        self.expanded = expanded
        self._make_context = make_context
        self._context: PlanningContext | None = None

    @property
    def solved(self) -> bool:
        return self.status is PlanningStatus.SOLVED

    @property
    def context(self) -> PlanningContext:
        if self._context is None:
            self._context = self._make_context()
        return self._context


def bt_expansion(
    problem: GroundProblem,
    *,
    max_expanded: int | None = None,
    time_limit: float | None = None,
    output: Literal["chain", "full"] = "chain",
    cost_aware: bool = False,
    sketch_lines: int = 40,
    frontier_items: int = 10,
    mutex_after: int | None = MUTEX_AFTER,
    engine: Literal["auto", "bits", "sets"] = "auto",
    max_work: int | None = None,
) -> ExpansionResult:
    """Plan a BT for ``problem.task`` with BT Expansion.

    ``output="chain"`` returns only the branch that the initial state needs
    (the authors' default); ``"full"`` returns the whole expanded tree.
    ``mutex_after``: after this many expansions, conditions holding an h² mutex
    pair are pruned (``None``: never). Beyond the authors' algorithm, and
    sound: every condition on the regression of a valid plan holds in a
    reachable state, so it has no mutex pair. It takes BT Expansion from
    "limit reached" to solved on IPC blocks-5/6, depot and logistics.

    ``engine``: conditions as bitsets (``"bits"``: subset tests are integer operations, the hot loop
    of large problems) or as the frozensets the actions already hold (``"sets"``: no conversion, which
    is most of the time on tiny problems). ``"auto"`` (unless ``cost_aware``) starts on sets, whatever
    the number of actions, and hands the search over to the bitsets, which go on from where it stopped,
    once it explores more than ``_SET_CONDITIONS`` conditions or reaches ``mutex_after`` expansions.
    All three give the same result (under ``max_work``, up to the uncounted start described below).

    ``max_work``: a deterministic bound on the search's cost, in pruning tests (each new condition
    costs as many as there are explored conditions to scan, or ``TRIE_WORK`` once they are in the
    trie); past it, ``limit reached``. On problems of at most ``_SET_ACTIONS`` actions the start of the
    search, on sets, stays far below any useful bound (at most ``_SET_CONDITIONS``² tests per action)
    and is not counted; nor is any of ``engine="sets"``.
    """
    t0 = time.perf_counter()
    actions = problem.actions
    if any(map(_NEG_PRE, actions)):  # a loop in C: this check was a tenth of a tiny search
        a = next(a for a in actions if a.neg_pre)
        raise ModelError(f"action {a.name}: BT Expansion plans with positive preconditions only; "
                             "use a classical planner (--planner fast-downward) for negative preconditions")
    resume: _Resume | None = None
    if engine == "sets" or (engine == "auto" and not cost_aware):
        whole = engine == "sets"
        # The work of the search on sets counts towards ``max_work`` exactly as the bitset search would
        # count it, except on the tiny problems (at most ``_SET_ACTIONS`` actions) that the sets always
        # searched uncounted.
        found = _search_sets(problem, max_expanded, time_limit, t0, None if whole else mutex_after, whole,
                             None if whole or len(actions) <= _SET_ACTIONS else max_work)
        if found[0] is not None:
            status, conds, parent, flags, solved_at, pending, n_expanded = found
            return result_of(problem, conds.__getitem__, len(conds), parent, flags, solved_at, status, pending,
                           n_expanded, output, t0, sketch_lines, frontier_items)
        resume = found[1:]
    return _search_bits(problem, max_expanded, time_limit, output, cost_aware, sketch_lines, frontier_items,
                        mutex_after, t0, max_work, resume)


def _search_bits(problem: GroundProblem, max_expanded: int | None, time_limit: float | None, output: str,
                 cost_aware: bool, sketch_lines: int, frontier_items: int, mutex_after: int | None,
                 t0: float, max_work: int | None = None, resume: _Resume | None = None) -> ExpansionResult:
    """BT Expansion over bitsets (see :func:`bt_expansion`). A function of its own: its nested
    helpers make cells that every call would otherwise create, the tiny searches on sets included.

    ``resume``: ``(conds, parent, n_expanded, work)``, where :func:`_search_sets` stopped (not with
    ``cost_aware``); the search goes on from there as if it had run on bitsets from the start."""
    actions = problem.actions
    idx = AtomIndex(problem.atoms)
    mask = idx.mask
    n_act = len(actions)
    # Few actions: candidates by scanning the add masks. Many: by the tables below, and the add masks
    # too only for the actions the search meets, as the preconditions and deletes always are (on small
    # problems building masks the search never reads was most of the time).
    by_atom = n_act > _FEW_ACTIONS
    add: list[int | None] = [None] * n_act if by_atom else [mask(a.add) for a in actions]
    pre: list[int | None] = [None] * n_act
    dele: list[int | None] = [None] * n_act

    def add_of(i: int) -> int:
        m = add[i]
        if m is None:
            m = add[i] = mask(actions[i].add)
        return m

    def pre_of(i: int) -> int:
        m = pre[i]
        if m is None:
            m = pre[i] = mask(actions[i].pre)
        return m

    def dele_of(i: int) -> int:
        m = dele[i]
        if m is None:
            m = dele[i] = mask(actions[i].delete)
        return m

    # Many: for each atom, the actions that add it and those that delete it, as bitsets over the
    # actions, so that a condition's candidates are (adders of its atoms) & ~(deleters of its atoms):
    # a few big-int operations per atom of the condition, and only the real candidates are visited
    # (measured on the published random problems, 50 literals, 510 actions: the adders of a
    # condition's atoms were a median of 509 actions, of which a median of 1 deletes none of it).
    if by_atom:
        adders_of = actions_by_atom(list(map(_ADD, actions)), idx.bit, len(idx.atoms))
        deleters_of = actions_by_atom(list(map(_DEL, actions)), idx.bit, len(idx.atoms))

    s0 = idx.mask(problem.task.init)
    goal = idx.mask(problem.task.goal)

    # Conditions that hold a mutex pair (h²) can never be met by a reachable state: pruning them is
    # sound and keeps completeness. Computed only once the search is big enough to repay it.
    compat: list[int] | None = None
    masks = [goal]                     # explored conditions, in creation order
    trie: SubsetIndex | None = None   # built once scanning ``masks`` gets slower than a trie
    parent: list[tuple[int, int]] = [(-1, -1)]  # (parent condition, action) for each
    cost = [0.0]
    expanded_flags = [False]
    solved_at = 0 if goal & s0 == goal else -1
    if cost_aware:
        heap: list[tuple[float, int]] = [(0.0, 0)]
    else:
        queue: deque[int] = deque([0])
    n_expanded = 0
    work = 0
    if resume is not None:  # breadth-first so far: the first n_expanded conditions are expanded
        conds, parent, n_expanded, work = resume
        masks = list(map(mask, conds))
        cost = [0.0] * len(masks)  # read only by cost_aware, which never resumes
        expanded_flags = [True] * n_expanded + [False] * (len(masks) - n_expanded)
        queue = deque(range(n_expanded, len(masks)))
        if len(masks) >= SubsetIndex.SCAN:
            trie = SubsetIndex()
            for x in masks:
                trie.add(x)
    status = PlanningStatus.SOLVED if solved_at >= 0 else PlanningStatus.UNSOLVABLE

    while solved_at < 0:
        if cost_aware:
            if not heap:
                break
            _, ci = heapq.heappop(heap)
        else:
            if not queue:
                break
            ci = queue.popleft()
        if (max_expanded is not None and n_expanded >= max_expanded) or (
            max_work is not None and work > max_work) or (
            time_limit is not None and time.perf_counter() - t0 > time_limit
        ):
            status = PlanningStatus.LIMIT
            # put it back so the context shows it as unexpanded
            if cost_aware:
                heapq.heappush(heap, (cost[ci], ci))
            else:
                queue.appendleft(ci)
            break
        n_expanded += 1
        if mutex_after is not None and n_expanded == max(1, mutex_after):
            compat = h2_compatible(len(idx.atoms), [pre_of(i) for i in range(len(actions))],
                                   [add_of(i) for i in range(len(actions))],
                                   [dele_of(i) for i in range(len(actions))], s0)
        expanded_flags[ci] = True
        c = masks[ci]
        cands: Iterable[int]
        if by_atom:
            adding = deleting = 0
            m = c
            while m:
                low = m & -m
                i = low.bit_length() - 1
                adding |= adders_of[i]
                deleting |= deleters_of[i]
                m ^= low
            cands = set_bits(adding & ~deleting)  # ascending: index order, as the scan below
        else:
            # (without by_atom, add holds every action's mask: built above)
            cands = [ai for ai in range(n_act) if add[ai] & c]  # type: ignore[operator]
        for ai in cands:
            if not by_atom:  # (the tables leave out the actions that delete an atom of c)
                d = dele[ai]
                if d is None:
                    d = dele_of(ai)
                if d & c:
                    continue
            p = pre[ai]
            if p is None:
                p = pre_of(ai)
            a_m = add[ai]
            if a_m is None:
                a_m = add_of(ai)
            cp = p | (c & ~a_m)
            if compat is not None:
                m = cp
                mutex = False
                while m:
                    low = m & -m
                    if compat[low.bit_length() - 1] & cp != cp:
                        mutex = True
                        break
                    m ^= low
                if mutex:
                    continue
            if trie is None:
                work += len(masks)
                pruned = False
                for x in masks:  # inline: the common, small case
                    if x & cp == x:
                        pruned = True
                        break
                if pruned:
                    continue
            else:
                work += TRIE_WORK
                if trie.has_subset_of(cp):
                    continue
            masks.append(cp)
            if trie is not None:
                trie.add(cp)
            elif len(masks) >= SubsetIndex.SCAN:
                trie = SubsetIndex()
                for x in masks:
                    trie.add(x)
            parent.append((ci, ai))
            cost.append(cost[ci] + actions[ai].cost)
            expanded_flags.append(False)
            k = len(masks) - 1
            if cp & s0 == cp:
                solved_at = k
                status = PlanningStatus.SOLVED
                break
            if cost_aware:
                heapq.heappush(heap, (cost[k], k))
            else:
                queue.append(k)

    pending = [k for _, k in sorted(heap)] if cost_aware else list(queue)
    return result_of(problem, lambda k: idx.unmask(masks[k]), len(masks), parent, expanded_flags, solved_at, status,
                   pending, n_expanded, output, t0, sketch_lines, frontier_items)


def _search_sets(problem: GroundProblem, max_expanded: int | None, time_limit: float | None, t0: float,
                 mutex_after: int | None, whole: bool = False,
                 max_work: int | None = None) -> _SetsFinished | _SetsStopped:
    """The same breadth-first search over frozensets (see :func:`bt_expansion`'s ``engine``).

    Returns ``(status, conds, parent, n_expanded, solved_at, pending, n_expanded)`` once the search is
    over (the fourth stands for the expanded flags: the first ``n_expanded`` conditions are the
    expanded ones). Unless ``whole``, it stops early once the search is no longer tiny (more than
    ``_SET_CONDITIONS`` explored conditions: the bitsets' conversion then pays) or is about to make
    the ``mutex_after``-th expansion (the bitsets prune by h²), and returns
    ``(None, conds, parent, n_expanded, work)``: the state the bitset search goes on from (the first
    ``n_expanded`` conditions are the expanded ones, the rest the queue). ``work`` counts the pruning
    tests as the bitset search counts them (checked against ``max_work`` unless that is ``None``)."""
    # Written for per-call overhead, which is most of a tiny search's time (measured,
    # benchmarks/bench_expansion.py, 10 literals: a median of 2 expansions over 20 actions): the
    # conditions are their own queue (an index walks them; they are created in breadth-first order),
    # candidates are selected by loops in C, isdisjoint allocates nothing, and only the candidates'
    # other sets are read.
    actions = problem.actions
    s0, goal = problem.task.init, problem.task.goal
    conds = [goal]
    parent: list[tuple[int, int]] = [(-1, -1)]
    if goal <= s0:
        return PlanningStatus.SOLVED, conds, parent, 0, 0, range(1), 0
    dels = list(map(_DEL, actions))
    indices = range(len(actions))
    mutex_at = None if mutex_after is None else max(1, mutex_after)
    scan = SubsetIndex.SCAN
    ci = 0  # the next condition to expand; conds[ci:] is the queue
    work = 0
    solved_at = -1
    status = PlanningStatus.UNSOLVABLE
    while ci < len(conds):
        if (max_expanded is not None and ci >= max_expanded) or (max_work is not None and work > max_work) or (
            time_limit is not None and time.perf_counter() - t0 > time_limit
        ):
            status = PlanningStatus.LIMIT
            break
        if ci + 1 == mutex_at or (not whole and len(conds) > _SET_CONDITIONS):
            return None, conds, parent, ci, work
        c = conds[ci]
        # The actions that add an atom of c and delete none, in index order: those that delete none,
        # selected by a loop in C (isdisjoint allocates nothing), then the adders among them.
        # Measured on the published random problems and IPC blocks, depot, gripper, logistics: a
        # selection 1.4-1.8x faster than testing both sets of every action in C (``lt`` over two
        # maps), which pays an lt call and a second isdisjoint for every action.
        for ai in compress(indices, map(c.isdisjoint, dels)):
            a = actions[ai]
            if c.isdisjoint(a.add):
                continue
            cp = a.pre | (c - a.add)
            if max_work is not None:  # the bitset search's count: a scan, or a trie query past ``scan``
                work += len(conds) if len(conds) < scan else TRIE_WORK
            for x in conds:
                if x <= cp:
                    break
            else:
                conds.append(cp)
                parent.append((ci, ai))
                if cp <= s0:
                    solved_at = len(conds) - 1
                    status = PlanningStatus.SOLVED
                    break
        ci += 1
        if solved_at >= 0:
            break
    # The first ci conditions are the expanded ones; the rest, but a solved one, are the queue
    # (an int and a range: no lists built for a context that is rarely asked for).
    return status, conds, parent, ci, solved_at, range(ci, len(conds) - (solved_at >= 0)), ci


# The slots' setters (see result_of). mypy takes a slotted dataclass's field on the class for the
# instance attribute; it is the slot's member descriptor (whose setter checks the node's class itself).
_SET_ATOMS: Callable[[Node, frozenset[Atom]], None] = Condition.atoms.__set__  # type: ignore[misc, attr-defined]
_SET_ACTION: Callable[[Node, GroundAction], None] = Action.action.__set__  # type: ignore[misc, attr-defined]
_SET_CHILDREN: Callable[[Node, tuple[Node, ...]], None] = Sequence.children.__set__  # type: ignore[misc, attr-defined]
_SET_FALLBACK: Callable[[Node, tuple[Node, ...]], None] = Fallback.children.__set__  # type: ignore[misc, attr-defined]


def result_of(problem: GroundProblem, cond: Callable[[int], frozenset[Atom]], n_conds: int,
              parent: list[tuple[int, int]], expanded_flags: int | list[bool], solved_at: int,
              status: PlanningStatus, pending: Seq[int], n_expanded: int, output: str, t0: float,
              sketch_lines: int, frontier_items: int) -> ExpansionResult:
    """The BT (chain or full) and the lazily built planning context of a finished search;
    ``cond(k)`` is the k-th explored condition as a set of atoms; ``expanded_flags`` says which were
    expanded (an int n: the first n); ``pending`` lists the unexpanded ones (any sequence)."""
    # Module-level helpers and a partial rather than closures, and the chain built in one loop: on
    # tiny problems, building the result was as costly as the search (measured, 10 literals).
    tree: Node | None = None
    if status is PlanningStatus.SOLVED:
        if output == "full":
            tree = _full_tree(problem.actions, cond, n_conds, parent, {}, 0)
        else:
            # Fallback(Condition(c_p), Sequence(node, Action(a))) up from the solved condition, each
            # node made by object.__new__ and its slot's setter: two calls in C where the frozen
            # dataclass's __init__ is a Python call that goes through object.__setattr__ (the chain
            # was a fifth of a tiny search, measured at 10 literals). The nodes are the same: these
            # classes are slotted, frozen dataclasses whose __init__ only stores the one field
            # (tests/test_expansion.py checks the chain against one built by the constructors).
            actions = problem.actions
            new = object.__new__
            k = solved_at
            node: Node = new(Condition)
            _SET_ATOMS(node, cond(k))
            while k:
                p, a = parent[k]
                c = new(Condition)
                _SET_ATOMS(c, cond(p))
                act = new(Action)
                _SET_ACTION(act, actions[a])
                seq = new(Sequence)
                _SET_CHILDREN(seq, (node, act))
                node = new(Fallback)
                _SET_FALLBACK(node, (c, seq))
                k = p
            tree = node
    return ExpansionResult(status, tree, n_expanded,
                           partial(_context, problem, cond, n_conds, parent, expanded_flags, status, pending,
                                   n_expanded, tree, time.perf_counter() - t0, sketch_lines, frontier_items))


def _full_tree(actions: tuple[GroundAction, ...], cond: Callable[[int], frozenset[Atom]], n_conds: int,
               parent: list[tuple[int, int]], children: dict[int, list[tuple[int, int]]], k: int) -> Node:
    """The whole explored tree below condition ``k`` (``children`` is filled on first use)."""
    if not children and n_conds > 1:
        for j in range(1, n_conds):
            p, a = parent[j]
            children.setdefault(p, []).append((j, a))
    c = Condition(cond(k))
    kids = children.get(k)
    if not kids:
        return c
    return Fallback((c,) + tuple(Sequence((_full_tree(actions, cond, n_conds, parent, children, ch),
                                           Action(actions[a]))) for ch, a in kids))


def _context(problem: GroundProblem, cond: Callable[[int], frozenset[Atom]], n_conds: int,
             parent: list[tuple[int, int]], expanded_flags: int | list[bool], status: PlanningStatus,
             pending: Seq[int], n_expanded: int, tree: Node | None, elapsed: float, sketch_lines: int,
             frontier_items: int) -> PlanningContext:
    from cabto.bt.export import to_ascii

    actions = problem.actions
    goal = problem.task.goal
    added_any: set[Atom] = set()
    for a in actions:
        added_any |= a.add
    gaps = set(goal)
    expanded = range(expanded_flags) if isinstance(expanded_flags, int) else \
        [k for k, done in enumerate(expanded_flags) if done]
    for k in expanded:
        gaps |= cond(k)
    gaps -= added_any
    gaps -= problem.task.init
    sketch_tree = (_full_tree(actions, cond, n_conds, parent, {}, 0) if n_conds <= 4 * sketch_lines
                   else tree or Condition(goal))
    return PlanningContext(
        goal=[str(a) for a in sorted(goal)],
        status=status,
        expanded=n_expanded,
        explored=n_conds,
        sketch=to_ascii(sketch_tree, max_lines=sketch_lines),
        frontier=[[str(a) for a in sorted(cond(k))] for k in pending[:frontier_items]],
        frontier_size=len(pending),
        unsupported=[str(a) for a in sorted(gaps)],
        time_s=round(elapsed, 6),
    )
