"""Behavior-tree nodes (immutable) and symbolic ticking.

- ``Condition(atoms)`` returns SUCCESS when every atom holds, else FAILURE.
- ``Action(action)`` returns RUNNING when its preconditions hold (the caller
  then applies it: one tick, one action step), else FAILURE.
- ``Sequence`` / ``Fallback`` are reactive (BehaviorTree.CPP's
  ReactiveSequence / ReactiveFallback): every tick starts at the first child,
  so a condition that changes pre-empts the running branch.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from collections.abc import Iterator

from cabto.core import Atom, GroundAction


class Status(str, Enum):
    SUCCESS = "SUCCESS"
    FAILURE = "FAILURE"
    RUNNING = "RUNNING"


@dataclass(frozen=True, slots=True)
class Condition:
    atoms: frozenset[Atom]

    def __str__(self) -> str:
        return " & ".join(str(a) for a in sorted(self.atoms)) or "True"


@dataclass(frozen=True, slots=True)
class Action:
    action: GroundAction

    def __str__(self) -> str:
        return self.action.name


@dataclass(frozen=True, slots=True)
class Sequence:
    children: tuple[Node, ...]


@dataclass(frozen=True, slots=True)
class Fallback:
    children: tuple[Node, ...]


Node = Condition | Action | Sequence | Fallback


def tick(node: Node, state: frozenset[Atom]) -> tuple[Status, GroundAction | None]:
    """Tick ``node`` once in ``state``; return the status and the running action, if any."""
    if isinstance(node, Condition):
        return (Status.SUCCESS if node.atoms <= state else Status.FAILURE), None
    if isinstance(node, Action):
        return (Status.RUNNING, node.action) if node.action.applicable(state) else (Status.FAILURE, None)
    if isinstance(node, Sequence):
        for c in node.children:
            st, a = tick(c, state)
            if st is not Status.SUCCESS:
                return st, a
        return Status.SUCCESS, None
    for c in node.children:  # Fallback
        st, a = tick(c, state)
        if st is not Status.FAILURE:
            return st, a
    return Status.FAILURE, None


@dataclass(frozen=True, slots=True)
class Execution:
    status: Status
    state: frozenset[Atom]
    actions: tuple[GroundAction, ...]


def execute(tree: Node, state: frozenset[Atom], max_ticks: int = 10_000) -> Execution:
    """Tick until SUCCESS or FAILURE, applying each running action's STRIPS effects."""
    done: list[GroundAction] = []
    for _ in range(max_ticks):
        st, a = tick(tree, state)
        if st is not Status.RUNNING:
            return Execution(st, state, tuple(done))
        assert a is not None
        state = a.apply(state)
        done.append(a)
    return Execution(Status.RUNNING, state, tuple(done))


def walk(node: Node) -> Iterator[Node]:
    yield node
    if isinstance(node, (Sequence, Fallback)):
        for c in node.children:
            yield from walk(c)


def size(node: Node) -> int:
    return sum(1 for _ in walk(node))
