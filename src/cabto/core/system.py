"""The BT system Φ = ⟨C, A⟩ of the paper."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from cabto.core.actions import ActionSchema
from cabto.core.atoms import Atom


@dataclass(frozen=True)
class PolicyRef:
    """A reference to a control policy: its policy type, skill and hyperparameters."""

    type: str
    skill: str
    params: tuple[tuple[str, Any], ...] = ()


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
