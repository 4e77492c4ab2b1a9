"""The BT system Φ = ⟨C, A⟩ of the paper."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from collections.abc import Iterable
from typing import Any

from cabto.core.actions import ActionSchema
from cabto.core.atoms import Atom


@dataclass(frozen=True)
class PolicyRef:
    """A reference to a control policy: its policy type, skill and hyperparameters."""

    type: str
    skill: str
    params: tuple[tuple[str, Any], ...] = ()


_CALL_RE = re.compile(r"skill:\s*([A-Za-z][\w\-]*)\s*(?:\(([^)]*)\))?")


def policy_call(model: ActionSchema) -> tuple[str | None, tuple[str, ...]]:
    """The skill that realizes ``model`` and the arguments its policy takes, from the model's
    description ``skill: NAME`` or ``skill: NAME(?x, table, ?y)`` (parameters and constants); without
    an argument list the policy takes the model's parameters in order."""
    m = _CALL_RE.search(model.description or "")
    params = tuple(p.name for p in model.parameters)
    if not m:
        return None, params
    if m.group(2) is None:
        return m.group(1), params
    return m.group(1), tuple(a.strip() for a in m.group(2).split(",") if a.strip())


def policy_args(model: ActionSchema, args: Iterable[str]) -> tuple[str, ...]:
    """The policy's arguments for the model's parameters bound to ``args``."""
    binding = {p.name: a for p, a in zip(model.parameters, args)}
    return tuple(binding.get(a, a) for a in policy_call(model)[1])


@dataclass(frozen=True)
class GroundedAction:
    """An action a = ⟨h, π⟩: an action model paired with a control policy."""

    model: ActionSchema
    policy: PolicyRef
    consistency: float | None = field(default=None, compare=False)


@dataclass(frozen=True)
class BTSystem:
    """Condition nodes C and actions A. C is induced by the actions (Alg. 2, line 34)."""

    actions: tuple[GroundedAction, ...] = ()

    @property
    def condition_atoms(self) -> frozenset[Atom]:
        """Every lifted atom in a pre, add or del of an action model."""
        out: set[Atom] = set()
        for a in self.actions:
            out |= a.model.pre | a.model.add | a.model.delete | a.model.neg_pre
        return frozenset(out)

    @property
    def conditions(self) -> frozenset[str]:
        """The condition predicates (the paper's 'Conds')."""
        return frozenset(a.predicate for a in self.condition_atoms)

    @property
    def schemas(self) -> tuple[ActionSchema, ...]:
        return tuple(a.model for a in self.actions)
