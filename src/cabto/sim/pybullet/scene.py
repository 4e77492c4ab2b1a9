"""The PyBullet scene of a task set: where each object stands, how big it is, and the camera.

What each object *is* comes from :mod:`cabto.scene` (kinds, sizes, roles); this module lays the
scene out for the PyBullet platforms (tables side by side, places on the first table, stations
around the room on the mobile platform) and honours the optional ``scene`` hints (positions,
sizes, reach). An object whose kind cannot be built yet is a clear
:class:`~cabto.errors.UnsupportedError`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from cabto.core.tasks import Platform, TaskSet
from cabto.errors import UnsupportedError
from cabto.scene import CHESTS, FIXTURES, MOVABLE, Kind, arm_reach, classify, movable_size, predicate_roles, words

#: The kinds this simulator builds.
BUILT = {Kind.ARM, Kind.SURFACE, Kind.PLACE, Kind.ITEM, Kind.BOX, Kind.VESSEL, Kind.DOOR, Kind.APPLIANCE, Kind.SWITCH}
PARTICLE_RADIUS = 0.0065
#: How far (m, from the arm's base) a top-down grasp reaches with a margin (the IK limit over the
#: table is about 0.80 m, measured), and how close to the base it still works.
REACH_OUT = 0.76
REACH_IN = 0.26
PLACE_PITCH = 0.13  # place centres in a grid, 7 cm squares with 6 cm between them
CROWDED_MOVABLES = 6  # more movable objects than this: a dual-arm scene's side tables grow
ROW_PLACES = 5      # more places than this do not fit a row within reach: they go into a grid
WALL = 0.006      # box wall thickness
VESSEL_WALL = 0.007


@dataclass
class ObjectSpec:
    """One object of the scene: its kind, size (half extents, m), pose and colour."""

    name: str
    kind: Kind
    half: tuple[float, float, float] = (0.02, 0.02, 0.02)
    xy: tuple[float, float] | None = (0.0, 0.0)  # items: a preferred spot, or None
    support: str | None = None  # what it stands on in the initial layout
    rgba: tuple[float, float, float, float] = (0.6, 0.6, 0.6, 1.0)
    yaw: float = 0.0
    mass: float = 0.05


@dataclass
class SceneSpec:
    """The whole scene: platform, arms (name -> base xy) and objects, in creation order."""

    platform: Platform
    arms: dict[str, tuple[float, float]]
    objects: dict[str, ObjectSpec] = field(default_factory=dict)
    reach: dict[str, frozenset[str]] = field(default_factory=dict)  # arm -> surfaces it can work on
    observed_reach: dict[str, frozenset[str]] = field(default_factory=dict)  # arm -> what On(arm, s) says
    table_z: float = 0.0
    camera: tuple[tuple[float, float, float], tuple[float, float, float]] = ((1.2, 0.0, 0.8), (0.45, 0.0, 0.0))
    stands: dict[str, tuple[float, float, float]] = field(default_factory=dict)  # station -> robot x, y, yaw
    capacity: int = 12   # particles that fill a vessel
    particles: int = 0   # particles in the world (liquid is conserved)

    def of(self, kind: Kind) -> list[ObjectSpec]:
        return [o for o in self.objects.values() if o.kind == kind]


COLOURS = {
    "red": (0.85, 0.15, 0.15, 1), "green": (0.2, 0.7, 0.25, 1), "blue": (0.2, 0.35, 0.85, 1),
    "yellow": (0.9, 0.8, 0.15, 1), "orange": (0.95, 0.55, 0.1, 1), "purple": (0.55, 0.25, 0.7, 1),
    "white": (0.95, 0.95, 0.95, 1), "black": (0.1, 0.1, 0.1, 1), "brown": (0.55, 0.35, 0.2, 1),
}
PALETTE = list(COLOURS.values())


def _surface_side(name: str, desc: str) -> float:
    w = words(name, desc)
    if "left" in w:
        return 1.0
    if "right" in w:
        return -1.0
    return 0.0


def build_spec(ts: TaskSet) -> SceneSpec:
    """Lay out the scene of ``ts`` (deterministic: no randomness here)."""
    kinds = classify(ts)
    unbuilt = sorted((n, k.value) for n, k in kinds.items() if k not in BUILT)
    if unbuilt:
        raise UnsupportedError(f"task set {ts.name!r}: the PyBullet simulator cannot build "
                               + ", ".join(f"{n} ({k})" for n, k in unbuilt) + " yet")
    scene = ts.scene_dict()
    descs = {o.name: o.description for o in ts.objects}
    table_z = float(scene.get("table_height", 0.0) or 0.0)
    arms = [n for n, k in kinds.items() if k == Kind.ARM]
    spacing = float(scene.get("arm_spacing", 0.7))
    if ts.platform == Platform.DUAL_ARM:
        if len(arms) != 2:
            raise UnsupportedError(f"task set {ts.name!r}: a dual-arm scene needs exactly two arm objects, "
                                   f"found {len(arms)}")
        arms.sort(key=lambda n: -_surface_side(n, descs[n]) or 0)
        arm_xy = {arms[0]: (0.0, spacing / 2), arms[1]: (0.0, -spacing / 2)}
    else:
        if len(arms) > 1:
            raise UnsupportedError(f"task set {ts.name!r}: a single-arm scene with {len(arms)} arm objects")
        arm_xy = {arms[0] if arms else "robot": (0.0, 0.0)}
    spec = SceneSpec(ts.platform, arm_xy, table_z=table_z)
    for name in arms:
        spec.objects[name] = ObjectSpec(name, Kind.ARM, xy=arm_xy[name])

    # Supports of the initial layout: On(x, s) / In(x, c) in init.
    init_support: dict[str, str] = {}
    roles = predicate_roles(ts)
    for a in sorted(ts.init):
        if roles.get(a.predicate) in ("on", "in") and len(a.args) == 2 and kinds.get(a.args[0]) != Kind.ARM:
            init_support.setdefault(a.args[0], a.args[1])

    # Surfaces: tables side by side (left/centre/right), boards on a table.
    surfaces = [n for n, k in kinds.items() if k == Kind.SURFACE]
    boards = [n for n in surfaces if n in init_support]  # a surface that stands on another one
    tables = [n for n in surfaces if n not in boards]
    if ts.platform == Platform.DUAL_ARM:
        crowded = sum(1 for k in kinds.values() if k in MOVABLE) > CROWDED_MOVABLES
        slots = {1.0: (0.45, spacing / 2 + 0.12), 0.0: (0.55, 0.0), -1.0: (0.45, -spacing / 2 - 0.12)}
        used: dict[float, int] = {}
        at = {a.args[1]: a.args[0] for a in sorted(ts.init) if roles.get(a.predicate) == "on"
              and len(a.args) == 2 and kinds.get(a.args[0]) == Kind.ARM}  # table -> the arm standing at it
        for n in tables:
            side = _surface_side(n, descs[n])
            if not side and n in at and at[n] in arm_xy:  # the arm's own table, on its side
                side = 1.0 if arm_xy[at[n]][1] > 0 else -1.0
            k = used.get(side, 0)
            used[side] = k + 1
            x, y = slots[side]
            carries = any(init_support.get(m) == n and kinds[m] in (Kind.BOX, Kind.SURFACE) for m in kinds)
            wet = any(init_support.get(m) == n and kinds[m] == Kind.VESSEL for m in kinds)
            half = (0.18, 0.28, 0.01) if carries else (0.2, 0.2, 0.01) if wet else (0.14, 0.16, 0.01)
            if crowded and not carries and not wet and side:
                # Room for every movable of the scene (all may end up here): the table grows outwards,
                # its inner edge where it was, so the other arm reaches no more of it than before.
                half = (0.16, 0.28, 0.01)
                y = side * (abs(y) - 0.16 + half[1])
            x += 0.05 if wet else 0.0  # vessels are grasped from the side: keep them away from the base
            spec.objects[n] = ObjectSpec(n, Kind.SURFACE, half=half, xy=(x + 0.3 * k, y),
                                         rgba=(0.72, 0.6, 0.45, 1))
        spec.camera = ((1.3, 0.0, 1.0), (0.45, 0.0, 0.0))
    elif ts.platform == Platform.MOBILE:
        _lay_out_stations(ts, spec, kinds, tables, scene)
    else:
        places_unhinted = [n for n, k in kinds.items() if k == Kind.PLACE and n not in (scene.get("places") or {})]
        on_table = sum(1 for n, k in kinds.items() if k in MOVABLE)
        for k, n in enumerate(tables):
            half, xy = (0.2, 0.36, 0.01), (0.5, 0.8 * k)
            if k == 0 and (len(places_unhinted) > ROW_PLACES or on_table > 8):
                # A crowded scene: the main table grows to what the arm reaches (places in a grid at
                # the far side, the items' free spots nearer the base; see free_spot's reach test).
                half, xy = (0.22, 0.5, 0.01), (0.48, 0.0)
            spec.objects[n] = ObjectSpec(n, Kind.SURFACE, half=half, xy=xy, rgba=(0.72, 0.6, 0.45, 1))
    for k, n in enumerate(boards):
        base = spec.objects[init_support[n]]
        spec.objects[n] = ObjectSpec(n, Kind.SURFACE, half=(0.08, 0.09, 0.005), support=base.name,
                                     xy=(base.xy[0], base.xy[1] - base.half[1] + 0.1 + 0.2 * k),
                                     rgba=(0.4, 0.3, 0.2, 1))

    # Places: marked squares on the (first) table, at hinted or evenly spread positions.
    places = [n for n, k in kinds.items() if k == Kind.PLACE]
    hinted = scene.get("places", {}) or {}
    main = spec.objects[tables[0]] if tables else None
    grid = _place_grid(main, [n for n in places if n not in hinted], spec) if main is not None else {}
    for k, n in enumerate(places):
        if n in hinted:
            xy = tuple(hinted[n])
        elif n in grid:
            xy = grid[n]
        elif main is not None:
            xy = (main.xy[0] + 0.08, main.xy[1] + (k - (len(places) - 1) / 2) * 0.15)
        else:
            raise UnsupportedError(f"task set {ts.name!r}: place {n!r} needs a table to lie on")
        spec.objects[n] = ObjectSpec(n, Kind.PLACE, half=(0.035, 0.035, 0.0005), xy=xy,  # type: ignore[arg-type]
                                     support=main.name if main else None, rgba=(0.3, 0.3, 0.3, 1))

    # Open boxes and items.
    size_hint = scene.get("item_size") or scene.get("block_size")
    item_hints = {**(scene.get("items", {}) or {}), **(scene.get("blocks", {}) or {})}
    for n, k in kinds.items():
        if k not in MOVABLE:
            continue
        w = words(n, descs[n])
        colour = next((COLOURS[c] for c in COLOURS if c in w), PALETTE[len(spec.objects) % len(PALETTE)])
        half, mass = movable_size(k, w, float(size_hint) if size_hint else None)
        sup = init_support.get(n)
        if sup is None or sup not in spec.objects and sup not in kinds:
            sup = tables[0] if tables else None
        spec.objects[n] = ObjectSpec(n, k, half=half, support=sup, rgba=colour, mass=mass)
    # Positions: hinted ones are preferred spots; the others are chosen free at reset time.
    for o in spec.objects.values():
        if o.kind in MOVABLE:
            o.xy = tuple(item_hints[o.name]) if o.name in item_hints else None  # type: ignore[assignment]
    # Liquid: particles per full vessel, and as many in the world as the initial state holds.
    spec.capacity = int(scene.get("particles_per_bottle", 12) or 12)
    vessels = [n for n, k in kinds.items() if k == Kind.VESSEL]
    level = {"full": spec.capacity, "halffull": spec.capacity // 2}
    spec.particles = sum(level.get(roles.get(a.predicate, ""), 0) for a in ts.init if a.args and a.args[0] in vessels)
    if vessels and not spec.particles:
        spec.particles = spec.capacity
    reach = arm_reach(ts, kinds)
    for name in arms:
        on = {a.args[1] for a in ts.init if roles.get(a.predicate) == "on" and a.args[:1] == (name,)}
        spec.reach[name] = reach[name]
        # On(arm, s) is a scene constant: what the initial state says (the paper's convention).
        spec.observed_reach[name] = frozenset(on)
    return spec


def _place_grid(table: ObjectSpec, names: list[str], spec: SceneSpec) -> dict[str, tuple[float, float]]:
    """Positions for more places than fit a row (``ROW_PLACES``): rows across the table from its far
    side towards the arm, each as wide as the arm reaches there (``REACH_OUT``), centred on the table;
    a row nearest the arm is left for the items. ``{}`` when a row is enough (the layout of old)."""
    if len(names) <= ROW_PLACES:
        return {}
    bx, by = next(iter(spec.arms.values()))
    half_place = 0.035
    x_far = table.xy[0] + table.half[0] - half_place - 0.025
    out: dict[str, tuple[float, float]] = {}
    rest = list(names)
    x = x_far
    while rest:
        if x - half_place < table.xy[0] - table.half[0] + 0.12:  # keep a strip for the items
            raise UnsupportedError(f"{len(names)} places do not fit on table {table.name!r} within the arm's "
                                   "reach; give their positions in the task set's scene: places")
        # half the row's width: on the table, and every centre within reach of the arm's base
        wide = min(table.half[1] - half_place - 0.02,
                   math.sqrt(max(0.0, (REACH_OUT - 0.02) ** 2 - (x - bx) ** 2)) - abs(table.xy[1] - by))
        per_row = max(1, int(2 * wide / PLACE_PITCH) + 1)
        row, rest = rest[:per_row], rest[per_row:]
        for j, n in enumerate(row):
            out[n] = (round(x, 4), round(table.xy[1] + (j - (len(row) - 1) / 2) * PLACE_PITCH, 4))
        x -= PLACE_PITCH + 0.01
    return out


STAND_OFF = 0.5  # how far in front of a station the mobile robot stands


def _lay_out_stations(ts, spec: SceneSpec, kinds, tables: list[str], scene) -> None:
    """Mobile platform: tables and fixtures stand at stations around the room, fronts facing its
    centre; the robot drives to a stand pose in front of each."""
    hinted = scene.get("stations", {}) or {}
    stations = tables + [n for n, k in kinds.items() if k in FIXTURES]
    free = [n for n in stations if n not in hinted]
    for i, n in enumerate(stations):
        if n in hinted:
            x, y = (float(v) for v in hinted[n])
        else:
            a = 2 * math.pi * free.index(n) / max(1, len(free))
            x, y = 1.1 * math.cos(a), 1.1 * math.sin(a)
        r = math.hypot(x, y) or 1.0
        facing = math.atan2(-y, -x)  # the front looks at the room's centre
        k = kinds[n]
        if k == Kind.SURFACE:
            o = ObjectSpec(n, k, half=(0.2, 0.2, 0.01), xy=(x, y), rgba=(0.72, 0.6, 0.45, 1))
        elif k in CHESTS:
            o = ObjectSpec(n, k, half=(0.12, 0.2, 0.08), xy=(x, y), yaw=facing, rgba=(0.85, 0.85, 0.8, 1))
        else:
            o = ObjectSpec(n, k, half=(0.06, 0.06, 0.1), xy=(x, y), yaw=facing)
        spec.objects[n] = o
        ux, uy = x / r, y / r
        off = o.half[0] + 0.4 if k in CHESTS else STAND_OFF  # room to grasp the lid's handle head-on
        spec.stands[n] = (x - ux * off, y - uy * off, math.atan2(uy, ux))
    spec.camera = ((0.0, -0.3, 3.2), (0.0, 0.0, 0.0))


def yaw_of(quat) -> float:
    x, y, z, w = quat
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
