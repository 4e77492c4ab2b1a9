"""BT Expansion against exhaustive search on random STRIPS problems, and its planning contexts."""

from collections import deque

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from cabto.bt.nodes import Status, execute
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
    from cabto.planning.expansion import AtomIndex, h2_compatible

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
    from cabto.planning.expansion import AtomIndex, h2_compatible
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
