"""What the atoms show, for the rules of the reading: the reading so far, and the structure of the
initial state and goals under it (placements, who holds, what is functional, what trades places)."""

from __future__ import annotations

from dataclasses import dataclass, field
from collections.abc import Iterable

from cabto.core.atoms import Atom
from cabto.core.tasks import TaskSet
from cabto.core.types import ROOT_TYPE
from cabto.scene import lexicon as L
from cabto.scene.english import Cue, split_name
from cabto.scene.kind import Kind
from cabto.scene.reading.model import ObjectReading, PredicateReading, Question


@dataclass
class Evidence:
    ts: TaskSet
    declared_kinds: dict[str, Kind]
    declared_roles: dict[str, PredicateReading]
    preds: dict[str, PredicateReading] = field(default_factory=dict)
    kinds: dict[str, ObjectReading] = field(default_factory=dict)
    cues: dict[str, Cue | None] = field(default_factory=dict)
    questions: list[Question] = field(default_factory=list)

    @property
    def states(self) -> list[frozenset[Atom]]:
        return [self.ts.init] + [g for _, g in self.ts.goals]

    def objects_of(self, type_name: str) -> list[str]:
        return [o.name for o in self.ts.objects if self.ts.types.is_subtype(o.type, type_name)]

    def role(self, name: str) -> str | None:
        p = self.preds.get(name)
        return p.effective if p else None

    def placements(self) -> list[tuple[int, str, str, str]]:
        """(state index, role, thing, support) of every "on"/"in" atom, and (i, "holding", thing,
        arm) of every two-argument holding atom, in the current reading's argument order."""
        out = []
        for i, st in enumerate(self.states):
            for a in st:
                p = self.preds.get(a.predicate)
                if p is None or p.negated or p.role not in ("on", "in", "holding") or len(a.args) != 2:
                    continue
                x, y = a.args[::-1] if p.support_first else a.args
                if p.role == "holding":
                    out.append((i, "holding", y, x))
                else:
                    out.append((i, p.role, x, y))
        return out

    def said_of(self, roles: Iterable[str]) -> set[str]:
        """Objects a one-argument predicate of one of ``roles`` is said of (in any state)."""
        rs = set(roles)
        return {a.args[0] for st in self.states for a in st
                if len(a.args) == 1 and (p := self.preds.get(a.predicate)) and p.role in rs}

    def holder_types(self) -> set[str]:
        out = set()
        for p in self.ts.predicates:
            r = self.preds.get(p.name)
            if r is None or r.negated:
                continue
            if r.role == "holding" and p.arity == 2:
                out.add(p.params[1 if r.support_first else 0].type)
            elif r.role == "handempty" and p.arity == 1:
                out.add(p.params[0].type)
        return {t for t in out if t != ROOT_TYPE}


def declared_order(w: Evidence, args0: set[str], args1: set[str]) -> bool | None:
    """True when the declared kinds put the support first, False when second, None when they say neither."""
    fixed = {Kind.SURFACE, Kind.PLACE, Kind.DOOR, Kind.DRAWER, Kind.APPLIANCE, Kind.SWITCH}
    movable = {Kind.ITEM, Kind.VESSEL}
    k0 = {w.declared_kinds.get(a) for a in args0} - {None}
    k1 = {w.declared_kinds.get(a) for a in args1} - {None}
    if k0 and k0 <= fixed and (not k1 or k1 <= movable | {Kind.BOX}) or k1 and k1 <= movable and k0 and k0 <= fixed | {Kind.BOX}:
        return True
    if k1 and k1 <= fixed and (not k0 or k0 <= movable | {Kind.BOX, Kind.ARM}) or k0 and k0 <= movable and k1 and k1 <= fixed | {Kind.BOX}:
        return False
    return None


def arm_objects(w: Evidence) -> set[str]:
    holders = w.holder_types()
    out = {o.name for o in w.ts.objects if set(w.ts.types.ancestors(o.type)) & holders}
    out |= {n for n, k in w.declared_kinds.items() if k == Kind.ARM}
    for st in w.states:
        for a in st:
            p = w.preds.get(a.predicate)
            if p and not p.negated and p.role == "holding" and len(a.args) == 2:
                out.add(a.args[1] if p.support_first else a.args[0])
            elif p and not p.negated and p.role == "handempty" and len(a.args) == 1:
                out.add(a.args[0])
    return out


def functional(w: Evidence, name: str) -> int | None:
    """Which argument of a relation is functional (0 or 1): each of its objects is related to one
    other in every state, while some object of the other argument is related to several; else the
    one goals change (None when nothing tells)."""
    multi = [False, False]
    for st in w.states:
        by: list[dict[str, set[str]]] = [{}, {}]
        for a in st:
            if a.predicate == name and len(a.args) == 2:
                by[0].setdefault(a.args[0], set()).add(a.args[1])
                by[1].setdefault(a.args[1], set()).add(a.args[0])
        for i in (0, 1):
            multi[i] |= any(len(v) > 1 for v in by[i].values())
    if multi[0] != multi[1]:
        return 1 if multi[0] else 0
    return None


def moved(w: Evidence) -> set[str]:
    """Objects a goal puts somewhere else than the initial state does (or in a hand)."""
    init: dict[str, set[tuple[str, str]]] = {}
    out = set()
    for i, role, x, y in w.placements():
        if i == 0:
            init.setdefault(x, set()).add((role, y))
    for i, role, x, y in w.placements():
        if i > 0 and (role, y) not in init.get(x, set()):
            out.add(x)
    return out


def trade(w: Evidence, p: str, q: str) -> bool:
    """Whether ``p`` and ``q`` are never said of one object in one state, and some object has one
    in the initial state and the other in a goal (or the other way round)."""
    for st in w.states:
        ps = {a.args[0] for a in st if a.predicate == p and a.args}
        qs = {a.args[0] for a in st if a.predicate == q and a.args}
        if ps & qs:
            return False
    init_p = {a.args[0] for a in w.ts.init if a.predicate == p and a.args}
    init_q = {a.args[0] for a in w.ts.init if a.predicate == q and a.args}
    goal_p = {a.args[0] for _, g in w.ts.goals for a in g if a.predicate == p and a.args}
    goal_q = {a.args[0] for _, g in w.ts.goals for a in g if a.predicate == q and a.args}
    return bool(init_p & goal_q or init_q & goal_p)


def level_types(w: Evidence) -> set[str]:
    return {p.params[0].type for p in w.ts.predicates if p.arity == 1 and p.params[0].type != ROOT_TYPE
            and (r := w.preds.get(p.name)) is not None and r.role in ("full", "halffull")}


def mentions(w: Evidence, pred) -> list[list[str]]:
    """For each argument, the words that name it in a meaning: its type, the type's ancestors, and
    the names of its objects where the type is not shared with the other argument."""
    ts = w.ts
    out = []
    types = [p.type for p in pred.params]
    for i, t in enumerate(types):
        names = [a for a in ts.types.ancestors(t) if a != ROOT_TYPE] or [t]
        if t == ROOT_TYPE:
            names = ["object"]
        others = set(types[:i] + types[i + 1:])
        if t not in others and t != ROOT_TYPE:
            for o in w.objects_of(t)[:12]:
                names += [o, *(x for x in split_name(o).split() if len(x) >= 3 and x not in L.SKIP)]
        out.append(names)
    return out


def moves_along(w: Evidence, name: str, i: int) -> set[str]:
    """The objects at argument ``i`` of relation ``name`` that some goal relates to another object
    than the initial state does (what the goals move, were argument ``i`` what rests)."""
    init: dict[str, set[str]] = {}
    for a in w.ts.init:
        if a.predicate == name and len(a.args) == 2:
            init.setdefault(a.args[i], set()).add(a.args[1 - i])
    out = set()
    for _, g in w.ts.goals:
        for a in g:
            if a.predicate == name and len(a.args) == 2 and a.args[1 - i] not in init.get(a.args[i], set()):
                out.add(a.args[i])
    return out
