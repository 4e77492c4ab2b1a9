"""BT Expansion against exhaustive search on random STRIPS problems, and its planning contexts."""

import random
from collections import deque

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from cabto.bt.nodes import Action, Condition, Status, execute
from cabto.bt.runtime import SymbolicEnvironment, run_py_trees
from cabto.core import Atom, GroundAction, Task
from cabto.errors import ModelError
from cabto.planning.compile import compile_plan
from cabto.planning.expansion import PlanningStatus, bt_expansion
from cabto.planning.instantiate import GroundProblem

ATOMS = [Atom(f"p{i}") for i in range(6)]


@st.composite
def strips_problems(draw):
    n = draw(st.integers(2, 6))
    atoms = ATOMS[:n]
    sub = st.sets(st.sampled_from(atoms))
    actions = []
    for k in range(draw(st.integers(1, 6))):
        pre, add, dele = draw(sub), draw(sub), draw(sub)
        dele = dele - add
        actions.append(GroundAction(f"a{k}", (), frozenset(pre), frozenset(add), frozenset(dele)))
    init = frozenset(draw(sub))
    goal = frozenset(draw(st.sets(st.sampled_from(atoms), min_size=1)))
    task = Task("t", (), init, goal)
    return GroundProblem(task, tuple(actions), frozenset(atoms))


def bfs_plan(gp):
    """Exhaustive forward search: a shortest plan, or None when none exists."""
    start = gp.task.init
    seen = {start: None}
    q = deque([start])
    while q:
        s = q.popleft()
        if gp.task.goal <= s:
            plan = []
            while seen[s] is not None:
                prev, a = seen[s]
                plan.append(a)
                s = prev
            return plan[::-1]
        for a in gp.actions:
            if a.applicable(s):
                t = a.apply(s)
                if t not in seen:
                    seen[t] = (s, a)
                    q.append(t)
    return None


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(strips_problems())
def test_bt_expansion_solves_exactly_the_solvable_problems(gp):
    plan = bfs_plan(gp)
    result = bt_expansion(gp)
    assert result.status is not PlanningStatus.LIMIT
    assert result.solved == (plan is not None)
    if result.solved:
        run = execute(result.tree, gp.task.init, max_ticks=200)
        assert run.status is Status.SUCCESS and gp.task.goal <= run.state
        full = bt_expansion(gp, output="full")
        run_full = execute(full.tree, gp.task.init, max_ticks=200)
        assert run_full.status is Status.SUCCESS and gp.task.goal <= run_full.state
        compiled = compile_plan(plan, gp.task.goal)
        run_c = execute(compiled, gp.task.init, max_ticks=200)
        assert run_c.status is Status.SUCCESS and gp.task.goal <= run_c.state
        assert len(run_c.actions) == len(plan)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(strips_problems())
def test_set_and_bitset_engines_give_the_same_result(gp):
    """Conditions as frozensets (tiny problems) or as bitsets: the same status, expansions, BTs
    (chain and full) and planning context."""
    for output in ("chain", "full"):
        a = bt_expansion(gp, engine="sets", output=output, mutex_after=None)
        b = bt_expansion(gp, engine="bits", output=output, mutex_after=None)
        assert (a.status, a.expanded, a.tree) == (b.status, b.expanded, b.tree)
        ca, cb = a.context.model_dump(), b.context.model_dump()
        ca.pop("time_s"), cb.pop("time_s")
        assert ca == cb
    limited = [bt_expansion(gp, engine=e, max_expanded=2, mutex_after=None) for e in ("sets", "bits")]
    assert limited[0].status == limited[1].status and limited[0].expanded == limited[1].expanded


@st.composite
def walk_problems(draw):
    """Random problems in the style of the BT Expansion authors' generator (actions made along a random
    walk from the start), 20-90 actions over 7-10 atoms, the goal a state the walk reached or a random
    set; in a third of them no action adds one atom of the goal (unsolvable, so the search explores
    every condition it can regress to). Some have more than ``_FEW_ACTIONS`` actions (per-atom tables
    as configured); few explore more than ``_SET_CONDITIONS`` conditions, so the test below lowers
    that threshold to make the search hand over."""
    rng = random.Random(draw(st.integers(0, 2**32 - 1)))
    atoms = [Atom(f"q{i}") for i in range(draw(st.integers(7, 10)))]
    start = frozenset(a for a in atoms if rng.random() < 0.5)
    dead = rng.choice(atoms) if rng.random() < 1 / 3 else None
    actions, state = [], start
    for k in range(draw(st.integers(20, 90))):
        pre = {a for a in state if rng.random() < 0.5}
        add = {a for a in atoms if a not in pre and a != dead and rng.random() < 0.25}
        dele = {a for a in atoms if a not in add and rng.random() < 0.25}
        actions.append(GroundAction(f"a{k}", (), frozenset(pre), frozenset(add), frozenset(dele)))
        state = actions[-1].apply(state) if rng.random() < 0.8 else start
    goal = state if rng.random() < 0.5 else frozenset(a for a in atoms if rng.random() < 0.5)
    if dead is not None:
        goal = (goal | {dead}) - (start & {dead})
        start = start - {dead}
    return GroundProblem(Task("w", (), start, goal or frozenset(atoms[:1])), tuple(actions), frozenset(atoms))


def _rebuilt(node):
    """``node`` made again by the node classes' constructors."""
    if isinstance(node, Condition):
        return Condition(node.atoms)
    if isinstance(node, Action):
        return Action(node.action)
    return type(node)(tuple(_rebuilt(c) for c in node.children))


def _outcome(r):
    ctx = r.context.model_dump()
    ctx.pop("time_s")
    return r.status, r.expanded, r.tree, ctx


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(walk_problems(), st.sampled_from([1, 4, 16]))
def test_hand_over_and_atom_tables_give_the_same_result(gp, hand_over_after):
    """The fast paths against the straightforward ones: the search on sets handing its state over to
    the bitsets (``engine="auto"``, here after ``hand_over_after`` explored conditions), and the
    bitsets taking candidates from the per-atom tables of adders and deleters (here for any number of
    actions), against the whole search on sets and the bitsets scanning every action's add mask. The
    same status, expansions, BT (chain and full) and planning context, with and without h² mutexes and
    under a work bound."""
    from cabto.planning import expansion

    def run(fast: bool, **kw):
        with pytest.MonkeyPatch.context() as mp:
            if fast:
                mp.setattr(expansion, "_SET_CONDITIONS", hand_over_after)
                mp.setattr(expansion, "_SET_ACTIONS", 0)  # the work on sets counted, whatever the size
                mp.setattr(expansion, "_FEW_ACTIONS", 0)  # per-atom tables for any number of actions
            else:
                mp.setattr(expansion, "_FEW_ACTIONS", 10**9)  # every search on bitsets scans the add masks
            return _outcome(bt_expansion(gp, **kw))

    for kw in ({"mutex_after": None}, {"mutex_after": None, "output": "full"},
               {"mutex_after": None, "max_expanded": 5}):
        ref = run(False, engine="sets", **kw)
        assert run(True, **kw) == ref
        assert run(True, engine="bits", **kw) == ref
        assert run(False, engine="bits", **kw) == ref
        assert _outcome(bt_expansion(gp, **kw)) == ref  # as configured
        tree = ref[2]
        if tree is not None:  # the chain's nodes (made without their __init__) are what the constructors make
            rebuilt = _rebuilt(tree)
            assert rebuilt == tree and hash(rebuilt) == hash(tree) and str(rebuilt) == str(tree)
    for kw in ({"mutex_after": 3}, {"mutex_after": 3, "max_work": 150}, {"max_work": 600}):
        ref = run(False, engine="bits", **kw)
        assert run(True, **kw) == ref
        assert run(True, engine="bits", **kw) == ref
        if len(gp.actions) > expansion._SET_ACTIONS or "max_work" not in kw:
            assert _outcome(bt_expansion(gp, **kw)) == ref  # as configured


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(strips_problems())
def test_mutex_pruning_keeps_soundness_and_completeness(gp):
    """h² mutex pruning from the first expansion: still exactly the solvable problems, valid BTs."""
    plan = bfs_plan(gp)
    result = bt_expansion(gp, mutex_after=0)
    assert result.solved == (plan is not None)
    if result.solved:
        run = execute(result.tree, gp.task.init, max_ticks=200)
        assert run.status is Status.SUCCESS and gp.task.goal <= run.state


@settings(max_examples=100, deadline=None)
@given(strips_problems())
def test_h2_never_calls_reachable_pairs_mutex(gp):
    """Every pair of atoms that some reachable state holds is compatible by h² (no false mutex)."""
    from cabto.planning.bitsets import AtomIndex, h2_compatible

    idx = AtomIndex(gp.atoms)
    compat = h2_compatible(len(gp.atoms), [idx.mask(a.pre) for a in gp.actions],
                           [idx.mask(a.add) for a in gp.actions], [idx.mask(a.delete) for a in gp.actions],
                           idx.mask(gp.task.init))
    seen = {gp.task.init}
    frontier = [gp.task.init]
    while frontier and len(seen) < 400:
        s = frontier.pop()
        m = idx.mask(s)
        for i in range(len(gp.atoms)):
            if m >> i & 1:
                assert compat[i] & m == m, f"{gp.atoms[i]} declared mutex with an atom of a reachable state"
        for a in gp.actions:
            if a.applicable(s):
                t = a.apply(s)
                if t not in seen:
                    seen.add(t)
                    frontier.append(t)


def test_h2_finds_the_blocks_world_mutexes():
    from conftest import IPC

    from cabto.io.pddl import load_pddl
    from cabto.planning.bitsets import AtomIndex, h2_compatible
    from cabto.planning.instantiate import instantiate

    m = load_pddl(IPC / "blocks" / "domain.pddl", [IPC / "blocks" / "probBLOCKS-4-0.pddl"])
    gp = instantiate(m.domain, m.tasks[0])
    idx = AtomIndex(gp.atoms)
    compat = h2_compatible(len(gp.atoms), [idx.mask(a.pre) for a in gp.actions],
                           [idx.mask(a.add) for a in gp.actions], [idx.mask(a.delete) for a in gp.actions],
                           idx.mask(gp.task.init))
    pos = {str(a).lower(): i for i, a in enumerate(gp.atoms)}

    def compatible(x, y):
        return bool(compat[pos[x]] >> pos[y] & 1)

    assert not compatible("holding(a)", "holding(b)")
    assert not compatible("on(a, b)", "on(a, c)")
    assert not compatible("clear(a)", "on(b, a)")
    assert not compatible("handempty()", "holding(a)")
    assert compatible("on(a, b)", "on(c, d)") and compatible("holding(a)", "on(b, c)")


@settings(max_examples=100, deadline=None)
@given(strips_problems())
def test_cost_aware_variant_agrees_on_solvability(gp):
    assert bt_expansion(gp, cost_aware=True).solved == bt_expansion(gp).solved


def _chain():
    a = GroundAction("make_q", (), frozenset({Atom("p")}), frozenset({Atom("q")}), frozenset())
    b = GroundAction("make_r", (), frozenset({Atom("q"), Atom("s")}), frozenset({Atom("r")}), frozenset())
    return a, b


def test_unsolvable_context_names_the_unsupported_atom():
    a, b = _chain()
    gp = GroundProblem(Task("t", (), frozenset({Atom("p")}), frozenset({Atom("r")})), (a, b),
                       frozenset({Atom("p"), Atom("q"), Atom("r"), Atom("s")}))
    result = bt_expansion(gp)
    assert result.status is PlanningStatus.UNSOLVABLE and result.tree is None
    ctx = result.context
    assert ctx.unsupported == ["s()"]
    assert ctx.expanded >= 2 and ctx.frontier == []
    text = ctx.to_text()
    assert "unsupported atoms" in text and "s()" in text and "BT sketch" in text


def test_limit_is_neither_solved_nor_unsolvable():
    a, b = _chain()
    gp = GroundProblem(Task("t", (), frozenset({Atom("p"), Atom("s")}), frozenset({Atom("r")})), (a, b),
                       frozenset({Atom("p"), Atom("q"), Atom("r"), Atom("s")}))
    assert bt_expansion(gp).solved
    limited = bt_expansion(gp, max_expanded=1)
    assert limited.status is PlanningStatus.LIMIT and limited.context.frontier_size >= 1


def test_bt_recovers_when_an_effect_is_undone():
    a, b = _chain()
    gp = GroundProblem(Task("t", (), frozenset({Atom("p"), Atom("s")}), frozenset({Atom("r")})), (a, b),
                       frozenset({Atom("p"), Atom("q"), Atom("r"), Atom("s")}))
    tree = bt_expansion(gp).tree
    world = SymbolicEnvironment(gp.task.init)
    assert run_py_trees(tree, world) is Status.SUCCESS
    assert [x.name for x in world.executed] == ["make_q()", "make_r()"]
    # a reactive tree skips what already holds: start with q true
    world2 = SymbolicEnvironment(frozenset({Atom("q"), Atom("s")}))
    assert run_py_trees(tree, world2) is Status.SUCCESS
    assert [x.name for x in world2.executed] == ["make_r()"]


def test_negative_preconditions_are_refused_with_a_pointer_to_a_classical_planner():
    a = GroundAction("a", (), frozenset(), frozenset({Atom("p")}), frozenset(), neg_pre=frozenset({Atom("q")}))
    gp = GroundProblem(Task("t", (), frozenset(), frozenset({Atom("p")})), (a,), frozenset({Atom("p"), Atom("q")}))
    with pytest.raises(ModelError, match="fast-downward"):
        bt_expansion(gp)


def test_distinct_grounding_never_binds_two_parameters_to_one_object():
    """What the consistency check validates (distinct objects per parameter) is what the loop plans with:
    a two-arm lift is not planned with one arm twice."""
    from cabto.core import parse_atom
    from cabto.core.actions import ActionSchema
    from cabto.core.tasks import Domain
    from cabto.core.types import Object, Parameter, TypeHierarchy, make_predicate
    from cabto.planning.instantiate import instantiate

    types = TypeHierarchy.from_mapping({"arm": None, "box": None})
    preds = (make_predicate("Free", ["arm"]), make_predicate("Up", ["box"]))
    lift = ActionSchema("Lift", (Parameter("?r", "arm"), Parameter("?r2", "arm"), Parameter("?x", "box")),
                        frozenset({parse_atom("Free(?r)"), parse_atom("Free(?r2)")}), frozenset({parse_atom("Up(?x)")}))
    dom = Domain("d", types, preds, (lift,))
    objs = (Object("left", "arm"), Object("right", "arm"), Object("big", "box"))
    task = Task("t", objs, frozenset({parse_atom("Free(left)"), parse_atom("Free(right)")}),
                frozenset({parse_atom("Up(big)")}))
    loose = {a.args for a in instantiate(dom, task).actions}
    strict = {a.args for a in instantiate(dom, task, distinct=True).actions}
    assert ("left", "left", "big") in loose and ("left", "left", "big") not in strict
    assert strict == {("left", "right", "big"), ("right", "left", "big")}
    r = bt_expansion(instantiate(dom, task, distinct=True))
    assert r.solved and {a.args for a in execute(r.tree, task.init).actions} <= strict
