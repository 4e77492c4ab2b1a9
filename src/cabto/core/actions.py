"""Lifted action schemas (action models) and ground actions.

An action model in the paper's sense is h = (pre, add, del). A schema carries it
over typed parameters; grounding substitutes objects for the parameters.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from collections.abc import Mapping, Sequence
from typing import Any

from cabto.core.atoms import NAME_RE, Atom, format_atoms, parse_atoms
from cabto.core.types import Parameter, TypeHierarchy
from cabto.core.vocabulary import Vocabulary
from cabto.errors import ModelError

_EMPTY: frozenset[Atom] = frozenset()


@dataclass(frozen=True)
class ActionSchema:
    """A lifted STRIPS action model with optional negative preconditions and cost."""

    name: str
    parameters: tuple[Parameter, ...] = ()
    pre: frozenset[Atom] = _EMPTY
    add: frozenset[Atom] = _EMPTY
    delete: frozenset[Atom] = _EMPTY
    neg_pre: frozenset[Atom] = _EMPTY
    cost: float = 1.0
    description: str = field(default="", compare=False)
    #: Pairs of parameters that must name different objects (PDDL ``(not (= ?a ?b))``).
    distinct: frozenset[tuple[str, str]] = frozenset()

    def validate(self, vocab: Vocabulary) -> None:
        """Raise ModelError naming this schema and the offending atom."""
        where = f"action {self.name!r}"
        if not NAME_RE.match(self.name):
            raise ModelError(f"{where}: not a valid name")
        params: dict[str, Parameter] = {}
        for p in self.parameters:
            if not p.name.startswith("?") or not NAME_RE.match(p.name[1:]):
                raise ModelError(f"{where}: parameter {p.name!r} must be '?' followed by a name")
            if p.name in params:
                raise ModelError(f"{where}: parameter {p.name!r} is declared twice")
            if not p.type:
                raise ModelError(f"{where}: parameter {p.name!r} has no type")
            if p.type not in vocab.types:
                raise ModelError(f"{where}: parameter {p.name!r}: type {p.type!r} is not declared")
            params[p.name] = p
        for part, atoms in (("pre", self.pre), ("add", self.add), ("del", self.delete), ("pre (negative)", self.neg_pre)):
            for atom in sorted(atoms):
                vocab.check_atom(atom, f"{where} {part}", params)
        both = self.add & self.delete
        if both:
            raise ModelError(
                f"{where}: atom {min(both)} is both added and deleted (add and del must be disjoint)"
            )
        for a, b in sorted(self.distinct):
            if a not in params or b not in params or a == b:
                raise ModelError(f"{where}: distinct parameters ({a}, {b}) must be two declared parameters")
        contradiction = self.pre & self.neg_pre
        if contradiction:
            raise ModelError(f"{where}: atom {min(contradiction)} is required both true and false")
        if not (self.cost >= 0):
            raise ModelError(f"{where}: cost must be a non-negative number, got {self.cost}")

    def ground(self, args: Sequence[str]) -> GroundAction:
        if len(args) != len(self.parameters):
            raise ModelError(f"action {self.name!r} takes {len(self.parameters)} argument(s), got {len(args)}")
        binding: Mapping[str, str] = {p.name: a for p, a in zip(self.parameters, args)}

        def sub(atoms: frozenset[Atom]) -> frozenset[Atom]:
            return frozenset(a.substitute(binding) for a in atoms)

        return GroundAction(
            self.name, tuple(args), sub(self.pre), sub(self.add), sub(self.delete), sub(self.neg_pre), self.cost
        )

    def signature(self) -> str:
        return f"{self.name}({', '.join(p.name for p in self.parameters)})"

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready form with atoms as canonical (sorted) strings."""
        out: dict[str, Any] = {"name": self.name, "parameters": [[p.name, p.type] for p in self.parameters],
               "pre": format_atoms(self.pre), "add": format_atoms(self.add), "del": format_atoms(self.delete)}
        if self.neg_pre:
            out["neg_pre"] = format_atoms(self.neg_pre)
        if self.cost != 1.0:
            out["cost"] = self.cost
        if self.description:
            out["description"] = self.description
        if self.distinct:
            out["distinct"] = [list(p) for p in sorted(self.distinct)]
        return out

    def with_distinct_parameters(self, types: TypeHierarchy) -> ActionSchema:
        """This schema with every pair of parameters whose types can hold the same object declared
        distinct: the semantics cabto's consistency check verifies a model under."""
        pairs = set(self.distinct)
        ps = self.parameters
        for i, a in enumerate(ps):
            for b in ps[i + 1:]:
                if types.is_subtype(a.type, b.type) or types.is_subtype(b.type, a.type):
                    pairs.add((a.name, b.name))
        return replace(self, distinct=frozenset(pairs))

    def binding_allowed(self, args: Sequence[str]) -> bool:
        """Whether ``args`` (in parameter order) respect the distinct pairs."""
        if not self.distinct:
            return True
        b = {p.name: a for p, a in zip(self.parameters, args)}
        return all(b[x] != b[y] for x, y in self.distinct)

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> ActionSchema:
        """The inverse of :meth:`to_dict`."""
        return cls(d["name"], tuple(Parameter(n, t) for n, t in d.get("parameters", ())),
                   parse_atoms(d.get("pre", ())), parse_atoms(d.get("add", ())), parse_atoms(d.get("del", ())),
                   parse_atoms(d.get("neg_pre", ())), float(d.get("cost", 1.0)), d.get("description", ""),
                   frozenset(tuple(p) for p in d.get("distinct", ())))


@dataclass(frozen=True, slots=True)
class GroundAction:
    """An action schema with objects for its parameters."""

    schema: str
    args: tuple[str, ...]
    pre: frozenset[Atom]
    add: frozenset[Atom]
    delete: frozenset[Atom]
    neg_pre: frozenset[Atom] = _EMPTY
    cost: float = 1.0

    @property
    def name(self) -> str:
        return f"{self.schema}({', '.join(self.args)})"

    def __str__(self) -> str:
        return self.name

    def applicable(self, state: frozenset[Atom]) -> bool:
        return self.pre <= state and not (self.neg_pre & state)

    def apply(self, state: frozenset[Atom]) -> frozenset[Atom]:
        """The STRIPS successor s ∪ add \\ del (Equation 1 of the paper)."""
        return (state - self.delete) | self.add
