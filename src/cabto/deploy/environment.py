"""The environment a BT ticks in on the robot: conditions observed in the simulator, actions run as policies.

While an action runs, the atoms its model mentions keep their values from the action's start until
it finishes, so an action is not pre-empted by its own progress; any other change is a condition
change, seen at the next tick.
"""

from __future__ import annotations

import re
from typing import Any

from cabto.bt.nodes import Status
from cabto.core.actions import GroundAction
from cabto.core.atoms import Atom
from cabto.core.system import GroundedAction, policy_args
from cabto.deploy.records import GoalRun
from cabto.plugins.interfaces import PolicyFailure

#: An action that failed this many times from the same observed state is not tried again from it:
#: the run replans without it (a policy that fails before it moves would otherwise fail forever).
SAME_FAILURES = 2


class SimulatedEnvironment:
    """The environment the py_trees runtime ticks in (:class:`cabto.bt.runtime.Environment`), backed by a simulator."""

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
            self._compare(action)
            return Status.SUCCESS
        except PolicyFailure as e:
            self.run.failures.append(f"{action.name}: {e.reason}")
            key = (action.name, self._started_in)
            self.failed[key] = self.failed.get(key, 0) + 1
            self._finish()
            return Status.FAILURE
        self.refresh()
        return Status.RUNNING

    def _compare(self, action: GroundAction) -> None:
        """Record where the world after ``action`` differs from what its model said (the action did
        something other than its model: the figure that tells whether the models can be trusted)."""
        missing = sorted(action.add - self.observed)
        stale = sorted((action.delete - action.add) & self.observed)
        # and what changed that the model does not mention (a neighbour knocked off the table: the
        # run may fail much later, replanning with it gone, and this says where it went)
        others = [f"+{a}" for a in sorted(self.observed - self._started_in - action.add)] + \
                 [f"-{a}" for a in sorted(self._started_in - self.observed - action.delete)]
        if missing or stale or others:
            said = []
            if missing:
                said.append("expected but not observed: " + ", ".join(map(str, missing)))
            if stale:
                said.append("should have become false but still hold: " + ", ".join(map(str, stale)))
            if others:
                said.append("changed, though the model does not say so: " + ", ".join(others))
            self.run.deviations.append(f"{action.name}: {'; '.join(said)}")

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
        # what it changed that its model does not mention, by the time it was stopped (often why it
        # was: a neighbour knocked off the table)
        gone = [f"-{a}" for a in sorted(self._started_in - self.observed - action.delete - action.pre)]
        if gone:
            self.run.deviations.append(f"{action.name} (stopped): changed, though the model does not say so: "
                                       + ", ".join(gone))
