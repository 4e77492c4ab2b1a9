"""Deployment (`cabto run`): grounded BTs ticked on the robot in PyBullet, with and without a disturbance."""

import json

import pytest

from cabto.core import parse_atom
from cabto.deploy import SimulatedEnvironment, GoalRun, deploy, load_system
from cabto.io.taskset import load_taskset, resolve_taskset_path
from cabto.plugins import PluginRegistry

# With pytest-xdist (README's test command), one worker runs them all: they share the module's
# grounded system.
pytestmark = pytest.mark.xdist_group("deploy")


@pytest.fixture(scope="module")
def grounded(tmp_path_factory):
    from cabto.grounding.pipeline import ground_taskset

    out = tmp_path_factory.mktemp("cover")
    run = ground_taskset(resolve_taskset_path("cover"), out, entry_points=False)
    assert run.result.complete
    return out / "system.json"


def _replay(ts, system, names):
    """Apply the executed actions' models symbolically from the initial state."""
    models = {a.model.name: a.model for a in system.actions}
    state = ts.init
    for n in names:
        schema, args = n.split("(")
        g = models[schema].ground([x.strip() for x in args.rstrip(")").split(",")])
        assert g.applicable(state), n
        state = g.apply(state)
    return state


def test_every_goal_is_reached_and_the_executed_sequence_is_a_plan(grounded, cli, tmp_path):
    code, out, err = cli("run", "cover", "--system", grounded, "--seed", "3", "--out", tmp_path / "run")
    assert code == 0, err
    rep = json.loads((tmp_path / "run" / "run.json").read_text())
    ts = load_taskset(resolve_taskset_path("cover"))
    _, system = load_system(grounded, ts)
    assert rep["success_rate"] == 1.0 and [g["goal"] for g in rep["goals"]] == ["easy", "medium", "hard"]
    for g in rep["goals"]:
        assert g["success"] and g["ticks"] > 0 and g["sim_seconds"] > 0 and not g["failures"]
        assert ts.goal(g["goal"]) <= _replay(ts, system, g["actions"])
        assert ts.goal(g["goal"]) <= {parse_atom(a) for a in g["final_state"]}
        for name in ("before", "after"):
            assert (tmp_path / "run" / g["images"][name]).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert len(g["images"]) == len(g["actions"]) + 2  # a frame at the start of each action
    assert "hard: reached in" in err


def test_a_disturbance_is_recovered_from(grounded, cli, tmp_path):
    code, out, err = cli("run", "cover", "--system", grounded, "--goal", "medium", "--disturb", "--seed", "1",
                         "--out", tmp_path / "d", "--no-frames")
    assert code == 0, err
    g = json.loads((tmp_path / "d" / "run.json").read_text())["goals"][0]
    assert g["success"] and len(g["disturbances"]) == 1 and g["recoveries"] == 1
    d = g["disturbances"][0]
    assert d["kind"] in ("undo", "move") and d["what"]
    # The robot did more than the undisturbed plan: it redid what the disturbance undid.
    assert len(g["actions"]) > 4


@pytest.mark.parametrize("planner", ["auto", "fast-downward"])
def test_a_goal_given_as_atoms_is_planned_on_the_grounded_models_and_reached(grounded, cli, tmp_path, planner):
    """A goal the task set does not name (``--goal-atoms``), by the default planner and by a classical one."""
    code, out, err = cli("run", "cover", "--system", grounded, "--goal-atoms", "On(c, place_a) & On(a, place_b)",
                         "--planner", planner, "--out", tmp_path / "r", "--no-frames")
    assert code == 0, err
    rep = json.loads((tmp_path / "r" / "run.json").read_text())
    assert rep["planner"] == planner and len(rep["goals"]) == 1  # with no --goal, only the given atoms run
    g = rep["goals"][0]
    assert g["goal"] == "atoms-1" and g["atoms"] == ["On(a, place_b)", "On(c, place_a)"]
    assert g["success"] and {"On(a, place_b)", "On(c, place_a)"} <= set(g["final_state"])
    assert "atoms-1 = On(a, place_b), On(c, place_a)" in err


def test_bad_goal_atoms_and_planners_are_clear_errors(grounded, cli):
    for args, message in [(["--goal-atoms", "On(z, place_a)"], "--goal-atoms: 'On(z, place_a)': atom On(z, place_a): "
                                                                "unknown object 'z'"),
                          (["--goal-atoms", "On(a, place_a"], "--goal-atoms: 'On(a, place_a': unbalanced parentheses"),
                          (["--goal-atoms", "On(a, place_a),"], "an empty atom"),
                          (["--goal-atoms", "On(a)"], "On(a)"),
                          (["--goal-atoms", "On(a, place_a)", "--planner", "nope"],
                           "--planner: no planner named 'nope' (available: auto")]:
        code, _, err = cli("run", "cover", "--system", grounded, *args)
        assert code == 1 and message in err and "Traceback" not in err, (args, err)


def test_the_running_action_is_preempted_when_a_condition_changes(grounded):
    """Mid-pick, the item is moved away by hand: the BT halts the pick (its policy generator is closed)
    and carries on from what it observes."""
    import pybullet as p

    ts = load_taskset(resolve_taskset_path("cover"))
    _, system = load_system(grounded, ts)
    reg = PluginRegistry(entry_points=False)
    sim = reg.create("simulator", "pybullet")
    sim.load(ts, seed=0)
    sim.reset(ts.init)
    types = {"scripted": reg.create("policy", "scripted")}
    run = GoalRun("easy", False)
    world = SimulatedEnvironment(sim, types, {a.model.name: a for a in system.actions}, 6000, run, frames=False)
    pick = next(a for a in system.actions if "On(?x, ?s)" in map(str, a.model.pre) and
                any(prm.type == "surface" for prm in a.model.parameters))
    g = pick.model.ground(["a", "table"])
    for _ in range(5):
        assert world.step(g).value == "RUNNING"
    assert world.running == g
    # Its own effects are in progress, so they do not change what the BT sees yet.
    assert parse_atom("On(a, table)") in world.state
    p.resetBasePositionAndOrientation(sim.body("a"), (0.55, 0.0, 0.021), (0, 0, 0, 1), physicsClientId=sim.world.cid)
    world.refresh()
    world.preempt(g)
    assert world.running is None and run.preempted == [g.name]
    assert parse_atom("On(a, place_b)") in world.state
    sim.close()


def test_bad_system_files_are_clear_errors(grounded, cli, tmp_path):
    bad = tmp_path / "system.json"
    bad.write_text("{not json")
    code, _, err = cli("run", "cover", "--system", bad)
    assert code == 1 and "system.json:1: not JSON" in err and "Traceback" not in err
    code, _, err = cli("run", "blocks", "--system", grounded)
    assert code == 1 and "the system was grounded for task set 'cover', not 'blocks'" in err
    code, _, err = cli("run", "cover", "--system", grounded, "--goal", "nope")
    assert code == 1 and "has no goal 'nope'" in err


def test_deploy_reports_an_unreachable_goal(grounded):
    """A system without the actions a goal needs: the run says why instead of ticking forever."""
    from cabto.core.system import BTSystem

    ts = load_taskset(resolve_taskset_path("cover"))
    _, system = load_system(grounded, ts)
    picks_only = BTSystem(tuple(a for a in system.actions if a.policy.skill == "pick"))
    reg = PluginRegistry(entry_points=False)
    sim = reg.create("simulator", "pybullet")
    sim.load(ts, seed=0)
    r = deploy(ts, picks_only, "easy", sim=sim, policy_types={"scripted": reg.create("policy", "scripted")})
    sim.close()
    assert not r.success and r.reason.startswith("no BT: planning unsolvable")


def test_seeds_vary_the_layout_but_not_the_state():
    import random

    import pybullet as p

    ts = load_taskset(resolve_taskset_path("blocks"))
    sim = PluginRegistry(entry_points=False).create("simulator", "pybullet")
    sim.load(ts, seed=0)
    poses = []
    for seed in (1, 2):
        sim.reset(ts.init)
        assert sim.jitter(random.Random(seed))
        assert sim.observe() == ts.init
        poses.append(p.getBasePositionAndOrientation(sim.body("a"), physicsClientId=sim.world.cid)[0])
    sim.close()
    assert poses[0] != poses[1]


def test_an_action_that_keeps_failing_from_the_same_state_is_replanned_around(grounded):
    """A policy that fails before it moves would fail again at every tick: after two failures from
    the same state the run replans without that action and reaches the goal another way."""
    from dataclasses import replace

    from cabto.core.system import BTSystem, GroundedAction, PolicyRef
    from cabto.deploy import SAME_FAILURES

    ts = load_taskset(resolve_taskset_path("cover"))
    _, system = load_system(grounded, ts)
    # a copy of every pick whose policy is a skill that does not exist; its name sorts first, so the
    # planner takes it
    broken = [GroundedAction(replace(a.model, name="A0_" + a.model.name), PolicyRef("scripted", "fly"))
              for a in system.actions if a.policy.skill == "pick"]
    reg = PluginRegistry(entry_points=False)
    sim = reg.create("simulator", "pybullet")
    sim.load(ts, seed=0)
    types = {"scripted": reg.create("policy", "scripted")}
    r = deploy(ts, BTSystem(tuple(broken) + system.actions), "easy", sim=sim, policy_types=types, frames=False)
    # disturbed after the replan: the last action is one of the new tree's (it used to be looked up
    # in the tree it came from, which no longer existed)
    sim.load(ts, seed=1)
    d = deploy(ts, BTSystem(tuple(broken) + system.actions), "medium", sim=sim, policy_types=types,
               frames=False, disturb=True, seed=1)
    sim.close()
    assert d.success and d.excluded and len(d.disturbances) == 1, (d.reason, d.actions, d.failures, d.excluded, d.replans, d.disturbances)
    assert r.success, r.reason
    assert len(r.excluded) >= 1 and all(x.startswith("A0_") for x in r.excluded)
    assert not any(a.startswith("A0_") for a in r.actions)
    assert len(r.failures) == SAME_FAILURES * len(r.excluded)
    assert all("no scripted skill named 'fly'" in f for f in r.failures) and r.ticks < 2000


def test_held_out_goals_are_planned_through_the_exported_files_and_reached(grounded):
    """Goals the task set does not name, drawn by walks in the reference domain: each written as a PDDL
    problem beside the exported domain, planned by Fast Downward from the files, reached on the robot."""
    from cabto.evaluation.heldout import draw_goals, heldout_rows, heldout_summary
    from cabto.io.pddl import bind_to_taskset, load_domain, load_pddl
    from cabto.io.taskset import reference_domain_path

    ts = load_taskset(resolve_taskset_path("cover"))
    _, system = load_system(grounded, ts)
    ref = ts.domain(bind_to_taskset(load_domain(reference_domain_path("cover")), ts).schemas)
    goals = draw_goals(ts, ref, 4, seed=0)
    assert goals == draw_goals(ts, ref, 4, seed=0) and goals != draw_goals(ts, ref, 4, seed=1)
    named = {g for _, g in ts.goals}
    assert len(set(goals)) == 4 and all(1 <= len(g) <= 4 and g not in named for g in goals)
    reg = PluginRegistry(entry_points=False)
    sim = reg.create("simulator", "pybullet")
    try:
        rows = heldout_rows(ts, system, grounded.parent, goals[:3], sim=sim,
                            policy_types={"scripted": reg.create("policy", "scripted")})
    finally:
        sim.close()
    assert heldout_summary(rows) == {"goals": 3, "planned": 1.0, "reached": 1.0}, rows
    for r, g in zip(rows, goals):
        problem = grounded.parent / "heldout" / f"{r['goal']}.pddl"
        read = load_pddl(grounded.parent / "domain.pddl", [problem]).tasks[0].goal  # PDDL is case-insensitive
        assert {str(a).lower() for a in read} == {str(a).lower() for a in g}
        assert r["plan_steps"] >= 1 and not r["deviations"]


def _deploy_with_place_model(grounded, edit):
    """Deploy Cover's easy goal with the model of placing onto a place changed by ``edit``."""
    from dataclasses import replace

    from cabto.core.system import BTSystem

    ts = load_taskset(resolve_taskset_path("cover"))
    _, system = load_system(grounded, ts)
    acts = [replace(a, model=edit(a.model)) if a.policy.skill == "place" and a.model.parameters[1].type == "place"
            else a for a in system.actions]
    reg = PluginRegistry(entry_points=False)
    sim = reg.create("simulator", "pybullet")
    sim.load(ts, seed=0)
    try:
        return deploy(ts, BTSystem(tuple(acts)), "easy", sim=sim, policy_types={"scripted": reg.create("policy", "scripted")},
                      frames=False)
    finally:
        sim.close()


def test_an_action_that_does_other_than_its_model_says_is_reported(grounded):
    """A placing model that also claims to empty place_c: the goal is still reached, and the run names
    the action and the atom that did not become false."""
    from dataclasses import replace

    r = _deploy_with_place_model(grounded, lambda m: replace(m, delete=m.delete | {parse_atom("IsEmpty(place_c)")}))
    assert r.success
    assert any(d.startswith("Place") and "should have become false but still hold: IsEmpty(place_c)" in d
               for d in r.deviations), r.deviations


def test_a_change_an_actions_model_does_not_mention_is_reported(grounded):
    """A placing model that forgets the place stops being empty: the goal is still reached, and the
    run names the action and the atom it changed unannounced (a neighbour knocked off the table is
    told the same way, where it used to go unsaid until a replan found no plan)."""
    from dataclasses import replace

    r = _deploy_with_place_model(
        grounded, lambda m: replace(m, delete=frozenset(d for d in m.delete if d.predicate != "IsEmpty")))
    assert r.success
    assert any(d.startswith("Place") and "changed, though the model does not say so: -IsEmpty(place_" in d
               for d in r.deviations), r.deviations


def test_a_replan_that_must_leave_out_an_action_uses_auto_and_says_so(grounded):
    from cabto.bt.nodes import execute
    from cabto.deploy.goals import plan_goal

    ts = load_taskset(resolve_taskset_path("cover"))
    _, system = load_system(grounded, ts)
    domain, task = ts.domain(system.schemas), ts.task("easy")
    fd = PluginRegistry(entry_points=False).create("planner", "fast-downward")
    plain = plan_goal(domain, task, planner=fd)
    assert plain.solved and not plain.note
    first = execute(plain.tree, ts.init).actions[0].name  # picking a up from the table: the only way
    again = plan_goal(domain, task, exclude=frozenset({first}), planner=fd)
    assert again.note.startswith("replanned by auto") and again.status == "unsolvable"  # left out, proven


def test_an_initial_state_the_scene_cannot_show_is_a_clear_error_of_cabto_run(grounded, cli, tmp_path):
    """The task set the system was grounded for, with an object in two places at once: one line naming
    the file, the field and the atoms; no traceback and no run.json."""
    path = tmp_path / "cover.yaml"
    path.write_text(resolve_taskset_path("cover").read_text().replace("  - On(c, table)\n",
                                                                      "  - On(c, table)\n  - On(a, place_b)\n"))
    code, _, err = cli("run", path, "--system", grounded, "--out", tmp_path / "run")
    assert code == 1 and "Traceback" not in err, err
    assert (f"{path}: init: simulator 'pybullet' cannot realise the initial state: an object cannot be in two "
            "places at once (On(a, place_b), On(a, table)); laid out with --seed 0") in err
    assert not (tmp_path / "run").exists()
