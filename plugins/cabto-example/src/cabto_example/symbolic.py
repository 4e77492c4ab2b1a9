"""A symbolic world: actions are executed by a PDDL domain's semantics.

The domain plays the part of "the real robot": its actions are the skills,
and what they really do is their PDDL effects. A model proposer that learns
from this simulator has to discover those effects; a model checked here is
consistent exactly when it agrees with the domain. Useful for fast tests of
the grounding loop, with no physics.
"""

from __future__ import annotations

import random
from collections import deque
from pathlib import Path
from typing import Iterator, Sequence

from cabto.core import Atom, PolicyRef
from cabto.core.actions import ActionSchema
from cabto.errors import InputError
from cabto.plugins import (
    LMBackend,
    PolicyFailure,
    PolicyType,
    Simulator,
    Skill,
    UnrealizableState,
)
from cabto.plugins.interfaces import check_state_vocabulary


def load_world_domain(taskset, domain: str | Path | None) -> tuple[ActionSchema, ...]:
    """The action schemas of ``domain`` (default: the task set's built-in reference domain)."""
    from cabto.io.pddl import bind_to_taskset, load_domain
    from cabto.io.taskset import reference_domain_path

    path = Path(domain) if domain is not None else reference_domain_path(taskset.name)
    if path is None:
        raise InputError(f"the symbolic simulator needs a PDDL domain for task set {taskset.name!r}: "
                         "give the option domain=PATH")
    return bind_to_taskset(load_domain(path), taskset, file=str(path)).schemas


class SymbolicSimulator(Simulator):
    """A world whose state is a set of atoms and whose skills are a PDDL domain's actions."""

    capabilities = frozenset({"symbolic"})

    def __init__(self, domain: str | Path | None = None, max_states: int = 20000):
        self._domain_path = domain
        self._max_states = max_states
        self._state: frozenset[Atom] = frozenset()
        self._steps = 0
        self._reachable: list[frozenset[Atom]] | None = None

    def load(self, taskset, seed: int = 0) -> None:
        self.taskset = taskset
        self.schemas = {s.name: s for s in load_world_domain(taskset, self._domain_path)}
        self._types = {o.name: o.type for o in taskset.objects}
        self._state = taskset.init
        self._steps = 0
        self._reachable = None

    def observable_predicates(self) -> frozenset[str]:
        return frozenset(p.name for p in self.taskset.predicates)

    def reset(self, state: frozenset[Atom]) -> None:
        check_state_vocabulary(self.taskset, state)
        self._state = frozenset(state)

    def _reachable_states(self) -> list[frozenset[Atom]]:
        """States reachable from the task set's init, breadth first, up to ``max_states``."""
        if self._reachable is None:
            from cabto.planning.instantiate import instantiate as ground

            gp = ground(self.taskset.domain(self.schemas.values()), self.taskset.tasks()[0])
            seen = {self.taskset.init}
            order = [self.taskset.init]
            queue = deque(order)
            while queue and len(order) < self._max_states:
                s = queue.popleft()
                for a in gp.actions:
                    if a.applicable(s):
                        t = a.apply(s)
                        if t not in seen:
                            seen.add(t)
                            order.append(t)
                            queue.append(t)
            self._reachable = order
        return self._reachable

    def sample_state(self, required: frozenset[Atom], rng: random.Random) -> frozenset[Atom]:
        matching = [s for s in self._reachable_states() if required <= s]
        if not matching:
            raise UnrealizableState("no state reachable from the initial state has these atoms",
                                    sorted(required))
        return rng.choice(matching)

    def observe(self) -> frozenset[Atom]:
        return self._state

    def render(self, width: int = 320, height: int = 240) -> bytes:
        return b""

    @property
    def steps(self) -> int:
        return self._steps

    def close(self) -> None:
        self._reachable = None

    def apply(self, action: str, args: Sequence[str]) -> None:
        """Execute the domain's action ``action`` on ``args``: the world's true semantics."""
        schema = self.schemas.get(action)
        if schema is None:
            raise PolicyFailure(f"the world has no action {action!r}")
        if len(args) != len(schema.parameters):
            raise PolicyFailure(f"{action} takes {len(schema.parameters)} objects, got {len(args)}")
        for p, a in zip(schema.parameters, args):
            if a not in self._types or not self.taskset.types.is_subtype(self._types[a], p.type):
                raise PolicyFailure(f"{action}: {a!r} is not a {p.type}")
        ground = schema.ground(list(args))
        if not ground.applicable(self._state):
            missing = ", ".join(str(x) for x in sorted(ground.pre - self._state))
            raise PolicyFailure(f"{ground.name} cannot run here: {missing} do not hold")
        self._state = ground.apply(self._state)
        self._steps += 1


class DomainActionPolicyType(PolicyType):
    """One skill per action of the world's domain; executing it applies that action."""

    requires = frozenset({"symbolic"})

    def __init__(self, domain: str | Path | None = None):
        self._domain_path = domain

    def skills(self, taskset) -> list[Skill]:
        return [Skill(s.name, s.parameters, s.description or f"{s.name} {' '.join(map(str, s.parameters))}")
                for s in load_world_domain(taskset, self._domain_path)]

    def sample(self, skill: Skill, rng: random.Random, feedback=()) -> PolicyRef:
        return PolicyRef("domain-action", skill.name, skill.defaults())

    def execute(self, sim: Simulator, policy: PolicyRef, args: tuple[str, ...],
                max_steps: int) -> Iterator[int]:
        if not isinstance(sim, SymbolicSimulator):
            raise PolicyFailure("domain-action policies run only in the symbolic simulator")
        if max_steps < 1:
            raise PolicyFailure("step budget exhausted")
        sim.apply(policy.skill, args)
        yield 1


class PddlOracleBackend(LMBackend):
    """An 'LM' that knows the answer: it proposes the actions of a PDDL domain."""

    def __init__(self, domain: str | Path | None = None):
        self._domain_path = domain

    def propose_models(self, request) -> list[ActionSchema]:
        wanted = {s.name for s in request.skills}
        return [s for s in load_world_domain(request.taskset, self._domain_path) if s.name in wanted]

    def sample_policy(self, request):
        return None

    def refine_model(self, request):
        return None
