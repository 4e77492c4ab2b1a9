"""The default planner, auto: BT Expansion's BTs where it is quick, sound BTs from a classical plan at
scale, unsolvable only with a proof, limits reported as limits; and coverage as a figure."""

import json
from dataclasses import replace

import pytest

from cabto.bt.nodes import Action, Condition, Fallback, Sequence, execute, walk
from cabto.core import Atom
from cabto.evaluation.scaled import blocks_n, cover_k
from cabto.io.pddl import bind_to_taskset, load_domain
from cabto.io.taskset import builtin_taskset_names, load_taskset, reference_domain_path, resolve_taskset_path
from cabto.planning.auto import plan_auto
from cabto.planning.compile import compile_plan, solve_classical
from cabto.planning.coverage import coverage
from cabto.planning.expansion import PlanningStatus, bt_expansion
from cabto.planning.instantiate import instantiate


def domain_of(ts, base):
    return ts.domain(bind_to_taskset(load_domain(reference_domain_path(base)), ts).schemas)


def unsound_pairs(tree) -> list[str]:
    """Every condition-action pair of ``tree`` that is not correct: Fallback(c, ..., Sequence(c', a), ...)
    needs pre(a) ⊆ c', c \\ add(a) ⊆ c' and a deleting nothing of c (so from any state with c', a
    runs and c holds after it)."""
    bad = []
    for node in walk(tree):
        if not isinstance(node, Fallback) or not isinstance(node.children[0], Condition):
            continue
        c = node.children[0].atoms
        for seq in node.children[1:]:
            assert isinstance(seq, Sequence) and isinstance(seq.children[-1], Action), seq
            sub = seq.children[0]
            cp = sub.atoms if isinstance(sub, Condition) else sub.children[0].atoms
            a = seq.children[-1].action
            if not a.pre <= cp or not (c - a.add) <= cp or (a.delete - a.add) & c:
                bad.append(f"{sorted(map(str, cp))} -> {a.name} -> {sorted(map(str, c))}")
    return bad


@pytest.mark.parametrize("name", builtin_taskset_names())
@pytest.mark.parametrize("output", ["chain", "full"])
def test_where_bt_expansion_is_quick_auto_returns_its_bt_unchanged(name, output):
    ts = load_taskset(resolve_taskset_path(name))
    domain = domain_of(ts, name)
    for task in ts.tasks():
        problem = instantiate(domain, task, distinct=True)
        want = bt_expansion(problem, output=output)
        got = plan_auto(domain, task, problem=problem, output=output)
        assert got.method == "bt-expansion" and got.status == want.status and got.tree == want.tree, task.name


# Cover-6 runs by default; Cover-12 and Blocks-10 (seconds each) with --runslow and in
# benchmarks/bench_planning_scale.py.
SCALED = [pytest.param("cover-6", cover_k(6), "cover", id="cover-6"),
          pytest.param("cover-12", cover_k(12), "cover", id="cover-12", marks=pytest.mark.slow),
          pytest.param("blocks-10", blocks_n(10), "blocks", id="blocks-10", marks=pytest.mark.slow)]


@pytest.mark.parametrize("output", ["chain", "full"])
@pytest.mark.parametrize("label, ts, base", SCALED)
def test_at_scale_every_goal_gets_a_sound_bt_that_reaches_it(label, ts, base, output):
    domain = domain_of(ts, base)
    for task in ts.tasks():
        res = plan_auto(domain, task, output=output, time_limit=60)
        assert res.status is PlanningStatus.SOLVED, (task.name, res.status, res.note)
        assert not unsound_pairs(res.tree), task.name
        run = execute(res.tree, task.init)
        assert task.goal <= run.state, task.name
    # The goals that need many items placed together went through the classical route.
    assert res.method == "fast-downward+bt-expansion" and "-step plan of fast-downward" in res.note


def test_a_goal_unreachable_even_ignoring_deletes_is_proven_unsolvable_past_the_first_attempt():
    ts = cover_k(6)
    domain = domain_of(ts, "cover")
    domain = ts.domain([s for s in domain.schemas if s.name != "PlaceOnPlace"])  # nothing puts on a place
    # Holding i0 is reachable, so the first expansion has children and the attempt hits its limit.
    task = replace(ts.task("one"), goal=frozenset({Atom("IsHolding", ("i0",)), Atom("On", ("i1", "p0"))}))
    res = plan_auto(domain, task, max_expanded=1)
    assert res.status is PlanningStatus.UNSOLVABLE and res.method == "relaxed-reachability"
    assert "On(i1, p0)" in res.note and res.tree is None
    assert res.context.status is PlanningStatus.UNSOLVABLE and "On(i1, p0)" in res.context.unsupported


def test_running_out_of_time_is_a_limit_never_unsolvable():
    ts = cover_k(12)
    task = ts.task("all")
    res = plan_auto(domain_of(ts, "cover"), task, time_limit=0.05)
    assert res.status is PlanningStatus.LIMIT and res.tree is None
    ctx = res.context
    assert ctx.status is PlanningStatus.LIMIT and ctx.frontier and ctx.sketch


def test_a_plan_through_an_action_the_problem_leaves_out_is_not_trusted():
    # cabto run replans without the ground actions that kept failing; Fast Downward plans on the whole
    # domain and may use one of them: that is no plan for this problem, and no proof of anything.
    from cabto.planning.guided import expand_along

    ts = cover_k(6)
    domain = domain_of(ts, "cover")
    task = ts.task("all")
    full = instantiate(domain, task)
    gone = {a for a in full.actions if a.name.startswith("PickFromSurface(i0")}
    problem = replace(full, actions=tuple(a for a in full.actions if a not in gone))
    res = plan_auto(domain, task, problem=problem, time_limit=30, max_expanded=1)  # no proof in one step
    assert res.status is PlanningStatus.LIMIT and res.tree is None
    assert "plan uses actions outside the problem" in res.note
    plan = solve_classical(domain, task).plan
    with pytest.raises(ValueError, match="the problem's own actions"):
        expand_along(problem, plan)


def test_the_loop_gives_feedback_only_for_goals_proven_unsolvable():
    from cabto.grounding.loop import _unsolvable

    ts = cover_k(6)
    domain = domain_of(ts, "cover")
    plans = {"limit": plan_auto(domain, ts.task("all"), time_limit=0.05),
             "solved": plan_auto(domain, ts.task("one"))}
    no_place = ts.domain([s for s in domain.schemas if s.name != "PlaceOnPlace"])
    plans["unsolvable"] = plan_auto(no_place, ts.task("one"))
    assert {g: r.status.value for g, r in plans.items()} == {
        "limit": "limit reached", "solved": "solved", "unsolvable": "unsolvable"}
    assert list(_unsolvable(plans)) == ["unsolvable"]


def test_coverage_counts_the_reachable_states_from_which_the_bt_reaches_the_goal():
    ts = cover_k(3)
    domain = domain_of(ts, "cover")
    task = ts.task("all")
    problem = instantiate(domain, task)
    full = coverage(bt_expansion(problem, output="full").tree, problem)
    chain = coverage(bt_expansion(problem).tree, problem)
    assert full["states"] == chain["states"] == 73 and not full["sampled"]  # every reachable state
    assert 0 < chain["covered"] < full["covered"] < 73
    # A BT that is just the goal condition covers exactly the states in which the goal holds.
    goal_only = coverage(Condition(task.goal), problem)
    assert goal_only["covered"] == 1 and goal_only["share"] == round(1 / 73, 4)


def test_the_guided_tree_covers_more_than_the_plan_it_grew_from():
    ts = cover_k(6)
    domain = domain_of(ts, "cover")
    task = ts.task("all")
    problem = instantiate(domain, task)
    plan = solve_classical(domain, task)
    assert plan.solved
    from cabto.planning.coverage import reachable_states

    states, sampled = reachable_states(problem, samples=200, seed=1)
    compiled = coverage(compile_plan(plan.plan, task.goal), problem, states, sampled=sampled)
    guided = coverage(plan_auto(domain, task, output="full").tree, problem, states, sampled=sampled)
    assert sampled and guided["covered"] > compiled["covered"] > 0


def test_cabto_plan_defaults_to_auto_with_a_time_limit_and_reports_coverage(cli, tmp_path):
    code, out, err = cli("plan", "cover", "--out", tmp_path)
    assert code == 0, err
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["planner"] == "auto"
    for _g, e in summary["goals"].items():
        assert e["status"] == "solved" and e["method"] == "bt-expansion"
        assert e["coverage"]["states"] == 73 and 0 < e["coverage"]["share"] <= 1
    code, _, err = cli("plan", "cover", "--out", tmp_path / "x", "--time-limit", "0")
    assert code == 2 and "--time-limit" in err  # a limit is always set, and positive

