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
from cabto.scene.roles import predicate_roles


class Kind(str, Enum):
    ARM = "arm"              # a robot arm (the platform's)
    SURFACE = "surface"      # a table or board things stand on
    PLACE = "place"          # a marked area on a surface
    ITEM = "item"            # a graspable object (cube, brick, small box, book...)
    BOX = "box"              # an open container items are put in
    VESSEL = "vessel"        # a cup or bottle with liquid
    DOOR = "door"            # a container with a hinged door (cabinet, fridge)
    APPLIANCE = "appliance"  # a door and an on/off button (oven, microwave)
    SWITCH = "switch"        # an on/off button (light, radio)


FIXTURES = (Kind.DOOR, Kind.APPLIANCE, Kind.SWITCH)
CHESTS = (Kind.DOOR, Kind.APPLIANCE)
MOVABLE = (Kind.ITEM, Kind.BOX, Kind.VESSEL)

_WORD = re.compile(r"[a-z]+")


def words(*texts: str) -> set[str]:
    """The lower-case words of ``texts`` (``big_box`` is two words)."""
    out: set[str] = set()
    for t in texts:
        out.update(_WORD.findall(t.lower().replace("_", " ")))
    return out


def object_roles(ts: TaskSet) -> tuple[set[str], set[str], set[str]]:
    """Objects that move (first argument of On/In/Holding), support things, contain things."""
    movers, supports, containers = set(), set(), set()
    atoms = set(ts.init)
    for _, g in ts.goals:
        atoms |= g
    roles = predicate_roles(ts)
    for a in atoms:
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


def classify(ts: TaskSet) -> dict[str, Kind]:
    """Each object's physical kind, from its types, name, description and roles."""
    movers, supports, containers = object_roles(ts)
    out: dict[str, Kind] = {}
    for o in ts.objects:
        types = set(ts.types.ancestors(o.type))
        tw = words(o.name, *types)     # what the object is called and typed as
        w = tw | words(o.description)  # descriptions mention other things too ("on the left table")
        if tw & {"robot", "arm", "franka", "panda", "gripper"}:
            kind = Kind.ARM
        elif o.name in movers and not (o.name in supports and tw & {"board", "table", "surface", "shelf", "bench"}):
            if w & {"cup", "bottle", "glass", "mug", "jug", "vessel", "milk"} or "vessel" in types:
                kind = Kind.VESSEL
            elif o.name in containers:
                kind = Kind.BOX
            else:
                kind = Kind.ITEM
        elif tw & {"board", "table", "surface", "shelf", "counter", "desk", "bench", "workbench"}:
            kind = Kind.SURFACE
        elif tw & {"oven", "microwave", "dishwasher", "toaster"} or "appliance" in types:
            kind = Kind.APPLIANCE
        elif tw & {"door", "fridge", "cabinet", "cupboard", "wardrobe"}:
            kind = Kind.DOOR
        elif tw & {"light", "radio", "lamp", "switch", "button", "tv", "television"}:
            kind = Kind.SWITCH
        elif o.name in containers or tw & {"box", "container", "bin", "basket", "tray"}:
            kind = Kind.BOX
        elif "place" in types or tw & {"place", "spot", "area", "region", "zone"} or \
                (w & {"marked", "square"} and o.name not in supports):
            kind = Kind.PLACE
        elif o.name in supports or w & {"table", "surface", "board", "shelf", "counter", "desk", "bench"}:
            kind = Kind.SURFACE
        elif "location" in types:
            kind = Kind.SURFACE
        else:
            kind = Kind.ITEM
        out[o.name] = kind
    return out
