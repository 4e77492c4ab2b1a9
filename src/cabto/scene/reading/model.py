"""The reading's value types: what a predicate means, what an object is, what the reader is unsure of."""

from __future__ import annotations

from dataclasses import dataclass, replace
from enum import IntEnum
from types import MappingProxyType
from collections.abc import Mapping

from cabto.errors import InputError
from cabto.scene.english import COMPLEMENT
from cabto.scene.kind import Kind

#: Roles of one-argument predicates that are states of a fixture or a vessel.
STATE_ROLES = ("open", "closed", "switchedon", "switchedoff", "full", "halffull", "empty", "clear")
#: Roles by arity: what a predicate of that many arguments can mean.
ARITY_ROLES = {0: ("handempty",), 1: ("holding", "handempty", *STATE_ROLES), 2: ("on", "in", "holding", "beside")}


def roles_of_arity(arity: int) -> tuple[str, ...]:
    """The roles a predicate of ``arity`` arguments can have (none for three or more)."""
    return ARITY_ROLES.get(arity, ())
#: What each argument of a relation is, by role, in the canonical order.
PARTS = {"on": ("thing", "support"), "in": ("thing", "container"), "holding": ("arm", "thing")}
#: Words a declaration may use for each part (``role: {on: [support, thing]}``).
PART_WORDS = {"thing": {"thing", "figure", "item", "object", "what", "movable", "rester"},
              "support": {"support", "ground", "surface", "base", "where"},
              "container": {"container", "ground", "box", "where"},
              "arm": {"arm", "holder", "hand", "gripper", "robot"}}


class Confidence(IntEnum):
    """How sure the reader is: declared by the user, sure (words and structure agree, or the
    structure alone leaves no choice), likely (one of them, uncontradicted), a guess."""

    GUESS = 0
    LIKELY = 1
    SURE = 2
    DECLARED = 3

    def __str__(self) -> str:
        return self.name.lower()


@dataclass(frozen=True)
class PredicateReading:
    """What a predicate means: ``role`` (one of :data:`~cabto.scene.english.ROLES`, or None: a
    scene constant when only the initial state uses it, else unknown), ``support_first`` (an "on"
    or "in" relation that names the support or container first, a "holding" one that names the
    thing held first), ``negated`` (it holds exactly when the role does not), ``ability`` (a
    modal predicate's role: "the arm can grasp the jar" is a scene constant about holding)."""

    name: str
    role: str | None
    support_first: bool = False
    negated: bool = False
    confidence: Confidence = Confidence.GUESS
    evidence: tuple[str, ...] = ()
    ability: str | None = None
    declared: bool = False
    order_declared: bool = False  # a declaration that says which argument is which
    order_written: bool = False   # the words named neither argument: the order as written, a default
    source: str = ""              # a second reader that decided it (the LM's name), else the offline reader

    @property
    def effective(self) -> str | None:
        """The role the predicate observes directly: "not open" is closed; None where it is
        negated without an exact complement ("not empty": see :attr:`negated`)."""
        if self.role is None:
            return None
        if self.negated:
            return COMPLEMENT.get(self.role)
        return self.role

    def describe(self, arity: int = 2) -> str:
        """The reading in words: "on(support, thing)", "not open", "no physical role"."""
        if self.role is None:
            return "no physical role" + (f" (says what can be: {self.ability})" if self.ability else "")
        order = ""
        if self.role in PARTS and arity == 2:
            parts = PARTS[self.role][::-1] if self.support_first else PARTS[self.role]
            order = f"({', '.join(parts)})"
        return ("not " if self.negated else "") + self.role + order

    def yaml_line(self, arity: int) -> str:
        """The ``role:`` line that declares this reading."""
        if self.role is None:
            return "role: none"
        if self.role in PARTS and arity == 2:
            parts = PARTS[self.role][::-1] if self.support_first else PARTS[self.role]
            return f"role: {{{'not ' if self.negated else ''}{self.role}: [{', '.join(parts)}]}}"
        return f"role: {'not ' if self.negated else ''}{self.role}"


@dataclass(frozen=True)
class ObjectReading:
    """What an object is: its kind, a size class its words give (``small``, ``large``, or None),
    the evidence, how sure, and whether declared."""

    name: str
    kind: Kind
    size: str | None = None
    confidence: Confidence = Confidence.GUESS
    evidence: tuple[str, ...] = ()
    declared: bool = False
    source: str = ""  # a second reader that decided it (the LM's name), else the offline reader

    @property
    def why(self) -> str:
        return "; ".join(self.evidence)


@dataclass(frozen=True)
class Question:
    """Something the reader is unsure of: about which predicate or object, what it inferred and
    why, and the exact YAML line that settles it. ``blocking`` ones stop a run before simulation."""

    about: str          # "predicate Lit" / "object casket"
    field: str          # where the line goes: "predicates.Lit" / "objects.casket"
    inferred: str
    line: str
    blocking: bool = True

    def __str__(self) -> str:
        return f"{self.about}: {self.inferred}; to settle it, add `{self.line}` to {self.field}"


@dataclass(frozen=True, eq=False)
class SceneReading:
    """The reading of one task set (see the module docstring)."""

    taskset: str
    objects: Mapping[str, ObjectReading]
    predicates: Mapping[str, PredicateReading]
    questions: tuple[Question, ...] = ()

    @property
    def kinds(self) -> dict[str, Kind]:
        return {n: o.kind for n, o in self.objects.items()}

    @property
    def roles(self) -> dict[str, str]:
        """Each predicate's observed role (:attr:`PredicateReading.effective`), for those that have one."""
        return {n: r for n, p in self.predicates.items() if (r := p.effective) is not None}

    @property
    def negated(self) -> dict[str, str]:
        """The predicates that hold when a role does not and have no complement role ("not empty")."""
        return {n: p.role for n, p in self.predicates.items() if p.negated and p.role and p.effective is None}

    @property
    def support_first(self) -> frozenset[str]:
        """The relations whose arguments come the other way round: an "on" or "in" one that names the
        support or container first (``Supports(desk, book)``), a "holding" one the thing held first
        (``HeldBy(vial, claw)``). :func:`cabto.scene.orientation.canonical` turns them round."""
        return frozenset(n for n, p in self.predicates.items() if p.support_first and p.role in PARTS)

    def check(self, file: str | None = None) -> None:
        """Raise an :class:`~cabto.errors.InputError` for the first blocking question (naming all of
        them), before anything is built."""
        blocking = [q for q in self.questions if q.blocking]
        if blocking:
            q = blocking[0]
            more = f" (and {len(blocking) - 1} more: {'; '.join(str(b) for b in blocking[1:3])})" if len(blocking) > 1 else ""
            raise InputError(f"{q}{more}", file=file, field=q.field)

    def canonical(self) -> SceneReading:
        """This reading for the task set with its support-first relations turned round."""
        return replace(self, predicates=MappingProxyType({
            n: replace(p, support_first=False) if p.role in PARTS else p for n, p in self.predicates.items()}))
