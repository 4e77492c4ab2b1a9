"""A second reader (a language model) beside the offline one: its reading, checked by structure.

A model's reading of a task set (:class:`ReadingProposal`: each object's kind and size class, each
predicate's role, argument order and polarity, each with a reason) is never trusted blindly.
:func:`combine` decides, item by item, which reading is used:

* a declaration in the task-set file wins over both readers;
* where the readers agree, nothing changes;
* where the offline reader is sure (its words and the structure agree), it is kept, and the user
  is shown the line that would settle it the model's way;
* otherwise (a guess, a likely reading, or no reading at all) the model's reading is taken, *if*
  the structure of the atoms allows it: :func:`contradictions` checks the combined reading with
  the offline reader's own structural rules (functional relations, complementary pairs, the arm
  count, what the goals move, what a declared kind cannot do). Each contradiction blames the
  model's items it rests on; those are left out (the offline reading kept for them) until none is
  left.

The taken items become declarations of the task set (``scene: roles:`` / ``kinds:`` /
``size_classes:``) recorded under ``scene: read_by:`` with the model and its reasons, so that every
worker process, the report and ``cabto scene`` see the same reading and say who decided it.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Any
from collections.abc import Mapping

from cabto.core.tasks import Platform, TaskSet
from cabto.errors import InputError
from cabto.scene.english import COMPLEMENT
from cabto.scene.kind import CHESTS, MOVABLE, Kind
from cabto.scene.reading.evidence import Evidence, functional, moved
from cabto.scene.reading.model import PARTS, Confidence, PredicateReading, SceneReading

#: The size classes a reading may give (None: nominal for its kind).
SIZE_CLASSES = ("tiny", "small", "large")
#: The scene key under which the taken items of a second reading are recorded.
READ_BY = "read_by"
#: What each kind is, for a second reader.
KIND_DOCS = {
    Kind.ARM: "a robot arm of the platform (what holds things)",
    Kind.SURFACE: "a table, shelf, bench or board things stand on",
    Kind.PLACE: "a marked spot or slot on a surface that takes one thing",
    Kind.ITEM: "a thing one hand picks up (a cube, book, tool, piece)",
    Kind.BOX: "an open container, itself movable, that things are put in",
    Kind.VESSEL: "a cup, bottle, jug or kettle that holds liquid",
    Kind.DOOR: "a cabinet, chest or casket with a hinged door or lid, that things are put in",
    Kind.DRAWER: "a cabinet with a drawer that slides open and shut, that things are put in",
    Kind.APPLIANCE: "a door and an on/off button together (an oven, a microwave)",
    Kind.SWITCH: "an on/off button, a lamp, a machine that is only switched",
}
#: What each role means, with its arguments, for a second reader.
ROLE_DOCS = (
    "0: handempty() - the (one) hand holds nothing",
    "1: holding(thing) - the hand holds the thing; handempty(arm) - that arm holds nothing",
    "1: open(x), closed(x) - a door, lid or drawer is open / shut",
    "1: switchedon(x), switchedoff(x) - a switch or appliance is on / off",
    "1: full(v), halffull(v), empty(v) - a vessel's fill level; empty(x) of a place, box or chest: nothing on or in it",
    "1: clear(x) - nothing stands on top of x",
    "2: on(thing, support) - the thing stands on the support (a table, a place, another thing)",
    "2: in(thing, container) - the thing lies in a box, chest, drawer or appliance",
    "2: holding(arm, thing) - the arm holds the thing",
    "2: beside(a, b) - a and b stand next to each other on one support",
)


@dataclass(frozen=True)
class ObjectProposal:
    kind: Kind
    size: str | None = None
    reason: str = ""

    def describe(self) -> str:
        return self.kind.value + (f", {self.size}" if self.size else "")


@dataclass(frozen=True)
class PredicateProposal:
    role: str | None           # None: no physical role (a scene constant)
    support_first: bool = False
    negated: bool = False
    reason: str = ""

    def reading(self, name: str) -> PredicateReading:
        return PredicateReading(name, self.role, self.support_first if self.role in PARTS else False,
                                self.negated if self.role else False, Confidence.DECLARED, (), None, True, True)

    def declaration(self, arity: int) -> Any:
        """The ``role:`` value that declares this reading."""
        if self.role is None:
            return "none"
        role = ("not " if self.negated else "") + self.role
        if self.role in PARTS and arity == 2:
            parts = PARTS[self.role][::-1] if self.support_first else PARTS[self.role]
            return {role: list(parts)}
        return role


@dataclass(frozen=True)
class ReadingProposal:
    """A second reader's reading of a task set (``source``: who read it, e.g. the model's name)."""

    objects: Mapping[str, ObjectProposal]
    predicates: Mapping[str, PredicateProposal]
    source: str = "the LM"
    errors: tuple[str, ...] = ()  # what was wrong with the reply, where only its sound part is here


@dataclass(frozen=True)
class Contradiction:
    """What the atoms say against a reading: ``message``, and the items it blames (``objects.X``,
    ``predicates.P``), the likeliest first."""

    message: str
    blames: tuple[str, ...]

    def __str__(self) -> str:
        return self.message


@dataclass(frozen=True)
class ReadingRow:
    """One object's or predicate's two readings, which was used and why, and (where they disagree)
    the line that settles it each way."""

    field: str                 # objects.X / predicates.P
    offline: str
    offline_confidence: str
    lm: str | None
    lm_reason: str
    used: str                  # "task set", "both", "offline", "lm"
    why: str
    lines: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        return {"field": self.field, "offline": self.offline, "offline_confidence": self.offline_confidence,
                "lm": self.lm, "lm_reason": self.lm_reason, "used": self.used, "why": self.why,
                "lines": list(self.lines)}


@dataclass(frozen=True)
class Combination:
    """The outcome of :func:`combine`: the task set with the model's taken items declared, the rows
    of who decided what, and the contradictions that left a model's item out."""

    taskset: TaskSet
    source: str
    rows: tuple[ReadingRow, ...]
    contradictions: tuple[Contradiction, ...] = ()
    notes: tuple[str, ...] = field(default=())

    @property
    def taken(self) -> list[str]:
        return [r.field for r in self.rows if r.used == "lm"]

    @property
    def declares(self) -> bool:
        """Whether :attr:`taskset` differs from the file: items taken from the model, or pinned
        where both readers agree."""
        return any(r.used in ("lm", "both") for r in self.rows)

    def to_dict(self) -> dict:
        return {"reader": self.source, "taken": self.taken, "rows": [r.to_dict() for r in self.rows],
                "contradictions": [c.message for c in self.contradictions], "notes": list(self.notes)}


# -- which reading each item gets ----------------------------------------------------------------

def _pred_key(p: PredicateReading) -> tuple:
    """What a predicate reading says, for comparing two readers: "not open" and "closed" are one."""
    order = p.support_first if p.role in PARTS else False
    eff = p.effective
    return (eff, False, order) if eff else (p.role, p.negated, order)


def _size(size: str | None) -> str | None:
    return None if size == "small" else size  # "small" is the nominal size of every kind


def _agree_object(o, q: ObjectProposal) -> bool:
    """The same kind, and no other size class (a reader that gives none leaves the other's)."""
    return o.kind == q.kind and (q.size is None or _size(q.size) == _size(o.size))


def _unread(p: PredicateReading, questions: set[str]) -> bool:
    """Whether the offline reader has, in truth, no reading of ``p``: no role, only guessed, or a
    question of its own (a goal predicate the reader could give no role)."""
    return p.role is None and (p.confidence <= Confidence.GUESS or p.name in questions)


def item_choices(offline: SceneReading, proposal: ReadingProposal) -> tuple[dict[str, str], dict[str, str]]:
    """Where each item would go before the structural checks: ``{field: "lm" | "both" | "offline" |
    "task set"}``, and why."""
    choice: dict[str, str] = {}
    why: dict[str, str] = {}
    asked = {q.field.split(".", 1)[1].split(".")[0] for q in offline.questions if q.field.startswith("predicates.")}
    for n, o in offline.objects.items():
        f = f"objects.{n}"
        q = proposal.objects.get(n)
        if o.declared:
            choice[f], why[f] = "task set", "declared in the task set"
        elif q is None:
            choice[f], why[f] = "offline", f"{proposal.source} gave no reading"
        elif _agree_object(o, q):
            choice[f], why[f] = "both", "both readers agree"
        elif o.kind == q.kind and _size(o.size) is None:
            choice[f], why[f] = "lm", "both readers agree on the kind, and only the second gives a size class"
        elif o.confidence >= Confidence.SURE:
            choice[f], why[f] = "offline", "the offline reader is sure (the atoms and its words agree)"
        else:
            choice[f], why[f] = "lm", f"the offline reader was unsure ({o.confidence})"
    for n, p in offline.predicates.items():
        f = f"predicates.{n}"
        q = proposal.predicates.get(n)
        unread = _unread(p, asked)
        if p.declared:
            choice[f], why[f] = "task set", "declared in the task set"
        elif q is None:
            choice[f], why[f] = "offline", f"{proposal.source} gave no reading"
        elif not unread and _pred_key(p) == _pred_key(q.reading(n)):
            choice[f], why[f] = "both", "both readers agree"
        elif not unread and p.confidence >= Confidence.SURE:
            choice[f], why[f] = "offline", "the offline reader is sure (the atoms and its words agree)"
        else:
            choice[f], why[f] = "lm", ("the offline reader found no role" if unread
                                       else f"the offline reader was unsure ({p.confidence}: "
                                            f"{p.describe(2) if p.role else 'no physical role'})")
    return choice, why


def _offline_proposal(offline: SceneReading, source: str) -> ReadingProposal:
    """The offline reading in a proposal's shape (what the items both readers agree on are pinned to)."""
    return ReadingProposal(
        {n: ObjectProposal(o.kind, o.size) for n, o in offline.objects.items()},
        {n: PredicateProposal(p.role, p.support_first, p.negated) for n, p in offline.predicates.items()}, source)


def declared_with(ts: TaskSet, proposal: ReadingProposal, take: set[str],
                  agreed: Mapping[str, str] = MappingProxyType({}), offline: ReadingProposal | None = None) -> TaskSet:
    """``ts`` with the model's items in ``take`` declared (``scene: roles:``, ``kinds:``,
    ``size_classes:``) and recorded under ``scene: read_by:`` with their reasons; the items both
    readers agree on (``agreed``: field -> the offline reader's evidence) are declared too, as the
    ``offline`` reading has them, so that what the model decided cannot change them."""
    scene = ts.scene_dict()
    arity = {p.name: p.arity for p in ts.predicates}
    roles, kinds, sizes = dict(scene.get("roles") or {}), dict(scene.get("kinds") or {}), dict(scene.get("size_classes") or {})
    reasons = {}
    for f in sorted(set(take) | set(agreed)):
        section, name = f.split(".", 1)
        source = offline if (f in agreed and offline is not None) else proposal
        if section == "objects":
            q = source.objects[name]
            kinds[name] = q.kind.value
            if q.size:
                sizes[name] = q.size
            reasons[f] = proposal.objects[name].reason
        else:
            qp = source.predicates[name]
            roles[name] = qp.declaration(arity[name])
            reasons[f] = proposal.predicates[name].reason
    if roles:
        scene["roles"] = roles
    if kinds:
        scene["kinds"] = kinds
    if sizes:
        scene["size_classes"] = sizes
    if take or agreed:
        scene[READ_BY] = {"reader": proposal.source, "reasons": {f: r for f, r in reasons.items() if f in take},
                          "agreed": {f: agreed[f] if agreed[f].startswith("kept from") else
                                     f"{agreed[f]}; {proposal.source} agrees" + (f": {reasons[f]}" if reasons[f] else "")
                                     for f in sorted(agreed)}}
    return TaskSet(ts.name, ts.types, ts.predicates, ts.objects, ts.init, ts.goals, ts.platform, ts.description, scene)


# -- the structural checks ------------------------------------------------------------------------

#: What may bear a thing ("on") and hold one inside ("in").
SUPPORTS = frozenset(Kind) - {Kind.ARM, Kind.SWITCH, Kind.VESSEL}
CONTAINERS = frozenset({Kind.BOX, Kind.DOOR, Kind.DRAWER, Kind.APPLIANCE})
#: The kinds each one-argument state may be said of.
STATE_KINDS = {
    "open": CHESTS, "closed": CHESTS,
    "switchedon": (Kind.SWITCH, Kind.APPLIANCE), "switchedoff": (Kind.SWITCH, Kind.APPLIANCE),
    "full": (Kind.VESSEL,), "halffull": (Kind.VESSEL,),
    "empty": tuple(frozenset(Kind) - {Kind.ARM, Kind.SWITCH}), "clear": tuple(frozenset(Kind) - {Kind.ARM, Kind.SWITCH}),
    "handempty": (Kind.ARM,),
}
_NEED = {CHESTS: "a door, a drawer or an appliance", (Kind.SWITCH, Kind.APPLIANCE): "a switch or an appliance",
         (Kind.VESSEL,): "a vessel", (Kind.ARM,): "an arm"}


def _a(kind: Kind) -> str:
    return ("an " if kind.value[0] in "aeiou" else "a ") + kind.value


def contradictions(ts: TaskSet, proposal: ReadingProposal, take: set[str],
                   agreed: Mapping[str, str] = MappingProxyType({}),
                   offline: ReadingProposal | None = None) -> list[Contradiction]:
    """What the atoms of ``ts`` say against the reading with the model's items ``take`` (and the
    ``agreed`` ones; the offline reader's for the rest): each contradiction blames the taken items
    it rests on, the likeliest first; one contradiction per blamed item."""
    from cabto.scene.reading import read_fresh  # the reader itself, uncached (it imports this module)

    decl = declared_with(ts, proposal, take, agreed, offline)
    try:
        reading = read_fresh(decl)
    except InputError as e:  # a kind an atom contradicts (a place that rests on something)
        msg = e.message.replace(" is declared a ", " is read as a ")
        named = [(f, pos) for f in take for pos in [_position(f, e.field, msg)] if pos is not None]
        return [Contradiction(msg, tuple(f for f, _ in sorted(named, key=lambda x: x[1])) or tuple(sorted(take)))]
    w = Evidence(decl, {}, {}, dict(reading.predicates), dict(reading.objects))
    out: list[Contradiction] = []

    def lm(*fields: str) -> tuple[str, ...]:
        return tuple(dict.fromkeys(f for f in fields if f in take))

    kinds = {n: o.kind for n, o in reading.objects.items()}
    in_goals = {a.predicate for _, g in ts.goals for a in g}
    # What a goal asks for is something the robot changes.
    for name in sorted(in_goals):
        r = reading.predicates.get(name)
        if r is not None and r.role is None and f"predicates.{name}" in take:
            out.append(Contradiction(f"a goal asks for {name}, but it is read as a fact that never changes (none)",
                                     (f"predicates.{name}",)))
    for i, st in enumerate(w.states):
        where = "the initial state" if i == 0 else f"goal {ts.goals[i - 1][0]!r}"
        for a in sorted(st):
            p = reading.predicates.get(a.predicate)
            if p is None or p.negated or any(x not in kinds for x in a.args):
                continue
            role, pf = p.role, f"predicates.{a.predicate}"
            # Who holds is an arm, what is held is movable.
            if role == "holding":
                arm, thing = (a.args[::-1] if p.support_first else a.args) if len(a.args) == 2 else (None, a.args[-1])
                if arm is not None and kinds[arm] != Kind.ARM:
                    out.append(Contradiction(f"{a} in {where}: read as holding(arm, thing), so {arm} holds "
                                             f"something, but {arm} is read as {_a(kinds[arm])}",
                                             lm(pf, f"objects.{arm}")))
                elif kinds[thing] not in MOVABLE:
                    out.append(Contradiction(f"{a} in {where}: {thing} is held, but it is read as "
                                             f"{_a(kinds[thing])}, which cannot be lifted", lm(f"objects.{thing}", pf)))
            # What bears a thing can, what holds one inside can.
            elif role in ("on", "in") and len(a.args) == 2:
                thing, under = a.args[::-1] if p.support_first else a.args
                fits = SUPPORTS if role == "on" else CONTAINERS
                if kinds[under] not in fits:
                    what = "bears" if role == "on" else "holds inside"
                    out.append(Contradiction(f"{a} in {where}: read as {role}, so {under} {what} {thing}, but "
                                             f"{under} is read as {_a(kinds[under])}", lm(f"objects.{under}", pf)))
            # A state fits the kind it is said of.
            elif len(a.args) == 1 and (p.effective or role) in STATE_KINDS:
                state, x = p.effective or role, a.args[0]
                allowed = STATE_KINDS[state]
                if kinds[x] not in allowed:
                    need = _NEED.get(tuple(allowed), "a thing, a place or a fixture")
                    out.append(Contradiction(f"{a}: read as {state}, which needs {need}, but {x} is read as "
                                             f"{_a(kinds[x])}", lm(f"objects.{x}", pf)))
    # A thing rests on one support in each state: the functional argument of "on"/"in" is the thing.
    for p in ts.predicates:
        r = reading.predicates.get(p.name)
        f = f"predicates.{p.name}"
        if f not in take or r is None or r.role not in ("on", "in") or p.arity != 2:
            continue
        fun = functional(w, p.name)
        thing = 1 if r.support_first else 0
        if fun is not None and fun != thing:
            out.append(Contradiction(f"{p.name} is read as {r.describe(2)}, but in some state one "
                                     f"{PARTS[r.role][0]} would be {r.role} several {PARTS[r.role][1]}s at once, "
                                     "while each of the other argument's objects is related to one: the "
                                     "arguments are the other way round", (f,)))
    # What a goal moves can be moved.
    for n in sorted(moved(w)):
        if kinds.get(n) not in MOVABLE:
            along = [f"predicates.{a.predicate}" for st in w.states for a in sorted(st) if n in a.args]
            out.append(Contradiction(f"a goal moves {n}, but it is read as {_a(kinds[n])}, which stays put",
                                     lm(f"objects.{n}", *along)))
    # Complementary states are never said of one object at once.
    for st in w.states:
        said: dict[tuple[str, str], str] = {}
        for a in sorted(st):
            p = reading.predicates.get(a.predicate)
            if p is None or len(a.args) != 1 or not p.effective:
                continue
            other = said.get((a.args[0], COMPLEMENT.get(p.effective, "")))
            if other:
                out.append(Contradiction(f"{other}({a.args[0]}) and {a} are said together, but they are read as "
                                         f"{COMPLEMENT[p.effective]} and {p.effective}",
                                         lm(f"predicates.{a.predicate}", f"predicates.{other}")))
            said[(a.args[0], p.effective)] = a.predicate
    # The platform has as many arms as it has (an arm no atom says holds or is empty is the likeliest wrong).
    arms = sorted(n for n, k in kinds.items() if k == Kind.ARM)
    most = 2 if ts.platform == Platform.DUAL_ARM else 1
    if len(arms) > most:
        hands = {x for st in w.states for a in st for x in a.args
                 if (r := reading.predicates.get(a.predicate)) and r.role in ("holding", "handempty")}
        order = sorted(arms, key=lambda n: (n in hands, n))
        out.append(Contradiction(f"{len(arms)} objects are read as arms ({', '.join(arms)}), but the "
                                 f"{ts.platform.value} platform has {most}", lm(*(f"objects.{n}" for n in order))))
    # One contradiction per item blamed first (the first found says why).
    seen: set[str] = set()
    kept = []
    for c in out:
        if c.blames and c.blames[0] not in seen:
            seen.add(c.blames[0])
            kept.append(c)
    return kept


def _position(f: str, field: str | None, message: str) -> int | None:
    """Where a message names the item ``f`` (its field, or a predicate's atom), or None."""
    import re

    name = f.split(".", 1)[1]
    if field and (field == f or field.startswith(f + ".")):
        return -1
    pattern = rf"(?<![A-Za-z0-9_]){re.escape(name)}\(" if f.startswith("predicates.") else \
        rf"(?<![A-Za-z0-9_]){re.escape(name)}(?![A-Za-z0-9_])"
    m = re.search(pattern, message)
    return m.start() if m else None


def combine(ts: TaskSet, offline: SceneReading, proposal: ReadingProposal) -> Combination:
    """The reading each item gets (see the module docstring), the task set with the model's taken
    items declared, and what contradicted the rest."""
    choice, why = item_choices(offline, proposal)
    take = {f for f, c in choice.items() if c == "lm"}
    agreed = {f: _evidence(offline, f) for f, c in choice.items() if c == "both"}
    pinned = _offline_proposal(offline, proposal.source)
    found: list[Contradiction] = []
    for _ in range(len(take) + 1):
        cs = contradictions(ts, proposal, take, agreed, pinned)
        if not cs:
            break
        found += cs
        for c in cs:
            f = next((x for x in c.blames if x in take), None)
            if f is not None:
                take.discard(f)
                choice[f] = "offline"
                why[f] = f"{proposal.source}'s reading contradicts the atoms: {c.message}"
                if _pinnable(offline, f):  # kept as the offline reader read it, not read afresh
                    agreed[f] = f"kept from the offline reader: {_evidence(offline, f)}"
    final = declared_with(ts, proposal, take, agreed, pinned)
    arity = {p.name: p.arity for p in ts.predicates}
    rows = []
    for n, o in offline.objects.items():
        f = f"objects.{n}"
        q = proposal.objects.get(n)
        lines: tuple[str, ...] = ()
        if q is not None and not _agree_object(o, q) and choice[f] != "task set":
            lines = (f"{f}: {_kind_line(n, o.kind, o.size)}  # the offline reading",
                     f"{f}: {_kind_line(n, q.kind, q.size)}  # {proposal.source}")
        offline_text = o.kind.value + (f", {o.size}" if o.size else "")
        rows.append(ReadingRow(f, offline_text, str(o.confidence), None if q is None else q.describe(),
                               "" if q is None else q.reason, choice[f], why[f], lines))
    for n, p in offline.predicates.items():
        f = f"predicates.{n}"
        q = proposal.predicates.get(n)
        lines = ()
        lm_text = None
        if q is not None:
            lm_text = q.reading(n).describe(arity[n])
            if choice[f] not in ("task set", "both"):
                lines = (f"{f}: {p.yaml_line(arity[n])}  # the offline reading",
                         f"{f}: {q.reading(n).yaml_line(arity[n])}  # {proposal.source}")
        rows.append(ReadingRow(f, p.describe(arity[n]), str(p.confidence), lm_text,
                               "" if q is None else q.reason, choice[f], why[f], lines))
    notes = tuple(f"{proposal.source}'s reply was not whole: {e}" for e in proposal.errors)
    return Combination(final, proposal.source, tuple(rows), tuple(found), notes)


def _pinnable(reading: SceneReading, f: str) -> bool:
    """Whether the offline reading of ``f`` is a reading to pin (an object's kind; a predicate's role
    where it found one: a predicate it could not read stays a question)."""
    section, name = f.split(".", 1)
    return section == "objects" or reading.predicates[name].role is not None


def _evidence(reading: SceneReading, f: str) -> str:
    section, name = f.split(".", 1)
    item = (reading.objects if section == "objects" else reading.predicates)[name]
    return "; ".join(item.evidence)


def _kind_line(name: str, kind: Kind, size: str | None) -> str:
    return f"kind: {kind.value}" + (f", and under scene: size_classes: {{{name}: {size}}}" if _size(size) else "")


def relabel(ts: TaskSet, reading: SceneReading) -> SceneReading:
    """``reading`` with the items a second reader decided saying so (evidence, source)."""
    rb = ts.scene_dict().get(READ_BY)
    if not rb:
        return reading
    who = rb.get("reader") or "the LM"
    reasons = rb.get("reasons") or {}
    objs = dict(reading.objects)
    preds = dict(reading.predicates)
    both = f"{who} and the offline reader"
    for f, (reason, by) in {**{f: (r, who) for f, r in reasons.items()},
                            **{f: (r, "the offline reader" if r.startswith("kept from") else both)
                               for f, r in (rb.get("agreed") or {}).items()}}.items():
        section, name = f.split(".", 1)
        ev = (reason or "(no reason given)",)
        if section == "objects" and name in objs:
            objs[name] = replace(objs[name], evidence=ev, declared=False, source=by)
        elif section == "predicates" and name in preds:
            preds[name] = replace(preds[name], evidence=ev, declared=False, source=by)
    return replace(reading, objects=MappingProxyType(objs), predicates=MappingProxyType(preds))


def second_reading(ts: TaskSet, backend: Any) -> Combination | None:
    """Ask ``backend`` (an LM backend with ``read_taskset``) for its reading of ``ts`` and combine it
    with the offline one (:func:`combine`). A reading the structure contradicts is sent back once
    with the contradictions; what still contradicts is left out and reported. None where the backend
    reads no task sets (the offline one)."""
    ask = getattr(backend, "read_taskset", None)
    if ask is None:
        return None
    from cabto.plugins.interfaces import ReadingRequest
    from cabto.scene.reading import read

    offline = read(ts)
    proposal = ask(ReadingRequest(ts))
    if proposal is None:
        return None
    comb = combine(ts, offline, proposal)
    if not comb.contradictions:
        return comb
    again = ask(ReadingRequest(ts, tuple(c.message for c in comb.contradictions)))
    if again is None:
        return replace(comb, notes=("the reading was sent back with its contradictions, and the reply to that "
                                    "could not be used",))
    first = comb.contradictions
    comb = combine(ts, offline, again)
    fixed = [c.message for c in first if c.message not in {x.message for x in comb.contradictions}]
    return replace(comb, notes=tuple(f"the first reading contradicted the atoms, the second did not: {m}"
                                     for m in fixed))
