"""Deployment: tick a grounded system's BTs on the robot in simulation (the paper's Figure 4).

``deploy(taskset, system, goal)`` plans the goal's BT with BT Expansion over the grounded models,
builds the scene, and ticks the BT with py_trees (composites with ``memory=False``: reactive). Each
tick observes the world and advances the running action's policy by one step (one chunk the
policy yields). Conditions are read from what the simulator observes, so a change in the world
shows at the next tick and pre-empts the running action cleanly (its policy generator is closed:
a sandboxed program's worker is killed, budgets are restored).

While an action runs, the atoms its model mentions (preconditions, adds, deletes) keep their
values from the action's start until it finishes, so an action is not pre-empted by its own
progress: a pick whose object is grasped but not yet lifted, an opening whose hand is on the
handle (the hand is not empty meanwhile). Any other change is a condition change.

``disturb=True`` perturbs the world once, at a seeded moment between two actions: it undoes the
last action's effect (the robot holds again what it had just put down, an item is back where it
was picked from) or moves an object elsewhere, by resetting the simulator to the changed state.
The reactive BT then recovers; when no branch of the BT covers the state, the goal is replanned
from the observed state (at most ``max_replans`` times). The report counts both.
"""

from __future__ import annotations

import json
import random
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cabto.bt.nodes import Status
from cabto.core.actions import GroundAction
from cabto.core.atoms import Atom, format_atoms
from cabto.core.system import BTSystem, GroundedAction
from cabto.errors import CabtoError, InputError
from cabto.io.system_file import load_system  # noqa: F401  (re-exported: cabto run reads it)
from cabto.plugins.interfaces import PolicyFailure, UnrealizableState
from cabto.sim.check import policy_args

#: An action that failed this many times from the same observed state is not tried again from it:
#: the run replans without it (a policy that fails before it moves would otherwise fail forever).
SAME_FAILURES = 2


@dataclass
class Disturbance:
    tick: int
    kind: str  # "undo" or "move"
    what: str
    recovered: bool = False


@dataclass
class GoalRun:
    """What happened when one goal's BT ran on the robot."""

    goal: str
    success: bool
    reason: str = ""
    ticks: int = 0
    sim_seconds: float = 0.0
    wall_s: float = 0.0
    actions: list[str] = field(default_factory=list)  # completed, in order
    preempted: list[str] = field(default_factory=list)
    failures: list[str] = field(default_factory=list)
    replans: int = 0
    excluded: list[str] = field(default_factory=list)  # ground actions given up on (they kept failing)
    disturbances: list[Disturbance] = field(default_factory=list)
    final_state: list[str] = field(default_factory=list)
    images: dict[str, bytes] = field(default_factory=dict, repr=False)  # name -> PNG

    @property
    def recoveries(self) -> int:
        return sum(d.recovered for d in self.disturbances)

    def to_dict(self, image_paths: dict[str, str] | None = None) -> dict:
        return {"goal": self.goal, "success": self.success, "reason": self.reason, "ticks": self.ticks,
                "sim_seconds": round(self.sim_seconds, 3), "wall_s": round(self.wall_s, 3),
                "actions": self.actions, "preempted": self.preempted, "failures": self.failures,
                "replans": self.replans, "excluded": self.excluded, "recoveries": self.recoveries,
                "disturbances": [d.__dict__ for d in self.disturbances], "final_state": self.final_state,
                "images": image_paths or {}}


class SimWorld:
    """The py_trees runtime's world (:class:`cabto.bt.runtime.World`) backed by a simulator."""

    def __init__(self, sim, policy_types: dict[str, Any], actions: dict[str, GroundedAction], max_steps: int,
                 run: GoalRun, frames: bool = True):
        self.sim, self.pts, self.actions, self.max_steps, self.run = sim, policy_types, actions, max_steps, run
        self.frames = frames
        self.observed = sim.observe()
        self.running: GroundAction | None = None
        self._gen = None
        self._held: frozenset[Atom] = frozenset()  # the running action's effect atoms, frozen
        self._frozen: frozenset[Atom] = frozenset()
        self._started_in: frozenset[Atom] = frozenset()
        self.failed: dict[tuple[str, frozenset[Atom]], int] = {}  # (action, state it started in) -> failures
        self.stuck: str | None = None  # an action that keeps failing from the same state
        self.done: list[GroundAction] = []  # completed, in order (run.actions has their names)

    @property
    def state(self) -> frozenset[Atom]:
        if self.running is None:
            return self.observed
        return (self.observed - self._held) | self._frozen

    def refresh(self) -> None:
        self.observed = self.sim.observe()

    def step(self, action: GroundAction) -> Status:
        if self.running is not None and self.running != action:
            if any(name == action.name for name, _ in self.failed):
                # It has failed before: it does not get to interrupt the action the BT fell back
                # to (they would take turns, the other starting over each time, or a pour stopped
                # half way); it may run again once nothing is running.
                return Status.FAILURE
            self.preempt(self.running)
        if self.running is None:
            if self.failed.get((action.name, self.observed), 0) >= SAME_FAILURES:
                # Tried from this very state and failed each time: a policy that fails before
                # moving would fail again (forever), so the run replans without this action.
                self.stuck = action.name
                return Status.FAILURE
            ga = self.actions[action.schema]
            pt = self.pts[ga.policy.type]
            self._gen = pt.execute(self.sim, ga.policy, policy_args(ga.model, action.args), self.max_steps)
            self.running = action
            self._started_in = self.observed
            self._held = action.pre | action.add | action.delete
            self._frozen = self.observed & self._held
            if self.frames:
                safe = re.sub(r"[^A-Za-z0-9_]+", "-", action.name).strip("-")
                self.run.images[f"{len(self.run.images):02d}-{safe}"] = self.sim.render()
        try:
            next(self._gen)
        except StopIteration:
            self.run.actions.append(action.name)
            self.done.append(action)
            self._finish()
            return Status.SUCCESS
        except PolicyFailure as e:
            self.run.failures.append(f"{action.name}: {e.reason}")
            key = (action.name, self._started_in)
            self.failed[key] = self.failed.get(key, 0) + 1
            self._finish()
            return Status.FAILURE
        self.refresh()
        return Status.RUNNING

    def _finish(self) -> None:
        self.running, self._gen = None, None
        self._held = self._frozen = frozenset()
        self.refresh()

    def preempt(self, action: GroundAction) -> None:
        if self.running is None or self.running != action:
            return
        self._gen.close()  # GeneratorExit in the policy: its finally clauses clean up
        self.run.preempted.append(action.name)
        self._finish()


def _plan(domain, task, full: bool = True, exclude: frozenset[str] = frozenset()):
    from dataclasses import replace

    from cabto.planning.expansion import bt_expansion
    from cabto.planning.grounding import ground

    problem = ground(domain, task, distinct=True)
    if exclude:
        problem = replace(problem, actions=tuple(a for a in problem.actions if a.name not in exclude))
    return bt_expansion(problem, output="full" if full else "chain", max_expanded=200_000, time_limit=60)


def _disturb(sim, world: SimWorld, last: GroundAction, rng: random.Random, movable: list[str],
             init: frozenset[Atom], goal: frozenset[Atom]) -> tuple[str, str]:
    """Perturb the world, without achieving the goal for the robot; return (kind, description).

    *undo*: the last action's effects are reverted. *move*: an object the goal is about is put back
    where it was in the initial state (progress undone by hand), the other atoms kept where the
    scene allows."""
    state = world.observed
    kinds = ["undo", "move"]
    rng.shuffle(kinds)
    for kind in kinds:
        targets: list[tuple[frozenset[Atom], str]] = []
        if kind == "undo":
            target = (state - last.add) | (last.delete - last.add)
            targets.append((target, f"undid {last.name}"))
        else:
            objs = list(movable)
            rng.shuffle(objs)
            for o in objs:
                now = frozenset(a for a in state if o in a.args)
                then = frozenset(a for a in init if o in a.args)
                if then and now != then:
                    targets.append(((state - now) | then, f"moved {o} back: {', '.join(map(str, sorted(then)))}"))
        for target, what in targets:
            if target == state or goal <= target:
                continue
            for _ in range(2):
                try:
                    sim.reset(target)
                    changes = [f"+{a}" for a in sorted(target - state)] + [f"-{a}" for a in sorted(state - target)]
                    return kind, f"{what} ({', '.join(changes)})"
                except UnrealizableState as e:
                    # Atoms the change makes false (a place no longer empty) are left to the scene.
                    drop = frozenset(e.atoms) - (target - state)
                    if not drop:
                        break
                    target = target - drop
    return "none", "no disturbance could be realized here"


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
    plan = _plan(domain, taskset.task(goal), full_tree)
    if not plan.solved:
        run.reason = f"no BT: planning {plan.status.value}"
        return run
    actions = {a.model.name: a for a in system.actions}
    world = SimWorld(sim, policy_types, actions, max_steps, run, frames)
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
            kind, what = _disturb(sim, world, last, rng, movable, taskset.init, goal_atoms)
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

        plan = _plan(domain, Task(task.name, task.objects, world.observed, task.goal), full_tree,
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
    run.sim_seconds = (sim.steps - steps0) / getattr(getattr(sim, "world", None), "hz", 240)
    run.final_state = format_atoms(world.observed)
    run.images["after"] = sim.render()
    run.wall_s = time.perf_counter() - t0
    return run


def _start(sim, init: frozenset[Atom], seed: int) -> None:
    """The initial state, in a layout varied by ``seed`` where the simulator can vary it (objects
    nudged a little, the observed atoms unchanged)."""
    sim.reset(init)
    jitter = getattr(sim, "jitter", None)
    if jitter is not None:
        jitter(random.Random(f"start:{seed}"))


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
