"""Disturbances: the world changed by hand between two actions, to test a BT's reactivity."""

from __future__ import annotations

import random

from cabto.core.actions import GroundAction
from cabto.core.atoms import Atom
from cabto.deploy.environment import SimulatedEnvironment
from cabto.plugins.interfaces import UnrealizableState


def disturb_world(sim, world: SimulatedEnvironment, last: GroundAction, rng: random.Random, movable: list[str],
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
