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
from cabto.errors import CabtoError, InputError
from cabto.io.system_file import load_system
from cabto.plugins.interfaces import Simulator, UnrealizableState

def plan_goal(domain, task, full: bool = True, exclude: frozenset[str] = frozenset()):
    """The reactive BT of ``task`` over the grounded models, by the default planner (``auto``);
    ``exclude``: ground actions given up on."""
    from dataclasses import replace

    from cabto.planning.auto import plan_auto
    from cabto.planning.instantiate import instantiate

    problem = instantiate(domain, task, distinct=True)
    if exclude:
        problem = replace(problem, actions=tuple(a for a in problem.actions if a.name not in exclude))
    return plan_auto(domain, task, problem=problem, output="full" if full else "chain", max_expanded=200_000,
                     time_limit=60)


def deploy(taskset, system: BTSystem, goal: str, *, sim, policy_types: dict[str, Any], seed: int = 0,
           disturb: bool = False, max_ticks: int = 20_000, max_steps: int = 6000, max_replans: int = 3,
           frames: bool = True, full_tree: bool = True) -> GoalRun:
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
    plan = plan_goal(domain, taskset.task(goal), full_tree)
    if not plan.solved:
        run.reason = f"no BT: planning {plan.status.value}"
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
                     frozenset(run.excluded))
        if not plan.solved:
            run.reason = f"replanning from the observed state: {plan.status.value}"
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
              entry_points: bool = True, frames: bool = True) -> dict:
    """``cabto run``: deploy each goal; write ``run.json`` and the images to ``out``; return the report."""
    from cabto.io.files import write_atomic
    from cabto.io.taskset import load_taskset
    from cabto.plugins.registry import PluginRegistry

    ts = load_taskset(taskset_path)
    _, system = load_system(system_path, ts)
    if not system.actions:
        raise InputError("the system has no actions (was the grounding incomplete?)", file=str(system_path))
    for g in goals or []:
        ts.goal(g)  # an unknown goal is a clear error before anything runs
    reg = PluginRegistry(entry_points=entry_points)
    types = {}
    for t in sorted({a.policy.type for a in system.actions}):
        types[t] = reg.create("policy", t, **dict(policy_options or {}))
    sim = reg.create("simulator", simulator, **dict(simulator_options or {}))
    results = []
    try:
        for g in goals or list(ts.goal_names):
            sim.load(ts, seed=seed)
            results.append(deploy(ts, system, g, sim=sim, policy_types=types, seed=seed, disturb=disturb,
                                  frames=frames))
    finally:
        sim.close()
    report = {"taskset": ts.name, "system": str(system_path), "seed": seed, "disturb": disturb, "goals": []}
    for r in results:
        paths = {}
        if out is not None:
            for name, png in r.images.items():
                if png:
                    rel = f"{r.goal}/{name}.png"
                    write_atomic(Path(out) / rel, png)
                    paths[name] = rel
        report["goals"].append(r.to_dict(paths))
    report["success_rate"] = round(sum(r.success for r in results) / len(results), 4) if results else 0.0
    if out is not None:
        write_atomic(Path(out) / "run.json", json.dumps(report, indent=2) + "\n")
    return report
