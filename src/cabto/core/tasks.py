"""Domains (vocabulary + action schemas), tasks and task sets."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from enum import Enum
from functools import cached_property
from types import MappingProxyType
from typing import Any
from collections.abc import Iterable, Mapping

from cabto.core.actions import ActionSchema
from cabto.core.atoms import NAME_RE, Atom
from cabto.core.types import Object, Predicate, TypeHierarchy
from cabto.core.vocabulary import Vocabulary
from cabto.errors import ModelError


class Platform(str, Enum):
    """The robot platform a task set is written for."""

    SINGLE_ARM = "single-arm"
    DUAL_ARM = "dual-arm"
    MOBILE = "mobile"


@dataclass(frozen=True, eq=False)
class Domain:
    """A planning domain: types, predicates, constants and action schemas.

    Equality ignores declaration order (PDDL gives it no meaning).
    """

    name: str
    types: TypeHierarchy
    predicates: tuple[Predicate, ...]
    schemas: tuple[ActionSchema, ...] = ()
    constants: tuple[Object, ...] = ()

    def __post_init__(self) -> None:
        names = [s.name for s in self.schemas]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise ModelError(f"action {sorted(dup)[0]!r} is defined twice")

    def _key(self) -> tuple[str, TypeHierarchy, frozenset[Predicate], frozenset[ActionSchema], frozenset[Object]]:
        return (self.name, self.types, frozenset(self.predicates), frozenset(self.schemas),
                frozenset(self.constants))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Domain) and self._key() == other._key()

    def __hash__(self) -> int:
        return hash(self._key())

    @cached_property
    def vocabulary(self) -> Vocabulary:
        return Vocabulary(self.types, self.predicates, self.constants)

    @cached_property
    def schema_map(self) -> dict[str, ActionSchema]:
        return {s.name: s for s in self.schemas}

    @property
    def uses_negative_preconditions(self) -> bool:
        return any(s.neg_pre for s in self.schemas)

    @property
    def uses_costs(self) -> bool:
        return any(s.cost != 1.0 for s in self.schemas)

    def validate(self) -> Domain:
        vocab = self.vocabulary
        for s in self.schemas:
            s.validate(vocab)
        return self


def _check_ground(vocab: Vocabulary, atoms: Iterable[Atom], where: str) -> None:
    for a in sorted(atoms):
        vocab.check_atom(a, where)


@dataclass(frozen=True, eq=False)
class Task:
    """A planning task: objects, an initial state, and a goal conjunction.

    Equality ignores the order of the objects.
    """

    name: str
    objects: tuple[Object, ...]
    init: frozenset[Atom]
    goal: frozenset[Atom]

    def _key(self) -> tuple[str, frozenset[Object], frozenset[Atom], frozenset[Atom]]:
        return (self.name, frozenset(self.objects), self.init, self.goal)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Task) and self._key() == other._key()

    def __hash__(self) -> int:
        return hash(self._key())

    def validate(self, domain: Domain) -> Task:
        vocab = domain.vocabulary.with_objects(self.objects)
        _check_ground(vocab, self.init, f"task {self.name!r} init")
        _check_ground(vocab, self.goal, f"task {self.name!r} goal")
        return self


def _freeze(value: Any) -> Any:
    if isinstance(value, Mapping):
        return MappingProxyType({k: _freeze(v) for k, v in value.items()})
    if isinstance(value, (list, tuple)):
        return tuple(_freeze(v) for v in value)
    return value


def _thaw(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {k: _thaw(v) for k, v in value.items()}
    if isinstance(value, tuple):
        return [_thaw(v) for v in value]
    return value


@dataclass(frozen=True)
class TaskSet:
    """A task set P: shared objects and initial state, and named goals.

    Every goal of a task set is a task over the same objects and initial state
    (e.g. the paper's easy / medium / hard goals).
    """

    name: str
    types: TypeHierarchy
    predicates: tuple[Predicate, ...]
    objects: tuple[Object, ...]
    init: frozenset[Atom]
    goals: tuple[tuple[str, frozenset[Atom]], ...]
    platform: Platform = Platform.SINGLE_ARM
    description: str = field(default="", compare=False)
    scene: Mapping[str, Any] = field(default_factory=dict, compare=False, hash=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "scene", _freeze(self.scene))

    @cached_property
    def vocabulary(self) -> Vocabulary:
        return Vocabulary(self.types, self.predicates, self.objects)

    @property
    def goal_names(self) -> tuple[str, ...]:
        return tuple(n for n, _ in self.goals)

    def goal(self, name: str) -> frozenset[Atom]:
        for n, g in self.goals:
            if n == name:
                return g
        raise ModelError(f"task set {self.name!r} has no goal {name!r} (goals: {', '.join(self.goal_names)})")

    def task(self, goal_name: str) -> Task:
        return Task(goal_name, self.objects, self.init, self.goal(goal_name))

    def tasks(self) -> list[Task]:
        return [self.task(n) for n in self.goal_names]

    def scene_dict(self) -> dict[str, Any]:
        thawed: dict[str, Any] = _thaw(self.scene)
        return thawed

    def scene_json(self) -> str:
        return json.dumps(self.scene_dict(), sort_keys=True)

    def validate(self) -> TaskSet:
        if not NAME_RE.match(self.name):
            raise ModelError(f"task set name {self.name!r} is not a valid name")
        vocab = self.vocabulary  # checks predicates and objects
        if not self.goals:
            raise ModelError(f"task set {self.name!r} has no goals")
        seen: set[str] = set()
        _check_ground(vocab, self.init, "init")
        for n, g in self.goals:
            if not NAME_RE.match(n):
                raise ModelError(f"goal name {n!r} is not a valid name")
            if n in seen:
                raise ModelError(f"goal {n!r} is defined twice")
            seen.add(n)
            if not g:
                raise ModelError(f"goal {n!r} is empty")
            _check_ground(vocab, g, f"goal {n!r}")
        return self

    def domain(self, schemas: Iterable[ActionSchema] = (), name: str | None = None) -> Domain:
        """A domain over this task set's vocabulary.

        Objects that the schemas mention by name become the domain's constants.
        """
        schemas = tuple(schemas)
        used: set[str] = set()
        for s in schemas:
            for a in s.pre | s.add | s.delete | s.neg_pre:
                used.update(x for x in a.args if not x.startswith("?"))
        constants = tuple(o for o in self.objects if o.name in used)
        return Domain(name or self.name, self.types, self.predicates, schemas, constants)
