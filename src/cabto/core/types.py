"""Types with a hierarchy, objects, parameters and predicates."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from collections.abc import Iterable, Mapping

from cabto.errors import ModelError

#: The root of every type hierarchy, as in PDDL. It is never declared explicitly.
ROOT_TYPE = "object"


@dataclass(frozen=True)
class TypeHierarchy:
    """A forest of named types under :data:`ROOT_TYPE`.

    ``parents`` maps each declared type to its parent; declaration order is kept
    (it is the order files are written in) but does not take part in equality.
    """

    parents: tuple[tuple[str, str], ...] = ()

    def __post_init__(self) -> None:
        seen: dict[str, str] = {}
        for name, parent in self.parents:
            if name == ROOT_TYPE:
                raise ModelError(f"type {ROOT_TYPE!r} is the implicit root and cannot be declared")
            if name in seen:
                raise ModelError(f"type {name!r} is declared twice")
            seen[name] = parent
        for name, parent in seen.items():
            if parent != ROOT_TYPE and parent not in seen:
                raise ModelError(f"type {name!r}: parent type {parent!r} is not declared")
        for name in seen:  # cycles
            cur, steps = name, 0
            while cur != ROOT_TYPE:
                cur = seen[cur]
                steps += 1
                if steps > len(seen):
                    raise ModelError(f"type {name!r}: the type hierarchy has a cycle")

    @classmethod
    def from_mapping(cls, parents: Mapping[str, str | None]) -> TypeHierarchy:
        return cls(tuple((n, p or ROOT_TYPE) for n, p in parents.items()))

    @cached_property
    def _map(self) -> dict[str, str]:
        return dict(self.parents)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, TypeHierarchy) and self._map == other._map

    def __hash__(self) -> int:
        return hash(frozenset(self.parents))

    def __contains__(self, name: str) -> bool:
        return name == ROOT_TYPE or name in self._map

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(n for n, _ in self.parents)

    def parent(self, name: str) -> str | None:
        return None if name == ROOT_TYPE else self._map[name]

    def ancestors(self, name: str) -> tuple[str, ...]:
        """``name`` and every type above it, ending with the root."""
        out = [name]
        while name != ROOT_TYPE:
            name = self._map[name]
            out.append(name)
        return tuple(out)

    def is_subtype(self, sub: str, sup: str) -> bool:
        return sup == ROOT_TYPE or sup in self.ancestors(sub)


@dataclass(frozen=True, slots=True, order=True)
class Object:
    """A named object of a type; the description is for people and LM prompts."""

    name: str
    type: str = ROOT_TYPE
    description: str = field(default="", compare=False)


@dataclass(frozen=True, slots=True)
class Parameter:
    """A typed parameter of a predicate or an action schema, e.g. ``?x - block``."""

    name: str
    type: str = ROOT_TYPE

    def __str__(self) -> str:
        return f"{self.name} - {self.type}"


@dataclass(frozen=True, slots=True)
class Predicate:
    """A predicate with typed arguments and a one-line meaning."""

    name: str
    params: tuple[Parameter, ...] = ()
    meaning: str = field(default="", compare=False)

    @property
    def arity(self) -> int:
        return len(self.params)

    @property
    def types(self) -> tuple[str, ...]:
        return tuple(p.type for p in self.params)

    def signature(self) -> str:
        return f"{self.name}({', '.join(self.types)})"


def default_param_names(n: int) -> tuple[str, ...]:
    return tuple(f"?x{i}" for i in range(1, n + 1)) if n > 1 else (("?x",) if n == 1 else ())


def make_predicate(name: str, types: Iterable[str], meaning: str = "") -> Predicate:
    types = tuple(types)
    return Predicate(
        name, tuple(Parameter(n, t) for n, t in zip(default_param_names(len(types)), types)), meaning
    )
