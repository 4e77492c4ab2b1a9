"""The rules that read each object's kind, from the roles the atoms give it, then its words."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any
from collections.abc import Callable

from cabto.core.tasks import Platform
from cabto.core.types import ROOT_TYPE
from cabto.scene import lexicon as L
from cabto.scene.english import words
from cabto.scene.kind import Kind
from cabto.scene.reading.evidence import Evidence, arm_objects, level_types, moved
from cabto.scene.reading.model import Confidence, ObjectReading


@dataclass
class Roles:
    """What the atoms say each object does."""

    arms: set[str]
    movers: set[str]      # rest on or in something, or are held
    held: set[str]
    supports: set[str]    # things stand on them
    containers: set[str]  # things lie in them
    moved: set[str]       # a goal puts them elsewhere
    opened: set[str]      # opened or closed
    switched: set[str]    # switched on or off
    levels: set[str]      # a fill level is said of them
    emptied: set[str]     # an "empty" predicate is said of them
    level_types: set[str]
    most_on: dict[str, int]  # support -> the most things on it in one state
    stations: set[str]    # an arm stands at them (On(arm, table))


def object_roles(w: Evidence) -> Roles:
    """What the atoms, as read so far, say each object does."""
    pl = w.placements()
    movers = {x for _, r, x, _ in pl}
    held = {x for _, r, x, _ in pl if r == "holding"}
    for st in w.states:
        for a in st:
            p = w.preds.get(a.predicate)
            if p and p.role == "holding" and not p.negated and len(a.args) == 1:
                held.add(a.args[0])
    movers |= held
    arms = arm_objects(w)
    most: dict[str, int] = {}
    for i in range(len(w.states)):
        count: dict[str, int] = {}
        for j, r, x, y in pl:
            if j == i and r == "on" and x not in arms:
                count[y] = count.get(y, 0) + 1
        for y, n in count.items():
            most[y] = max(most.get(y, 0), n)
    return Roles(
        arms=arms, movers=movers - arms, held=held,
        supports={y for _, r, x, y in pl if r == "on" and x not in arms},
        containers={y for _, r, _, y in pl if r == "in"},
        moved=moved(w), opened=w.said_of(("open", "closed")), switched=w.said_of(("switchedon", "switchedoff")),
        levels=w.said_of(("full", "halffull")), emptied=w.said_of(("empty",)), level_types=level_types(w),
        most_on=most, stations={y for _, r, x, y in pl if r == "on" and x in arms})


def _words_of(w: Evidence, name: str) -> tuple[set[str], set[str]]:
    """(what the object is called and typed as, that and its description), as words and lemmas."""
    o = next(o for o in w.ts.objects if o.name == name)
    types = [t for t in w.ts.types.ancestors(o.type) if t != ROOT_TYPE]
    called = words(o.name, *types)
    return called, called | words(o.description)


def _said(ws: set[str], lexicon: frozenset[str]) -> str:
    return ", ".join(sorted(ws & lexicon))


def _kind_of(w: Evidence, name: str, r: Roles) -> tuple[Kind, Confidence, str]:
    """The kind of one undeclared object, by the rules of :data:`KIND_RULES` in order."""
    for rule in KIND_RULES:
        got = rule(w, name, r)
        if got is not None:
            return got
    return Kind.ITEM, Confidence.GUESS, "nothing says otherwise"


def kind_arm(w, n, r):
    """An object that holds things (or whose hand is said to be empty) is an arm; so is one called
    a robot or an arm that nothing rests on and that is never held."""
    if n in r.arms:
        return Kind.ARM, Confidence.SURE, "it holds things (or its hand is said to be empty)"
    called, _ = _words_of(w, n)
    if called & (L.HAND_WORDS | L.ROBOT_NAMES) - {"hand", "hands", "finger", "fingers", "palm", "fist"} \
            and n not in r.held and n not in r.supports and n not in r.containers and n not in r.moved:
        return Kind.ARM, Confidence.LIKELY, f"called or typed as a robot ({_said(called, L.HAND_WORDS | L.ROBOT_NAMES)})"
    return None


def kind_board(w, n, r):
    """A support that itself stands on a surface and that no goal moves is a board on a table (a
    pallet on the floor), when it shares its type with a support that stands on nothing, or is
    called a surface, or nothing of its type ever moves (a block under a tower moves like the rest)."""
    if n in r.movers and n in r.supports and n not in r.moved and n not in r.held:
        o = next(o for o in w.ts.objects if o.name == n)
        tables = {x.type for x in w.ts.objects if x.name in r.supports and x.name not in r.movers}
        kin = {x.name for x in w.ts.objects if x.type == o.type}
        called, _ = _words_of(w, n)
        if o.type in tables or called & L.SURFACE_WORDS or not kin & (r.moved | r.held):
            return Kind.SURFACE, Confidence.LIKELY, ("things stand on it, it stands on a surface, and no goal moves it "
                                                     "or anything of its type")
    return None


def kind_movable(w, n, r):
    """What rests on or in something, or is held, is movable: a vessel where a fill level is said
    of it or its type (or its words call it one and no box word), a box where things are in it,
    else an item."""
    if n not in r.movers:
        return None
    called, described = _words_of(w, n)
    o = next(o for o in w.ts.objects if o.name == n)
    types = set(w.ts.types.ancestors(o.type))
    if n in r.levels or types & r.level_types:
        return Kind.VESSEL, Confidence.SURE, "it moves, and a fill level is said of it or its type"
    if n in r.containers:
        return Kind.BOX, Confidence.SURE, "it moves, and things are in it"
    if called & L.VESSEL_WORDS and described & L.LIQUID_WORDS:
        return Kind.VESSEL, Confidence.LIKELY, f"it moves, and is called a vessel ({_said(called, L.VESSEL_WORDS)})"
    if described & (L.BOX_WORDS - L.VESSEL_WORDS) and described & L.BIG_WORDS and not called & L.SURFACE_WORDS:
        return Kind.BOX, Confidence.LIKELY, (f"it moves, and is described as a big container "
                                             f"({_said(described, L.BOX_WORDS | L.BIG_WORDS)})")
    return Kind.ITEM, Confidence.SURE, "it moves (rests on or in something, or is held)"


def kind_chest(w, n, r):
    """What opens and closes is a chest: an appliance when it is also switched; else a drawer or a
    hinged door as its own words say (a drawer that slides, a door or lid on hinges), else as the
    words of its open and closed predicates say (pulled out, slid: a drawer)."""
    if n not in r.opened:
        return None
    if n in r.switched:
        return Kind.APPLIANCE, Confidence.SURE, "it is switched on or off, and opened or closed"
    by_words = _chest_by_words(w, n)
    if by_words is not None:
        return by_words
    slid = [p.name for p in w.ts.predicates if p.arity == 1 and w.role(p.name) in ("open", "closed")
            and any(a.predicate == p.name and a.args == (n,) for st in w.states for a in st)
            and _open_words_say_drawer(w, p.name)]
    if slid:
        return Kind.DRAWER, Confidence.SURE, f"it opens and closes, and {slid[0]} says it slides (a drawer)"
    return Kind.DOOR, Confidence.SURE, "it opens and closes (a hinged door or lid)"


def _chest_by_words(w, n):
    """A chest's kind as its own words say: a drawer (that slides) or a door or lid (on hinges)."""
    _, described = _words_of(w, n)
    drawer = described & (L.DRAWER_WORDS - {"tray", "till"})
    hinged = described & (L.LID_WORDS | {"hinge", "hinged"}) - {"top", "panel", "leaf", "cap"}
    if drawer and not hinged:
        return Kind.DRAWER, Confidence.SURE, f"it opens and closes, and is described as a drawer ({_said(drawer, drawer)})"
    if hinged and not drawer:
        return Kind.DOOR, Confidence.SURE, f"it opens and closes, and is described with a door ({_said(hinged, hinged)})"
    return None


def _open_words_say_drawer(w, pred_name: str) -> bool:
    """Whether an open or closed predicate's words say it slides, and nothing of a door or lid."""
    p = next(p for p in w.ts.predicates if p.name == pred_name)
    ws = words(p.meaning, p.name)
    return bool(ws & {"drawer", "slide", "slid", "pull", "pulled", "push", "pushed", "draw", "drawn"}) and \
        not ws & (L.LID_WORDS | {"hinge", "hinged", "swing", "swung"}) - {"top"}


def kind_switched(w, n, r):
    """What is switched on or off and things are in is an appliance; switched only, a switch."""
    if n not in r.switched:
        return None
    if n in r.containers:
        return Kind.APPLIANCE, Confidence.SURE, "it is switched on or off, and things are in it"
    if n in r.supports:
        return None
    return Kind.SWITCH, Confidence.SURE, "it is switched on or off"


def kind_container(w, n, r):
    """What things lie in (and that does not open) is an open box; one described with a door or a
    drawer is a chest all the same."""
    if n not in r.containers:
        return None
    called, described = _words_of(w, n)
    if described & L.DRAWER_WORDS:
        return Kind.DRAWER, Confidence.LIKELY, "things are in it, and it is described with a drawer"
    lids = [p for p in w.ts.predicates if p.arity == 1 and w.role(p.name) in ("open", "closed")
            and w.ts.types.is_subtype(next(o.type for o in w.ts.objects if o.name == n), p.params[0].type)]
    if described & (L.LID_WORDS - {"top", "cover", "panel", "leaf"}) and lids:
        return Kind.DOOR, Confidence.LIKELY, "things are in it, and it is described with a door or lid"
    return Kind.BOX, Confidence.SURE, "things are in it"


def kind_support(w, n, r):
    """What things stand on is a place (a spot for one thing) when an "empty" predicate is said of
    it, or when it bears at most one thing in every state and its type has others that do too, or
    its words call it a spot; else a surface."""
    called, described = _words_of(w, n)
    if n in r.supports or n in r.emptied:
        if n in r.emptied and not called & L.SURFACE_WORDS - {"stand", "base", "top"}:
            return Kind.PLACE, Confidence.SURE, "things stand on it, and it is said to be empty (a spot for one thing)"
        if called & L.PLACE_WORDS and not called & (L.SURFACE_WORDS - L.PLACE_WORDS):
            return Kind.PLACE, Confidence.LIKELY, f"things stand on it, and it is called a spot ({_said(called, L.PLACE_WORDS)})"
        o = next(o for o in w.ts.objects if o.name == n)
        peers = [x.name for x in w.ts.objects if x.type == o.type and x.name in r.supports]
        if n in r.supports and r.most_on.get(n, 0) <= 1 and len(peers) >= 3 and \
                all(r.most_on.get(x, 0) <= 1 for x in peers) and not called & L.SURFACE_WORDS:
            return Kind.PLACE, Confidence.LIKELY, f"it bears one thing at most in every state, as do the other {o.type}s"
        if n in r.supports:
            return Kind.SURFACE, Confidence.SURE, "things stand on it"
    return None


def kind_station(w, n, r):
    """What an arm stands at (``On(arm, table)``) and that neither opens nor switches is a surface:
    the table the arm works at."""
    if n in r.stations and n not in r.opened and n not in r.switched and n not in r.containers:
        return Kind.SURFACE, Confidence.LIKELY, "an arm stands at it (its table)"
    return None


def _compound_head(ws: set[str], lexicon: frozenset[str]) -> set[str]:
    """The lexicon's words that end a compound of ``ws`` ("chessboard" ends in "board")."""
    return {x for w_ in ws for x in lexicon if len(x) >= 4 and w_ != x and w_.endswith(x) and len(w_) - len(x) >= 3}


def kind_words(w, n, r):
    """An object no atom gives a role is read from its words: a surface, a place, an appliance, a
    drawer or door, a switch, a box, a vessel."""
    called, described = _words_of(w, n)
    o = next(o for o in w.ts.objects if o.name == n)
    types = set(w.ts.types.ancestors(o.type))
    checks = [
        (L.APPLIANCE_WORDS, called, Kind.APPLIANCE, "called an appliance"),
        (L.DRAWER_WORDS - {"tray", "slide"}, described, Kind.DRAWER, "called or described as a drawer"),
        (L.CHEST_WORDS, called, Kind.DOOR, "called something with a door"),
        (L.LID_WORDS - {"top", "cover", "panel", "leaf", "cap"}, described, Kind.DOOR, "described with a door or lid"),
        (L.SURFACE_WORDS, called, Kind.SURFACE, "called a surface"),
        (L.PLACE_WORDS, called, Kind.PLACE, "called a place"),
        (L.DEVICE_WORDS - {"machine", "device", "appliance", "kettle"}, called, Kind.SWITCH, "called a switch"),
        (L.BOX_WORDS - L.VESSEL_WORDS, called, Kind.BOX, "called a container"),
        (L.VESSEL_WORDS, called, Kind.VESSEL, "called a vessel"),
    ]
    for lex, ws, kind, why in checks:  # its name and type first, then its description, then compounds
        if ws & lex:
            return kind, Confidence.GUESS, f"{why} ({_said(ws, lex)}), and no atom says what it does"
    for lex, _, kind, _why in checks:
        if described & lex:
            return kind, Confidence.GUESS, f"described as such ({_said(described, lex)}), and no atom says what it does"
    for lex, _, kind, _why in checks:
        heads = _compound_head(described, lex)
        if heads:
            return kind, Confidence.GUESS, f"its words end in {', '.join(sorted(heads))}, and no atom says what it does"
    if "location" in types or "place" in types:
        return Kind.SURFACE, Confidence.GUESS, "typed as a location"
    return None


def kind_fixed_chest(w, n, r):
    """What opens and closes and that no goal moves nor any atom holds is a chest, even where the
    initial state sets it on a table (a casket on the bench): :func:`kind_chest`. So is what
    shares its type with such a chest, when no goal moves it nor any atom holds it: of two
    cabinets, the problem says only that the first is open (the second is shut, and opens too)."""
    if n in r.moved or n in r.held:
        return None
    if n in r.opened:
        return kind_chest(w, n, r)
    o = next(o for o in w.ts.objects if o.name == n)
    kin = [x.name for x in w.ts.objects if x.type == o.type]
    if any(x in r.arms or x in r.supports or x in r.moved or x in r.held for x in kin):
        return None  # a broad type (one for everything, tables and arms too) says nothing of chests
    peer = next((x for x in kin if x in r.opened), None)
    if peer is None:
        return None
    # its own words say which chest (a safe with a door beside a drawer cabinet), else the peer's
    # kind; a switched peer's button is nothing said of this one
    kind = (_chest_by_words(w, n) or kind_chest(w, peer, r))[0]
    kind = Kind.DOOR if kind == Kind.APPLIANCE else kind
    return kind, Confidence.LIKELY, f"{peer}, of its type ({o.type}), opens and closes, so it does too ({kind.value})"


KIND_RULES: tuple[Callable[..., Any], ...] = (kind_arm, kind_board, kind_fixed_chest, kind_movable, kind_chest,
                                              kind_switched, kind_container, kind_support, kind_station,
                                              kind_words)


def rule_kinds(w: Evidence) -> None:
    """Each object's kind: declared, else by :data:`KIND_RULES` in order."""
    r = object_roles(w)
    for o in w.ts.objects:
        if o.name in w.declared_kinds:
            k = w.declared_kinds[o.name]
            w.kinds[o.name] = ObjectReading(o.name, k, _size(w, o), Confidence.DECLARED,
                                            (f"declared (kind: {k.value})",), True)
            continue
        kind, conf, why = _kind_of(w, o.name, r)
        w.kinds[o.name] = ObjectReading(o.name, kind, _size(w, o), conf, (why,))


def _size(w: Evidence, o) -> str | None:
    """The size class the object's name and description give: large (big, heavy, for two arms),
    tiny, small, or None (nominal); a declared size class (``scene: size_classes:``) wins."""
    declared = (w.ts.scene.get("size_classes") or {}).get(o.name)
    if declared:
        return str(declared)
    ws = words(o.name, o.description)
    if ws & L.BIG_WORDS:
        return "large"
    if ws & L.TINY_WORDS:
        return "tiny"
    if ws & L.SMALL_WORDS:
        return "small"
    return None


def rule_arm_count(w: Evidence) -> None:
    """The platform says how many arms there are: two on the dual-arm platform, at most one on the
    others. Objects called robots beyond that are not arms."""
    arms = [n for n, o in w.kinds.items() if o.kind == Kind.ARM]
    if w.ts.platform == Platform.DUAL_ARM and len(arms) > 2:
        weak = [n for n in arms if w.kinds[n].confidence < Confidence.SURE]
        for n in weak[:len(arms) - 2]:
            w.kinds[n] = replace(w.kinds[n], kind=Kind.ITEM, confidence=Confidence.GUESS, evidence=w.kinds[n].evidence + (
                "but the dual-arm platform has two arms already",))
    if w.ts.platform != Platform.DUAL_ARM and len(arms) > 1:
        weak = sorted(arms, key=lambda n: w.kinds[n].confidence)
        for n in weak[:len(arms) - 1]:
            if w.kinds[n].confidence < Confidence.SURE:
                w.kinds[n] = replace(w.kinds[n], kind=Kind.ITEM, confidence=Confidence.GUESS, evidence=w.kinds[n].evidence + (
                    f"but the {w.ts.platform.value} platform has one arm",))
