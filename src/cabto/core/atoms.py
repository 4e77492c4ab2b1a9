"""Atoms: a predicate applied to arguments, e.g. ``On(a, table)``.

An argument that starts with ``?`` is a parameter of an action schema; any
other argument names an object (a constant when it appears in a schema).
Atoms are immutable and hashable; states and conditions are frozensets of them.
"""

from __future__ import annotations

import re
from typing import NamedTuple
from collections.abc import Iterable, Mapping

from cabto.errors import ModelError

NAME_RE = re.compile(r"[A-Za-z][A-Za-z0-9_\-]*\Z")
_ATOM_RE = re.compile(r"\s*([A-Za-z][A-Za-z0-9_\-]*)\s*(?:\((.*)\))?\s*\Z", re.S)
_ARG_RE = re.compile(r"\??[A-Za-z][A-Za-z0-9_\-]*\Z")


class Atom(NamedTuple):
    """``predicate(args...)``; zero-arity atoms have ``args == ()``.

    A named tuple rather than a dataclass: hashing and comparing atoms is the inner loop of
    grounding, planning and learning, and a tuple does both in C (a dataclass's generated
    ``__hash__`` is a Python call: measured, BT Expansion on small random problems spent most of
    its time there).
    """

    predicate: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return f"{self.predicate}({', '.join(self.args)})"

    def __repr__(self) -> str:
        return f"Atom({self})"

    @property
    def is_ground(self) -> bool:
        return not any(a.startswith("?") for a in self.args)

    def substitute(self, binding: Mapping[str, str]) -> Atom:
        """Replace parameters by the objects ``binding`` maps them to."""
        return Atom(self.predicate, tuple(binding.get(a, a) for a in self.args))


def parse_atom(text: str) -> Atom:
    """Parse ``On(a, table)``, ``IsHandEmpty()`` or ``IsHandEmpty``.

    Raises ModelError with the offending text when it is not an atom.
    """
    if not isinstance(text, str):
        raise ModelError(f"expected an atom such as 'On(a, table)', got {type(text).__name__} {text!r}")
    if text.count("(") != text.count(")"):
        raise ModelError(
            f"{text!r}: unbalanced parentheses (in a YAML flow list [...] quote atoms that "
            "contain commas, e.g. [\"On(a, b)\"])"
        )
    m = _ATOM_RE.match(text)
    if not m:
        raise ModelError(f"{text!r} is not an atom; expected the form 'Predicate(arg1, arg2)'")
    name, inner = m.group(1), m.group(2)
    args: tuple[str, ...] = ()
    if inner is not None and inner.strip():
        parts = [p.strip() for p in inner.split(",")]
        for p in parts:
            if not _ARG_RE.match(p):
                raise ModelError(
                    f"{text!r}: argument {p!r} is not a name (letters, digits, '_' or '-', "
                    "starting with a letter; '?' first for a parameter)"
                )
        args = tuple(parts)
    return Atom(name, args)


def parse_atoms(texts: Iterable[str]) -> frozenset[Atom]:
    return frozenset(parse_atom(t) for t in texts)


def split_atoms(text: str) -> list[str]:
    """``"On(a, b), Clean(a) & IsHandEmpty"`` as its atoms' texts: atoms are separated by commas or
    ``&`` outside parentheses (the commas inside separate arguments)."""
    parts: list[str]
    cur: list[str]
    parts, depth, cur = [], 0, []
    for ch in text:
        depth += (ch == "(") - (ch == ")")
        if depth < 0:
            break
        if depth == 0 and ch in ",&":
            parts.append("".join(cur).strip())
            cur = []
        else:
            cur.append(ch)
    parts.append("".join(cur).strip())
    if depth != 0:
        raise ModelError(f"{text!r}: unbalanced parentheses")
    if any(not p for p in parts):
        raise ModelError(f"{text!r}: an empty atom (two separators in a row, or one at an end)")
    return parts


def format_atoms(atoms: Iterable[Atom]) -> list[str]:
    """Atoms as strings, in a canonical (sorted) order."""
    return [str(a) for a in sorted(atoms)]
