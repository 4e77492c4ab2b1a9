"""The physical kinds of objects a simulator builds (no dependencies: every layer above may use it)."""

from __future__ import annotations

from enum import Enum


class Kind(str, Enum):
    """What an object is physically."""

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
