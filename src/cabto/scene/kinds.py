"""What each object of a task set is physically (its kind), from what the file gives.

A task set does not say that ``a`` is a cube or that ``place_a`` is a marked square; the kind is
inferred from the type hierarchy, the object's name and description, and the roles the object
plays in the initial state and goals (what stands on what). The inference is general, not a table
of the paper's task sets, so unseen task sets get kinds too. Any simulator may build from it.
"""

from __future__ import annotations

import re
from enum import Enum

from cabto.core.tasks import TaskSet
from cabto.scene.orientation import canonical, flip, reversed_predicates
from cabto.scene.roles import predicate_roles


class Kind(str, Enum):
    ARM = "arm"              # a robot arm (the platform's)
    SURFACE = "surface"      # a table or board things stand on
    PLACE = "place"          # a marked area on a surface
    ITEM = "item"            # a graspable object (cube, brick, small box, book...)
    BOX = "box"              # an open container items are put in
    VESSEL = "vessel"        # a cup or bottle with liquid
    DOOR = "door"            # a container with a hinged door (cabinet, fridge)
    DRAWER = "drawer"        # a cabinet with a drawer that slides open and shut
    APPLIANCE = "appliance"  # a door and an on/off button (oven, microwave)
    SWITCH = "switch"        # an on/off button (light, radio)


FIXTURES = (Kind.DOOR, Kind.DRAWER, Kind.APPLIANCE, Kind.SWITCH)
#: Fixtures things are put in, that open and close (a hinged lid or door, or a drawer).
CHESTS = (Kind.DOOR, Kind.DRAWER, Kind.APPLIANCE)
MOVABLE = (Kind.ITEM, Kind.BOX, Kind.VESSEL)

_WORD = re.compile(r"[a-z]+")


#: What a vessel (a container of liquid) is called.
VESSEL_WORDS = frozenset({"cup", "bottle", "glass", "mug", "jug", "vessel", "milk", "pitcher", "kettle", "flask",
                          "beaker", "carafe", "decanter", "tumbler", "teapot"})

#: What a surface is called or typed as.
SURFACE_WORDS = frozenset({"board", "table", "surface", "shelf", "counter", "desk", "bench", "workbench", "pallet"})


#: What a place (a marked spot on a surface, for one thing) is called or typed as.
PLACE_WORDS = frozenset({"place", "spot", "area", "region", "zone", "slot", "pigeonhole", "mat", "coaster", "target",
                         "mark", "marker"})


def words(*texts: str) -> set[str]:
    """The lower-case words of ``texts`` (``big_box`` is two words)."""
    out: set[str] = set()
    for t in texts:
        out.update(_WORD.findall(t.lower().replace("_", " ")))
    return out


def object_roles(ts: TaskSet) -> tuple[set[str], set[str], set[str]]:
    """Objects that move (rest on or in something, or are held), support things, contain things."""
    movers, supports, containers = set(), set(), set()
    roles = predicate_roles(ts)
    for a in _atoms(ts):
        key = roles.get(a.predicate)
        if key == "on" and len(a.args) == 2:
            movers.add(a.args[0])
            supports.add(a.args[1])
        elif key == "in" and len(a.args) == 2:
            movers.add(a.args[0])
            containers.add(a.args[1])
        elif key == "holding" and a.args:
            movers.add(a.args[-1])
    return movers, supports, containers


def _atoms(ts: TaskSet) -> set:
    """The atoms of the initial state and of every goal, a support's or container's first when the
    task set says it the other way round (``Supports(desk, book)``: cabto.scene.orientation)."""
    ts = canonical(ts)
    return set(ts.init).union(*(g for _, g in ts.goals))


def holder_types(ts: TaskSet) -> set[str]:
    """The types whose objects hold things: the first parameter of a two-argument holding predicate
    (``IsHolding(agent, item)``) or of a one-argument hand-empty one (``HandEmpty(agent)``)."""
    roles = predicate_roles(ts)
    out = set()
    for p in ts.predicates:
        role = roles.get(p.name)
        if (role == "holding" and p.arity == 2) or (role == "handempty" and p.arity == 1):
            if p.params[0].type != "object":
                out.add(p.params[0].type)
    return out


def declared_kinds(ts: TaskSet) -> dict[str, Kind]:
    """The kinds the task set declares (``kind:`` of an object, kept in ``scene: kinds:``)."""
    raw = ts.scene_dict().get("kinds") or {}
    return {str(n): Kind(k) for n, k in raw.items()}


def classify(ts: TaskSet) -> dict[str, Kind]:
    """Each object's physical kind, from its declaration, else its types, name, description and roles."""
    return {n: k for n, (k, _) in explain_kinds(ts).items()}


def explain_kinds(ts: TaskSet) -> dict[str, tuple[Kind, str]]:
    """Each object's kind and the evidence that decided it. A declared kind always wins; a
    declaration that an atom contradicts (a surface that is held) is an error naming both."""
    movers, supports, containers = object_roles(ts)
    declared = declared_kinds(ts)
    _check_declarations(ts, declared)
    holders = holder_types(ts)
    # the types of what things rest on and that never moves (a bench): an object of such a type that
    # stands on one of them is a board on a table (a pallet on the floor table), not an item
    table_types = {o.type for o in ts.objects if o.name in supports and o.name not in movers}
    # what a fill level is said of holds liquid (HalfFilled(glassware): a flask is a vessel)
    roles = predicate_roles(ts)
    vessel_types = {p.params[0].type for p in ts.predicates if p.arity == 1 and roles.get(p.name) in ("full", "halffull")
                    and p.params[0].type != "object"}
    # what is switched on or off, and what opens or closes, by the atoms (an object both switched and
    # opened, or switched and things put in it, is an appliance: a door, an interior and a button)
    atoms = _atoms(ts)
    switched = {a.args[0] for a in atoms if roles.get(a.predicate) in ("switchedon", "switchedoff") and a.args}
    opened = {a.args[0] for a in atoms if roles.get(a.predicate) in ("open", "closed") and a.args}
    # what is said to be empty but holds nothing inside: a spot that takes one thing (Vacant(slot))
    emptied = {a.args[0] for a in atoms if roles.get(a.predicate) == "empty" and len(a.args) == 1}
    out: dict[str, tuple[Kind, str]] = {}
    for o in ts.objects:
        if o.name in declared:
            out[o.name] = (declared[o.name], f"declared (kind: {declared[o.name].value})")
            continue
        types = set(ts.types.ancestors(o.type))
        tw = words(o.name, *types)     # what the object is called and typed as
        w = tw | words(o.description)  # descriptions mention other things too ("on the left table")
        if tw & {"robot", "arm", "franka", "panda", "gripper"}:
            kind, why = Kind.ARM, f"called or typed as an arm ({', '.join(sorted(tw & {'robot', 'arm', 'franka', 'panda', 'gripper'}))})"
        elif types & holders:
            kind, why = Kind.ARM, f"its type {sorted(types & holders)[0]} is the holder of a holding predicate"
        elif o.name in movers and o.name in supports and o.type in table_types and o.type not in holders:
            kind, why = Kind.SURFACE, f"stands on a surface, and its type {o.type} is that of the surfaces"
        elif o.name in movers and not (o.name in supports and tw & SURFACE_WORDS):
            if w & VESSEL_WORDS or "vessel" in types:
                kind, why = Kind.VESSEL, "moves (On/In/held) and is called a vessel"
            elif types & vessel_types:
                kind, why = Kind.VESSEL, f"moves, and a fill level is said of its type {sorted(types & vessel_types)[0]}"
            elif o.name in containers or tw & {"crate", "carton"}:
                kind, why = Kind.BOX, "moves, and things are in it" if o.name in containers else "moves, called a crate"
            else:
                kind, why = Kind.ITEM, "moves (rests on or in something, or is held)"
        elif tw & SURFACE_WORDS:
            kind, why = Kind.SURFACE, "called or typed as a surface"
        elif tw & {"oven", "microwave", "dishwasher", "toaster"} or "appliance" in types:
            kind, why = Kind.APPLIANCE, "called or typed as an appliance"
        elif o.name in switched and (o.name in opened or o.name in containers):
            kind, why = Kind.APPLIANCE, ("switched on or off, and opened or closed" if o.name in opened
                                         else "switched on or off, and things are in it")
        elif w & {"door", "lid"} and w & {"button", "switch"} and not tw & {"light", "lamp", "radio"}:
            kind, why = Kind.APPLIANCE, "described with a door and a button"
        elif w & {"drawer", "drawers"} and not tw & {"oven", "microwave", "fridge", "door"}:
            kind, why = Kind.DRAWER, "called, typed or described as a drawer"
        elif tw & {"door", "fridge", "cabinet", "cupboard", "wardrobe", "safe", "locker"} or "door" in w:
            kind, why = Kind.DOOR, "called, typed or described as something with a door"
        elif tw & {"light", "radio", "lamp", "switch", "button", "tv", "television"}:
            kind, why = Kind.SWITCH, "called or typed as a switch"
        elif o.name in switched and o.name not in supports:
            kind, why = Kind.SWITCH, "switched on or off"
        elif o.name in containers or (tw & {"box", "container", "bin", "basket", "tray", "crate", "carton"}
                                      and o.name not in supports):  # a tray things only stand on: a surface
            kind, why = Kind.BOX, "things are in it, or called a container"
        elif "place" in types or tw & PLACE_WORDS or \
                (w & {"marked", "square"} and o.name not in supports):
            kind, why = Kind.PLACE, "called or typed as a place"
        elif o.name in supports and o.name in emptied and o.name not in containers and not tw & SURFACE_WORDS:
            kind, why = Kind.PLACE, "things stand on it, and it is said to be empty (a spot for one thing)"
        elif o.name in supports or w & {"table", "surface", "board", "shelf", "counter", "desk", "bench"}:
            kind, why = Kind.SURFACE, "things stand on it" if o.name in supports else "described as a surface"
        elif "location" in types:
            kind, why = Kind.SURFACE, "typed as a location"
        else:
            kind, why = Kind.ITEM, "nothing says otherwise"
        out[o.name] = (kind, why)
    return out


#: What a declared kind cannot do: be held (``holding``), hold (``holder``), rest on or in something.
_CANNOT = {
    Kind.ARM: {"held"}, Kind.SURFACE: {"held"}, Kind.PLACE: {"held", "rests"},
    Kind.DOOR: {"held", "rests"}, Kind.DRAWER: {"held", "rests"}, Kind.APPLIANCE: {"held", "rests"}, Kind.SWITCH: {"held", "rests"},
    Kind.ITEM: {"holds"}, Kind.BOX: {"holds"}, Kind.VESSEL: {"holds"},
}


def _check_declarations(ts: TaskSet, declared: dict[str, Kind]) -> None:
    from cabto.errors import InputError

    if not declared:
        return
    names = {o.name for o in ts.objects}
    for n in declared:
        if n not in names:
            raise InputError(f"scene kinds: {n!r} is not an object of the task set", field=f"scene.kinds.{n}")
    roles = predicate_roles(ts)
    for a in sorted(_atoms(ts)):
        role = roles.get(a.predicate)
        uses: list[tuple[str, str]] = []
        if role == "holding" and a.args:
            uses.append((a.args[-1], "held"))
            if len(a.args) == 2:
                uses.append((a.args[0], "holds"))
        elif role in ("on", "in") and len(a.args) == 2:
            uses.append((a.args[0], "rests"))
        for name, use in uses:
            k = declared.get(name)
            if k is not None and use in _CANNOT.get(k, set()):
                verb = {"held": "is held", "holds": "holds something", "rests": "rests on or in something"}[use]
                said = next(iter(flip({a}, reversed_predicates(ts))))  # in the task set's own order
                raise InputError(f"object {name!r} is declared a {k.value}, but {said} says it {verb}",
                                 field=f"objects.{name}.kind")
