"""Running goals on the robot: plan a goal's BT, tick it in the simulator, replan when no branch covers the state."""

from __future__ import annotations

import json
import random
import time
from pathlib import Path
from typing import Any

from cabto.core.atoms import Atom, format_atoms
from cabto.core.system import BTSystem
from cabto.deploy.disturbances import disturb_world
from cabto.deploy.environment import SimulatedEnvironment
from cabto.deploy.records import Disturbance, GoalRun
from cabto.errors import CabtoError, InputError, ModelError
from cabto.io.system_file import load_system
from cabto.plugins.interfaces import PlanOutcome, Simulator, UnrealizableState
from cabto.plugins.registry import PluginError

PLAN_TIME = 60.0  # seconds per planner call, the CLI's default (``--plan-time``)


def plan_goal(domain, task, full: bool = True, exclude: frozenset[str] = frozenset(), *,
              planner=None, time_limit: float = PLAN_TIME) -> PlanOutcome:
    """The reactive BT of ``task`` over the grounded models. ``planner``: a registered planner
    (``None``: the default, ``auto``, which plans on the ground problem); ``exclude``: ground actions
    given up on. A planner that takes a domain and a task cannot leave out single ground actions, so
    a replan that must exclude some uses ``auto`` (and says so in its note)."""
    from dataclasses import replace

    from cabto.planning.auto import plan_auto
    from cabto.planning.instantiate import instantiate

    if planner is not None and not exclude:
        return planner.plan(domain, task, time_limit=time_limit, max_expanded=200_000, full_tree=full)
    problem = instantiate(domain, task, distinct=True)
    if exclude:
        problem = replace(problem, actions=tuple(a for a in problem.actions if a.name not in exclude))
    res = plan_auto(domain, task, problem=problem, output="full" if full else "chain", max_expanded=200_000,
                    time_limit=time_limit)
    note = "replanned by auto: the chosen planner cannot leave out single ground actions" \
        if planner is not None else ""
    return PlanOutcome(res.status.value, res.tree, res.expanded, note=note)


def add_goals(taskset, goals: list[frozenset[Atom]], prefix: str):
    """``taskset`` with ``goals`` added, named ``PREFIX-1``, ``PREFIX-2``... (a name the task set
    already uses gets a ``_``); returns it and the new names."""
    from dataclasses import replace

    names = []
    for i in range(1, len(goals) + 1):
        name = f"{prefix}-{i}"
        while name in taskset.goal_names:
            name += "_"
        names.append(name)
    return replace(taskset, goals=taskset.goals + tuple(zip(names, goals))), names


def with_goals(taskset, goal_texts: list[str]):
    """``taskset`` with one more goal per text (atoms separated by commas or ``&``, e.g.
    ``"On(a, place_b), On(c, place_d)"``), named ``atoms-1``, ``atoms-2``...; returns it and the new
    names. Each goal is checked against the task set's objects and predicates."""
    from cabto.core.atoms import parse_atom, split_atoms
    goals = []
    for text in goal_texts:
        try:
            atoms = frozenset(parse_atom(t) for t in split_atoms(text))
            for a in sorted(atoms):
                taskset.vocabulary.check_atom(a, repr(text))
        except ModelError as e:
            raise InputError(str(e), field="--goal-atoms") from None
        goals.append(atoms)
    return add_goals(taskset, goals, "atoms")


def deploy(taskset, system: BTSystem, goal: str, *, sim, policy_types: dict[str, Any], seed: int = 0,
           disturb: bool = False, max_ticks: int = 20_000, max_steps: int = 6000, max_replans: int = 3,
           frames: bool = True, full_tree: bool = True, planner=None, plan_time: float = PLAN_TIME) -> GoalRun:
    """Run ``goal``'s BT in ``sim`` (loaded with ``taskset`` and ``seed``) from the initial state."""
    from cabto.bt.runtime import to_py_trees
    from py_trees.common import Status as S

    t0 = time.perf_counter()
    run = GoalRun(goal, False)
    domain = taskset.domain(system.schemas)
    goal_atoms = taskset.goal(goal)
    missing = sorted({a.policy.type for a in system.actions} - set(policy_types))
    if missing:
        raise CabtoError(f"the system uses policy type(s) {', '.join(missing)}, which are not installed",
                         field="--system")
    try:
        _start(sim, taskset.init, seed)
    except UnrealizableState as e:
        run.reason = f"the initial state cannot be realized: {e.reason}"
        return run
    steps0 = sim.steps
    run.images["before"] = sim.render()
    plan = plan_goal(domain, taskset.task(goal), full_tree, planner=planner, time_limit=plan_time)
    if not plan.solved:
        run.reason = f"no BT: planning {plan.status}"
        return run
    actions = {a.model.name: a for a in system.actions}
    world = SimulatedEnvironment(sim, policy_types, actions, max_steps, run, frames)
    root = to_py_trees(plan.tree, world)
    rng = random.Random(f"disturb:{seed}:{goal}")
    n_plan = _plan_length(plan.tree, taskset.init)
    disturb_after = rng.randint(1, max(1, n_plan - 1)) if disturb and n_plan >= 1 else None
    movable = sorted({x for a in goal_atoms for x in a.args})
    pending: Disturbance | None = None
    uncovered = 0  # replans because no branch covered the state
    for tick in range(1, max_ticks + 1):
        run.ticks = tick
        if disturb_after is not None and not run.disturbances and len(run.actions) >= disturb_after:
            if world.running is not None:  # the next action has just started: stop it first
                world.preempt(world.running)
            last = world.done[-1]  # (perhaps from a tree replanned since)
            kind, what = disturb_world(sim, world, last, rng, movable, taskset.init, goal_atoms)
            world.refresh()
            pending = Disturbance(tick, kind, what)
            run.disturbances.append(pending)
        failures = len(run.failures)
        root.tick_once()
        if root.status == S.SUCCESS and goal_atoms <= world.observed:
            run.success = True
            break
        stuck = world.stuck
        if stuck is None and root.status not in (S.FAILURE, S.SUCCESS):
            continue
        # No branch covers the observed state (or the BT's idea of success is not the goal's, or an
        # action keeps failing from the same state): plan again from here, without that action.
        if stuck is not None:
            run.excluded.append(stuck)
            world.stuck = None
            if root.status == S.RUNNING:
                root.stop(S.INVALID)
        # Giving up on an action, or an action's failure, does not use up the replans (those are for
        # states no branch covers): a failing action is given up on after SAME_FAILURES.
        if stuck is None and len(run.failures) == failures:
            if uncovered >= max_replans:
                run.reason = f"the BT failed in state {', '.join(format_atoms(world.observed))}"
                if run.excluded:
                    run.reason += f" (after giving up on {', '.join(run.excluded)})"
                break
            uncovered += 1
        run.replans += 1
        task = taskset.task(goal)
        from cabto.core.tasks import Task

        plan = plan_goal(domain, Task(task.name, task.objects, world.observed, task.goal), full_tree,
                         frozenset(run.excluded), planner=planner, time_limit=plan_time)
        if plan.note and plan.note not in run.notes:
            run.notes.append(plan.note)
        if not plan.solved:
            run.reason = f"replanning from the observed state: {plan.status}"
            if run.deviations:  # what went differently, as like as not why no plan is left
                run.reason += f" (after {run.deviations[-1]})"
            break
        root = to_py_trees(plan.tree, world)
    else:
        run.reason = f"not done after {max_ticks} ticks"
    if world.running is not None:
        world.preempt(world.running)
    if pending is not None:
        pending.recovered = run.success
    run.sim_seconds = (sim.steps - steps0) / getattr(sim, "steps_per_second", Simulator.steps_per_second)
    run.final_state = format_atoms(world.observed)
    run.images["after"] = sim.render()
    run.wall_s = time.perf_counter() - t0
    return run


def _start(sim, init: frozenset[Atom], seed: int) -> None:
    """The initial state, in a layout varied by ``seed`` where the simulator can vary it (objects
    nudged a little, the observed atoms unchanged)."""
    sim.reset(init)
    if hasattr(sim, "jitter"):  # optional in the Simulator interface (a duck-typed plugin may lack it)
        sim.jitter(random.Random(f"start:{seed}"))


def _plan_length(tree, init) -> int:
    from cabto.bt.nodes import execute

    return len(execute(tree, init).actions)


def run_goals(taskset_path: str | Path, system_path: str | Path, *, goals: list[str] | None = None, seed: int = 0,
              disturb: bool = False, out: str | Path | None = None, simulator: str = "pybullet",
              simulator_options: dict | None = None, policy_options: dict | None = None,  # for every policy type
              entry_points: bool = True, frames: bool = True, goal_atoms: list[str] | None = None,
              planner: str = "auto", plan_time: float = PLAN_TIME, force: bool = False) -> dict:
    """``cabto run``: deploy each goal; write ``run.json`` and the images to ``out``; return the report.
    ``goal_atoms``: goals given as atoms rather than names (see :func:`with_goals`); with them and no
    ``goals``, only those run. ``planner``: a registered planner's name (``auto``: the default).
    ``out`` is checked before anything runs; ``force`` writes beside files cabto did not write."""
    from cabto.io.files import check_output_dir, staged, write_atomic
    from cabto.io.taskset import load_taskset
    from cabto.plugins.registry import PluginRegistry

    ts = load_taskset(taskset_path)
    _, system = load_system(system_path, ts)
    if not system.actions:
        raise InputError("the system has no actions (was the grounding incomplete?)", file=str(system_path))
    for g in goals or []:
        try:
            ts.goal(g)  # an unknown goal is a clear error before anything runs
        except ModelError as e:
            raise InputError(str(e), field="--goal") from None
    extra: list[str] = []
    if goal_atoms:
        ts, extra = with_goals(ts, goal_atoms)
    if out is not None:  # before the robot moves: each goal's images go into a folder of its name
        out = check_output_dir(out, force=force, own=("run.json", *ts.goal_names))
    reg = PluginRegistry(entry_points=entry_points)
    try:
        reg.get("planner", planner)  # an unknown planner too (the registry says what is installed)
    except PluginError as e:
        raise InputError(e.message, field="--planner") from None
    bt_planner = None if planner == "auto" else reg.create("planner", planner)
    types = {}
    for t in sorted({a.policy.type for a in system.actions}):
        types[t] = reg.create("policy", t, **dict(policy_options or {}))
    sim = reg.create("simulator", simulator, **dict(simulator_options or {}))
    results = []
    try:
        for g in (goals or []) + extra if (goals or extra) else list(ts.goal_names):
            try:
                sim.load(ts, seed=seed)
            except UnrealizableState as e:  # the scene of this seed: the user's error, no traceback
                raise e.init_error(simulator, str(taskset_path), f"laid out with --seed {seed}") from None
            results.append(deploy(ts, system, g, sim=sim, policy_types=types, seed=seed, disturb=disturb,
                                  frames=frames, planner=bt_planner, plan_time=plan_time))
    finally:
        sim.close()
    report = {"taskset": ts.name, "system": str(system_path), "seed": seed, "disturb": disturb,
              "planner": planner, "goals": []}
    for r in results:
        entry = r.to_dict({name: f"{r.goal}/{name}.png" for name, png in r.images.items() if png and out})
        if r.goal in extra:
            entry["atoms"] = format_atoms(ts.goal(r.goal))
        report["goals"].append(entry)
    report["success_rate"] = round(sum(r.success for r in results) / len(results), 4) if results else 0.0
    if out is not None:  # staged, run.json last: the images and the report, or nothing new
        with staged(out, last=("run.json",)) as (stage, _):
            for r in results:
                for name, png in r.images.items():
                    if png:
                        write_atomic(stage / r.goal / f"{name}.png", png)
            write_atomic(stage / "run.json", json.dumps(report, indent=2) + "\n")
    return report
