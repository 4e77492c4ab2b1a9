"""Ticking cabto BTs in a runtime: py_trees adapters.

``to_py_trees(tree, world)`` builds a py_trees tree (composites with
``memory=False``, i.e. reactive) whose leaves read and act on ``world``:

- a condition leaf returns SUCCESS when its atoms hold in ``world.state``;
- an action leaf returns FAILURE when its preconditions do not hold, else asks
  ``world.step(action)`` and returns what it says (RUNNING while the policy
  runs, SUCCESS when done). It is told when it is pre-empted.

``SymbolicEnvironment`` applies STRIPS effects: one tick, one action.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol

from cabto.bt.nodes import Action, Condition, Fallback, Node, Sequence, Status
from cabto.core import Atom, GroundAction

if TYPE_CHECKING:  # pragma: no cover
    import py_trees


class Environment(Protocol):
    @property
    def state(self) -> frozenset[Atom]: ...

    def step(self, action: GroundAction) -> Status: ...

    def preempt(self, action: GroundAction) -> None: ...


class SymbolicEnvironment:
    """A world that executes actions by their action models."""

    def __init__(self, state: frozenset[Atom]):
        self.state = frozenset(state)
        self.executed: list[GroundAction] = []
        self.preempted: list[GroundAction] = []

    def step(self, action: GroundAction) -> Status:
        self.state = action.apply(self.state)
        self.executed.append(action)
        return Status.RUNNING

    def preempt(self, action: GroundAction) -> None:
        self.preempted.append(action)


def to_py_trees(tree: Node, world: Environment | None) -> py_trees.behaviour.Behaviour:
    import py_trees
    from py_trees.common import Status as S

    conv = {Status.SUCCESS: S.SUCCESS, Status.FAILURE: S.FAILURE, Status.RUNNING: S.RUNNING}

    class ConditionLeaf(py_trees.behaviour.Behaviour):
        def __init__(self, cond: Condition):
            super().__init__(name=str(cond))
            self.cond = cond

        def update(self) -> S:
            return S.SUCCESS if world is not None and self.cond.atoms <= world.state else S.FAILURE

    class ActionLeaf(py_trees.behaviour.Behaviour):
        def __init__(self, act: Action):
            super().__init__(name=str(act))
            self.action = act.action

        def update(self) -> S:
            if world is None or not self.action.applicable(world.state):
                return S.FAILURE
            return conv[world.step(self.action)]

        def terminate(self, new_status: S) -> None:
            if new_status == S.INVALID and world is not None and self.status == S.RUNNING:
                world.preempt(self.action)

    def rec(n: Node) -> py_trees.behaviour.Behaviour:
        if isinstance(n, Condition):
            return ConditionLeaf(n)
        if isinstance(n, Action):
            return ActionLeaf(n)
        kids = [rec(c) for c in n.children]
        if isinstance(n, Sequence):
            return py_trees.composites.Sequence(name="->", memory=False, children=kids)
        assert isinstance(n, Fallback)
        return py_trees.composites.Selector(name="?", memory=False, children=kids)

    return rec(tree)


def run_py_trees(tree: Node, world: Environment, max_ticks: int = 10_000) -> Status:
    """Tick the py_trees version of ``tree`` until it succeeds or fails."""
    from py_trees.common import Status as S

    root = to_py_trees(tree, world)
    for _ in range(max_ticks):
        root.tick_once()
        if root.status == S.SUCCESS:
            return Status.SUCCESS
        if root.status == S.FAILURE:
            return Status.FAILURE
    return Status.RUNNING
