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
from typing import Any, Mapping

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
    def disagreements(self) -> list[ReadingRow]:
        return [r for r in self.rows if r.lm is not None and r.used not in ("both",)
                and r.lm != r.offline]

    def to_dict(self) -> dict:
        return {"reader": self.source, "taken": self.taken, "rows": [r.to_dict() for r in self.rows],
                "contradictions": [c.message for c in self.contradictions], "notes": list(self.notes)}


# -- which reading each item gets ----------------------------------------------------------------

def _offline_pred(p: PredicateReading) -> tuple:
    eff = p.effective
    return (eff, p.support_first if p.role in PARTS else False) if eff or not p.role else (p.role, p.negated)


def _lm_pred(name: str, q: PredicateProposal) -> tuple:
    return _offline_pred(q.reading(name))


def _size(size: str | None) -> str | None:
    return None if size == "small" else size  # "small" is the nominal size of every kind


def _agree_object(o, q: ObjectProposal) -> bool:
    return o.kind == q.kind and _size(q.size) == _size(o.size)


def candidates(offline: SceneReading, proposal: ReadingProposal) -> tuple[dict[str, str], dict[str, str]]:
    """Where each item would go before the structural checks: ``{field: "lm" | "both" | "offline" |
    "task set"}``, and why."""
    choice: dict[str, str] = {}
    why: dict[str, str] = {}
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
        if p.declared:
            choice[f], why[f] = "task set", "declared in the task set"
        elif q is None:
            choice[f], why[f] = "offline", f"{proposal.source} gave no reading"
        elif _offline_pred(p) == _lm_pred(n, q):
            choice[f], why[f] = "both", "both readers agree"
        elif p.role is not None and p.confidence >= Confidence.SURE:
            choice[f], why[f] = "offline", "the offline reader is sure (the atoms and its words agree)"
        else:
            choice[f], why[f] = "lm", ("the offline reader found no role" if p.role is None
                                       else f"the offline reader was unsure ({p.confidence})")
    return choice, why


def declared_with(ts: TaskSet, proposal: ReadingProposal, take: set[str],
                  agreed: Mapping[str, str] = MappingProxyType({})) -> TaskSet:
    """``ts`` with the model's items in ``take`` declared (``scene: roles:``, ``kinds:``,
    ``size_classes:``) and recorded under ``scene: read_by:`` with their reasons; the items both
    readers agree on (``agreed``: field -> the offline reader's evidence) are declared too, so that
    what the model decided cannot change them."""
    scene = ts.scene_dict()
    arity = {p.name: p.arity for p in ts.predicates}
    roles, kinds, sizes = dict(scene.get("roles") or {}), dict(scene.get("kinds") or {}), dict(scene.get("size_classes") or {})
    reasons = {}
    for f in sorted(set(take) | set(agreed)):
        section, name = f.split(".", 1)
        if section == "objects":
            q = proposal.objects[name]
            kinds[name] = q.kind.value
            if q.size:
                sizes[name] = q.size
            reasons[f] = q.reason
        else:
            qp = proposal.predicates[name]
            roles[name] = qp.declaration(arity[name])
            reasons[f] = qp.reason
    if roles:
        scene["roles"] = roles
    if kinds:
        scene["kinds"] = kinds
    if sizes:
        scene["size_classes"] = sizes
    if take or agreed:
        scene[READ_BY] = {"reader": proposal.source, "reasons": {f: r for f, r in reasons.items() if f in take},
                          "agreed": {f: f"{agreed[f]}; {proposal.source} agrees" + (f": {reasons[f]}" if reasons[f] else "")
                                     for f in sorted(agreed)}}
    return TaskSet(ts.name, ts.types, ts.predicates, ts.objects, ts.init, ts.goals, ts.platform, ts.description, scene)


# -- the structural checks ------------------------------------------------------------------------

def contradictions(ts: TaskSet, proposal: ReadingProposal, take: set[str],
                   agreed: Mapping[str, str] = MappingProxyType({})) -> list[Contradiction]:
    """What the atoms of ``ts`` say against the reading with the model's items ``take`` (and the
    ``agreed`` ones; the offline reader's for the rest): each contradiction blames the taken items
    it rests on."""
    from cabto.scene.reading import read_fresh  # the reader itself, uncached (it imports this module)

    decl = declared_with(ts, proposal, take, agreed)
    try:
        reading = read_fresh(decl)
    except InputError as e:  # a kind an atom contradicts (a place that rests on something)
        named = [f for f in sorted(take) if (e.field or "").startswith(f + ".") or e.field == f
                 or (f.startswith("predicates.") and f"{f.split('.', 1)[1]}(" in e.message)]
        return [Contradiction(e.message.replace(" is declared a ", " is read as a "), tuple(named) or tuple(sorted(take)))]
    w = Evidence(decl, {}, {}, dict(reading.predicates), dict(reading.objects))
    out: list[Contradiction] = []

    def lm(*fields: str) -> tuple[str, ...]:
        return tuple(f for f in fields if f in take)

    kinds = {n: o.kind for n, o in reading.objects.items()}
    # Who holds is an arm, what is held is movable.
    for i, st in enumerate(w.states):
        where = "the initial state" if i == 0 else f"goal {ts.goals[i - 1][0]!r}"
        for a in sorted(st):
            p = reading.predicates.get(a.predicate)
            if p is None or p.negated or p.role != "holding" or len(a.args) != 2:
                continue
            arm, thing = a.args[::-1] if p.support_first else a.args
            if kinds.get(arm) != Kind.ARM:
                out.append(Contradiction(f"{a} in {where}: read as holding(arm, thing), {arm} holds something, "
                                         f"but {arm} is read as a {kinds[arm].value}",
                                         lm(f"predicates.{a.predicate}", f"objects.{arm}")))
            elif kinds.get(thing) not in MOVABLE:
                out.append(Contradiction(f"{a} in {where}: {thing} is held, but it is read as a "
                                         f"{kinds[thing].value}, which cannot be lifted",
                                         lm(f"objects.{thing}", f"predicates.{a.predicate}")))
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
            along = sorted(f"predicates.{a.predicate}" for st in w.states for a in st if n in a.args)
            out.append(Contradiction(f"a goal moves {n}, but it is read as a {kinds[n].value}, which stays put",
                                     lm(f"objects.{n}", *dict.fromkeys(along))))
    # Opening and switching need a fixture that does.
    for a in sorted(set().union(ts.init, *(g for _, g in ts.goals))):
        p = reading.predicates.get(a.predicate)
        if p is None or len(a.args) != 1 or kinds.get(a.args[0]) is None:
            continue
        role = p.effective or p.role
        x, k = a.args[0], kinds[a.args[0]]
        if role in ("open", "closed") and k not in CHESTS:
            need = "a door, a drawer or an appliance"
        elif role in ("switchedon", "switchedoff") and k not in (Kind.SWITCH, Kind.APPLIANCE):
            need = "a switch or an appliance"
        elif role in ("full", "halffull") and k != Kind.VESSEL:
            need = "a vessel"
        else:
            continue
        out.append(Contradiction(f"{a}: read as {role}, which needs {need}, but {x} is read as a {k.value}",
                                 lm(f"objects.{x}", f"predicates.{a.predicate}")))
    # Complementary states are never said of one object at once.
    for i, st in enumerate(w.states):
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
    # The platform has as many arms as it has.
    arms = sorted(n for n, k in kinds.items() if k == Kind.ARM)
    most = 2 if ts.platform == Platform.DUAL_ARM else 1
    if len(arms) > most:
        out.append(Contradiction(f"{len(arms)} objects are read as arms ({', '.join(arms)}), but the "
                                 f"{ts.platform.value} platform has {most}",
                                 lm(*(f"objects.{n}" for n in arms))))
    return [c for c in out if c.blames]


def combine(ts: TaskSet, offline: SceneReading, proposal: ReadingProposal) -> Combination:
    """The reading each item gets (see the module docstring), the task set with the model's taken
    items declared, and what contradicted the rest."""
    choice, why = candidates(offline, proposal)
    take = {f for f, c in choice.items() if c == "lm"}
    agreed = {f: _evidence(offline, f) for f, c in choice.items() if c == "both"}
    found: list[Contradiction] = []
    for _ in range(len(take) + 1):
        cs = contradictions(ts, proposal, take, agreed)
        if not cs:
            break
        found += cs
        for c in cs:
            for f in c.blames:
                if f in take:
                    take.discard(f)
                    choice[f] = "offline"
                    why[f] = f"{proposal.source}'s reading contradicts the atoms: {c.message}"
                    break
    final = declared_with(ts, proposal, take, agreed)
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
            if _offline_pred(p) != _lm_pred(n, q) and choice[f] != "task set":
                lines = (f"{f}: {p.yaml_line(arity[n])}  # the offline reading",
                         f"{f}: {q.reading(n).yaml_line(arity[n])}  # {proposal.source}")
        rows.append(ReadingRow(f, p.describe(arity[n]), str(p.confidence) if p.role else "none", lm_text,
                               "" if q is None else q.reason, choice[f], why[f], lines))
    return Combination(final, proposal.source, tuple(rows), tuple(found))


def _evidence(reading: SceneReading, f: str) -> str:
    section, name = f.split(".", 1)
    item = (reading.objects if section == "objects" else reading.predicates)[name]
    return "; ".join(item.evidence)


def _kind_line(name: str, kind: Kind, size: str | None) -> str:
    return f"kind: {kind.value}" + (f", and under scene: size_classes: {{{name}: {size}}}" if _size(size) else "")


def recorded(ts: TaskSet) -> dict[str, str]:
    """The items of ``ts`` a second reader decided, and its reason for each (``scene: read_by:``)."""
    rb = ts.scene_dict().get(READ_BY) or {}
    return dict(rb.get("reasons") or {})  # (the items both readers agree on are under "agreed")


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
                            **{f: (r, both) for f, r in (rb.get("agreed") or {}).items()}}.items():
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
