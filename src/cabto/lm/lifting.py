"""Atoms over an action's parameters: lifting observed atoms to a skill's parameters, binding
them back to objects, a fixed order for sets of atoms, and the names learned actions get."""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence

from cabto.core.atoms import Atom


def atom_key(atoms: Iterable[Atom]) -> tuple[str, ...]:
    """A set of atoms in a fixed order. (A frozenset's repr follows string hashing, which differs
    between processes: sorting by it made runs depend on PYTHONHASHSEED.)"""
    return tuple(sorted(map(str, atoms)))


def camel(name: str) -> str:
    """``put_in`` -> ``PutIn``."""
    return "".join(p[:1].upper() + p[1:] for p in re.split(r"[_\-\s]+", name) if p)


def lift(atoms: Iterable[Atom], binding: dict[str, str]) -> frozenset[Atom]:
    """The atoms over the objects of ``binding`` (object -> parameter), with the parameters substituted."""
    return frozenset(Atom(a.predicate, tuple(binding[x] for x in a.args)) for a in atoms
                     if all(x in binding for x in a.args))


def bind_atoms(atoms: Iterable[Atom], params: Sequence[str], args: Sequence[str]) -> frozenset[Atom]:
    m = dict(zip(params, args))
    return frozenset(a.substitute(m) for a in atoms)


def most_related(args: Sequence[str], starts: list[frozenset[Atom]]) -> list[frozenset[Atom]]:
    """The starts that relate the most of ``args``, and of those the ones relating most of them in
    one atom: a book in the fridge (``In(book, fridge)``), for taking the book out of the fridge,
    rather than the fridge closed and the book on the table."""
    def key(r):
        return (len(set(args) & {x for a in r for x in a.args}), max((len(set(args) & set(a.args)) for a in r), default=0))
    best = max(map(key, starts), default=None)
    return [r for r in starts if key(r) == best]
