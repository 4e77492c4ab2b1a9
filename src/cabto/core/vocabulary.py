"""The vocabulary that atoms, schemas and tasks are checked against."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from collections.abc import Iterable

from cabto.core.atoms import NAME_RE, Atom
from cabto.core.types import Object, Parameter, Predicate, TypeHierarchy
from cabto.errors import ModelError


@dataclass(frozen=True)
class Vocabulary:
    """Types, predicates and the objects (or domain constants) that may be named."""

    types: TypeHierarchy
    predicates: tuple[Predicate, ...]
    objects: tuple[Object, ...] = ()

    def __post_init__(self) -> None:
        seen: set[str] = set()
        for p in self.predicates:
            if not NAME_RE.match(p.name):
                raise ModelError(f"predicate {p.name!r}: not a valid name")
            if p.name in seen:
                raise ModelError(f"predicate {p.name!r} is declared twice")
            seen.add(p.name)
            for prm in p.params:
                if prm.type not in self.types:
                    raise ModelError(f"predicate {p.name!r}: argument type {prm.type!r} is not declared")
        seen_o: set[str] = set()
        for o in self.objects:
            if not NAME_RE.match(o.name):
                raise ModelError(f"object {o.name!r}: not a valid name")
            if o.name in seen_o:
                raise ModelError(f"object {o.name!r} is declared twice")
            seen_o.add(o.name)
            if o.type not in self.types:
                raise ModelError(f"object {o.name!r}: type {o.type!r} is not declared")

    @cached_property
    def predicate_map(self) -> dict[str, Predicate]:
        return {p.name: p for p in self.predicates}

    @cached_property
    def object_map(self) -> dict[str, Object]:
        return {o.name: o for o in self.objects}

    def with_objects(self, objects: Iterable[Object]) -> Vocabulary:
        merged = dict(self.object_map)
        for o in objects:
            if o.name in merged and merged[o.name].type != o.type:
                raise ModelError(
                    f"object {o.name!r} is declared as {o.type!r} and as {merged[o.name].type!r}"
                )
            merged[o.name] = o
        return Vocabulary(self.types, self.predicates, tuple(merged.values()))

    def invalid_atoms(self, atoms: Iterable[Atom], where: str = "state") -> list[tuple[Atom, str]]:
        """The atoms (ground, in sorted order) that ``check_atom`` rejects, each with its reason."""
        out = []
        for a in sorted(atoms):
            try:
                self.check_atom(a, where)
            except ModelError as e:
                out.append((a, str(e)))
        return out

    def check_atom(
        self,
        atom: Atom,
        where: str,
        params: dict[str, Parameter] | None = None,
    ) -> None:
        """Check an atom's predicate, arity and argument types.

        ``params`` are the parameters in scope (for a lifted atom); ``where``
        names the schema, goal or state the atom belongs to, for the message.
        """
        pred = self.predicate_map.get(atom.predicate)
        if pred is None:
            raise ModelError(f"{where}: atom {atom}: undeclared predicate {atom.predicate!r}")
        if len(atom.args) != pred.arity:
            raise ModelError(
                f"{where}: atom {atom}: {atom.predicate} takes {pred.arity} argument(s) "
                f"({', '.join(pred.types) or 'none'}), got {len(atom.args)}"
            )
        for arg, expected in zip(atom.args, pred.types):
            if arg.startswith("?"):
                if params is None or arg not in params:
                    raise ModelError(f"{where}: atom {atom}: {arg!r} is not a parameter of the schema")
                actual = params[arg].type
            else:
                obj = self.object_map.get(arg)
                if obj is None:
                    raise ModelError(f"{where}: atom {atom}: unknown object {arg!r}")
                actual = obj.type
            if not self.types.is_subtype(actual, expected):
                raise ModelError(
                    f"{where}: atom {atom}: argument {arg!r} has type {actual!r}, "
                    f"but {atom.predicate} expects {expected!r} there"
                )
