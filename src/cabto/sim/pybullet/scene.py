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
from cabto.errors import InputError, UnsupportedError
from cabto.scene import (
    CHESTS, COLOURS, FIXTURES, MOVABLE, Kind, arm_reach, arm_sides, classify, declared_geometry, fixture_arms, grounds,
    movable_sizes, place_tables, predicate_roles, side_of, table_sides, plain_words,
)
from cabto.scene.layout import named_table
from cabto.scene.orientation import canonical
from cabto.sim.pybullet.fixtures import ChestGeometry, DrawerGeometry

#: The kinds this simulator builds.
BUILT = {Kind.ARM, Kind.SURFACE, Kind.PLACE, Kind.ITEM, Kind.BOX, Kind.VESSEL, Kind.DOOR, Kind.DRAWER, Kind.APPLIANCE, Kind.SWITCH}
PARTICLE_RADIUS = 0.0065
CENTRE_ROW_X = 0.45  # m in front of two arms: the centre of a row of tables between them
#: How far (m, from the arm's base) a top-down grasp reaches with a margin (the IK limit over the
#: table is about 0.80 m, measured), and how close to the base it still works.
REACH_OUT = 0.76
REACH_IN = 0.26
PLACE_PITCH = 0.13  # place centres in a grid, 7 cm squares with 6 cm between them
CROWDED_MOVABLES = 6  # more movable objects than this: a dual-arm scene's side tables grow
DUAL_ROW_PLACES = 4  # places a row of a dual-arm table holds within reach (its width)
ROW_PLACES = 5      # more places than this do not fit a row within reach: they go into a grid
WALL = 0.006      # box wall thickness
VESSEL_WALL = 0.007


@dataclass
class BodySpec:
    """One object of the scene: its kind, size (half extents, m), pose and colour."""

    name: str
    kind: Kind
    half: tuple[float, float, float] = (0.02, 0.02, 0.02)
    xy: tuple[float, float] | None = (0.0, 0.0)  # items: a preferred spot, or None
    support: str | None = None  # what it stands on in the initial layout
    #: a table standing on the ground (a floor, :func:`~cabto.scene.grounds`): laid out where tables
    #: are, not on it; that it stands on it is a scene constant, observed as the initial state says
    stands_on: str | None = None
    rgba: tuple[float, float, float, float] = (0.6, 0.6, 0.6, 1.0)
    yaw: float = 0.0
    mass: float = 0.05


@dataclass
class SceneSpec:
    """The whole scene: platform, arms (name -> base xy) and objects, in creation order."""

    platform: Platform
    arms: dict[str, tuple[float, float]]
    objects: dict[str, BodySpec] = field(default_factory=dict)
    reach: dict[str, frozenset[str]] = field(default_factory=dict)  # arm -> surfaces it can work on
    observed_reach: dict[str, frozenset[str]] = field(default_factory=dict)  # arm -> what On(arm, s) says
    table_z: float = 0.0
    camera: tuple[tuple[float, float, float], tuple[float, float, float]] = ((1.2, 0.0, 0.8), (0.45, 0.0, 0.0))
    stands: dict[str, tuple[float, float, float]] = field(default_factory=dict)  # station -> robot x, y, yaw
    capacity: int = 12   # particles that fill a vessel
    particles: int = 0   # particles in the world (liquid is conserved)
    room: dict[str, int] = field(default_factory=dict)  # chest -> things it holds (a row across it)

    def of(self, kind: Kind) -> list[BodySpec]:
        return [o for o in self.objects.values() if o.kind == kind]


PALETTE = list(COLOURS.values())


def build_spec(ts: TaskSet) -> SceneSpec:
    """Lay out the scene of ``ts`` (deterministic: no randomness here)."""
    ts = canonical(ts)  # a support first (Supports(desk, book)) read the other way round
    kinds = classify(ts)
    unbuilt = sorted((n, k.value) for n, k in kinds.items() if k not in BUILT)
    if unbuilt:
        raise UnsupportedError(f"task set {ts.name!r}: the PyBullet simulator cannot build "
                               + ", ".join(f"{n} ({k})" for n, k in unbuilt) + " yet")
    scene = ts.scene_dict()
    geo = declared_geometry(ts)
    for n, g in geo.items():
        if kinds.get(n) == Kind.ARM:
            field = "size" if g.size else "position" if g.position else "colour"
            raise InputError(f"{n} is an arm: the platform decides its size, colour and position",
                             field=f"objects.{n}.{field}")
    # declared positions are hints like the scene's own (places:, items:, stations:), and win over them
    scene = dict(scene)
    for key, ks in (("places", (Kind.PLACE,)), ("items", MOVABLE), ("stations", (Kind.SURFACE,) + FIXTURES)):
        pos = {n: g.position for n, g in geo.items() if g.position is not None and kinds.get(n) in ks}
        if pos:
            scene[key] = {**(scene.get(key) or {}), **pos}
    descs = {o.name: o.description for o in ts.objects}
    table_z = float(scene.get("table_height", 0.0) or 0.0)
    arms = [n for n, k in kinds.items() if k == Kind.ARM]
    spacing = float(scene.get("arm_spacing", 0.7))
    if ts.platform == Platform.DUAL_ARM:
        if len(arms) != 2:
            raise UnsupportedError(f"task set {ts.name!r}: a dual-arm scene needs exactly two arm objects, "
                                   f"found {len(arms)}")
        arm_side = arm_sides(ts, kinds)
        arms.sort(key=lambda a: -arm_side[a])  # the left arm first
        arm_xy = {a: (0.0, arm_side[a] * spacing / 2) for a in arms}
    else:
        if len(arms) > 1:
            raise UnsupportedError(f"task set {ts.name!r}: a single-arm scene with {len(arms)} arm objects")
        arm_xy = {arms[0] if arms else "robot": (0.0, 0.0)}
    spec = SceneSpec(ts.platform, arm_xy, table_z=table_z)
    for name in arms:
        spec.objects[name] = BodySpec(name, Kind.ARM, xy=arm_xy[name])
    roles = predicate_roles(ts)
    # A chest holds three things, or as many as the initial state or a goal puts in it (up to
    # CHEST_ROOM_MAX): it is made wide enough for a row of them (_fixture). A goal's count includes
    # what the initial state has in it and the goal puts nowhere else (a toolbox that already holds
    # a tape measure, and three tools go in).
    for n, k in kinds.items():
        if k in CHESTS:
            inside = {a.args[0] for a in ts.init if roles.get(a.predicate) == "in" and a.args[1:] == (n,)}
            counts = [(len(inside), "the initial state")]
            for gn, g in ts.goals:
                elsewhere = {a.args[0] for a in g if roles.get(a.predicate) in ("on", "in") and len(a.args) == 2
                             and a.args[1] != n}
                put = {a.args[0] for a in g if roles.get(a.predicate) == "in" and a.args[1:] == (n,)}
                counts.append((len(put | (inside - elsewhere)), f"goal {gn!r}"))
            most, where = max(counts, key=lambda c: c[0])
            if most > CHEST_ROOM_MAX:
                raise UnsupportedError(f"{where} puts {most} things in {n}, and this simulator builds a chest for "
                                       f"at most {CHEST_ROOM_MAX} (a row across it): split the goal, or put them "
                                       "into more than one container", field="goals" if where != "the initial state"
                                       else "init")
            spec.room[n] = min(max(3, most), CHEST_ROOM_MAX)

    # Supports of the initial layout: On(x, s) / In(x, c) in init.
    init_support: dict[str, str] = {}
    for a in sorted(ts.init):
        if roles.get(a.predicate) in ("on", "in") and len(a.args) == 2 and kinds.get(a.args[0]) != Kind.ARM:
            init_support.setdefault(a.args[0], a.args[1])

    # Surfaces: tables side by side (left/centre/right), boards on a table.
    surfaces = [n for n, k in kinds.items() if k == Kind.SURFACE]
    ground = grounds(ts, kinds)  # a floor: what stands on it is a table of its own
    boards = [n for n in surfaces if n in init_support and init_support[n] not in ground]  # on another surface
    tables = [n for n in surfaces if n not in boards]
    if ts.platform != Platform.MOBILE:  # the patch of floor is not the main table (that bears the things)
        tables.sort(key=lambda n: n in ground)
    if ts.platform == Platform.DUAL_ARM:
        crowded = sum(1 for k in kinds.values() if k in MOVABLE) > CROWDED_MOVABLES
        slots = {1.0: (0.45, spacing / 2 + 0.12), 0.0: (0.55, 0.0), -1.0: (0.45, -spacing / 2 - 0.12)}
        used: dict[float, int] = {}
        at = {a.args[1]: a.args[0] for a in sorted(ts.init) if roles.get(a.predicate) == "on"
              and len(a.args) == 2 and kinds.get(a.args[0]) == Kind.ARM}  # table -> the arm standing at it
        sides = table_sides(ts, kinds)  # the arm's own table on its side, unless its words say
        place_table = place_tables(ts, kinds)
        centre = [t for t in tables if sides[t] == 0.0 and t not in ground]
        row_y = _row(centre, lambda t: _dual_half(t, init_support, kinds, True)[1])
        for n in tables:
            side = sides[n]
            if n in ground:  # the patch of floor: a side no other table takes (both arms stand on it)
                side = next((sd for sd in (1.0, -1.0) if not any(sides[t] == sd for t in tables if t not in ground)),
                            side)
            k = used.get(side, 0)
            used[side] = k + 1
            x, y = slots[side]
            carries = any(init_support.get(m) == n and kinds[m] in (Kind.BOX, Kind.SURFACE) for m in kinds)
            wet = any(init_support.get(m) == n and kinds[m] == Kind.VESSEL for m in kinds)
            half = _dual_half(n, init_support, kinds, False)
            if (crowded or n in place_table.values()) and not carries and not wet and side:
                # Room for every movable of the scene (all may end up here): the table grows outwards,
                # its inner edge where it was, so the other arm reaches no more of it than before;
                # more places than two rows hold (DUAL_ROW_PLACES) make it deeper, for a third row,
                # as do two rows of places beside more items than the strip nearest the arm holds.
                n_places = sum(1 for t in place_table.values() if t == n)
                n_items = sum(1 for m, t in init_support.items() if t == n and kinds.get(m) in MOVABLE)
                deep = n_places > 2 * DUAL_ROW_PLACES or (n_places > DUAL_ROW_PLACES and n_items > CROWDED_MOVABLES)
                half = (0.22 if deep else 0.16, 0.28, 0.01)
                y = side * (abs(y) - 0.16 + half[1])
            if side == 0.0 and len(centre) > 1 and n in centre:
                # tables between the arms (none stands at them, no word says a side): a row across the
                # front, not one behind the other out of reach (two stand within both arms' reach)
                half = _dual_half(n, init_support, kinds, True)
                x, y, k = CENTRE_ROW_X, row_y[n], 0
            x += 0.05 if wet else 0.0  # vessels are grasped from the side: keep them away from the base
            spec.objects[n] = _declared(BodySpec(n, Kind.SURFACE, half=half, xy=(x + 0.3 * k, y),
                                                   rgba=(0.72, 0.6, 0.45, 1)), geo.get(n))
        if len(centre) > 1:  # a side table keeps 2 cm clear of the row between the arms
            edge = max(abs(spec.objects[t].xy[1]) + spec.objects[t].half[1] for t in centre) + 0.02
            for t in tables:
                o = spec.objects[t]
                if t not in centre and geo.get(t) is None and abs(o.xy[1]) - o.half[1] < edge:
                    sd = 1.0 if o.xy[1] >= 0 else -1.0
                    o.xy = (o.xy[0], sd * (edge + o.half[1]))
        spec.camera = ((1.3, 0.0, 1.0), (0.45, 0.0, 0.0))
        bases = {n: arm_xy[at[n]] if at.get(n) in arm_xy else min(arm_xy.values(), key=lambda b: abs(b[1] - sides[n]))
                 for n in tables}
        _lay_out_fixtures(spec, kinds, geo, fixture_arms(ts, kinds))
        if any(k in FIXTURES for k in kinds.values()):  # fixtures beside the arms: step back to show them
            spec.camera = ((1.7, 0.0, 1.9), (0.15, 0.0, 0.0))
    elif ts.platform == Platform.MOBILE:
        _lay_out_stations(ts, spec, kinds, tables, scene, geo)
    else:
        # the main table, where the places lie, is the one their descriptions name most ("square e1
        # on the chessboard"), else the first
        named = [t for n, k in kinds.items() if k == Kind.PLACE and (t := named_table(ts, n, tables))]
        if named:
            top = max(set(named), key=lambda t: (named.count(t), -tables.index(t)))
            tables.sort(key=lambda t: t != top)
        places_unhinted = [n for n, k in kinds.items() if k == Kind.PLACE and n not in (scene.get("places") or {})]
        on_table = sum(1 for n, k in kinds.items() if k in MOVABLE)
        free = [n for n in tables if n not in geo or geo[n].position is None]  # laid out here
        if len(free) > len(SIDE_TABLES) + 1:
            raise UnsupportedError(f"task set {ts.name!r}: {len(free)} tables do not fit around one fixed arm "
                                   f"(at most {len(SIDE_TABLES) + 1}); give their positions: in the task set")
        slots = list(SIDE_TABLES)
        for n in tables:
            k = free.index(n) if n in free else 0
            if k == 0:
                half, xy = (0.2, 0.36, 0.01), (0.5, 0.0)
            else:  # the next side slot, on the side the table's words say if they say one
                side = side_of(n, descs[n])
                # the ground (a patch of floor) behind the arm, leaving its sides to the fixtures
                slot = next((t for t in slots if side * t[1][1] > 0), slots[-1] if n in ground else slots[0])
                slots.remove(slot)
                half, xy = slot
            if k == 0 and (len(places_unhinted) > ROW_PLACES or on_table > 8):
                # A crowded scene: the main table grows to what the arm reaches (places in a grid at
                # the far side, the items' free spots nearer the base; see free_spot's reach test).
                half, xy = (0.22, 0.5, 0.01), (0.48, 0.0)
            spec.objects[n] = _declared(BodySpec(n, Kind.SURFACE, half=half, xy=xy, rgba=(0.72, 0.6, 0.45, 1)),
                                        geo.get(n))
        _lay_out_fixtures(spec, kinds, geo)
    # A fixture the initial state sets on a surface (a casket on the bench) stands beside it; that
    # it is on it is a scene constant, observed as the initial state says (as a board's table is).
    for n, k in kinds.items():
        if k in FIXTURES and kinds.get(init_support.get(n, "")) == Kind.SURFACE and n in spec.objects:
            spec.objects[n].support = init_support[n]
    for n in tables:
        if init_support.get(n) in ground:
            spec.objects[n].stands_on = init_support[n]
    for k, n in enumerate(boards):
        base = spec.objects[init_support[n]]
        spec.objects[n] = _declared(BodySpec(n, Kind.SURFACE, half=(0.08, 0.09, 0.005), support=base.name,
                                               xy=(base.xy[0], base.xy[1] - base.half[1] + 0.1 + 0.2 * k),
                                               rgba=(0.4, 0.3, 0.2, 1)), geo.get(n))

    # Places: marked squares on the (first) table, at hinted or evenly spread positions; on the
    # dual-arm platform on the table their words say (else the first), in a grid each.
    places = [n for n, k in kinds.items() if k == Kind.PLACE]
    hinted = scene.get("places", {}) or {}
    main = spec.objects[tables[0]] if tables else None
    if ts.platform == Platform.DUAL_ARM:
        grid = {}
        for t in tables:
            on_t = [n for n in places if place_table.get(n) == t]
            if on_t:
                grid.update(_place_grid(spec.objects[t], on_t, bases[t], always=True, strip=0.06))
    else:
        grid = _place_grid(main, [n for n in places if n not in hinted], next(iter(spec.arms.values()))) \
            if main is not None else {}
    for k, n in enumerate(places):
        if n in hinted:
            xy = tuple(hinted[n])
        elif n in grid:
            xy = grid[n]
        elif main is not None:
            xy = (main.xy[0] + 0.08, main.xy[1] + (k - (len(places) - 1) / 2) * 0.15)
        else:
            raise UnsupportedError(f"task set {ts.name!r}: place {n!r} needs a table to lie on")
        table = place_table.get(n) if ts.platform == Platform.DUAL_ARM else None
        spec.objects[n] = _declared(BodySpec(n, Kind.PLACE, half=(0.035, 0.035, 0.0005), xy=xy,  # type: ignore[arg-type]
                                               support=table or (main.name if main else None),
                                               rgba=(0.3, 0.3, 0.3, 1)), geo.get(n))

    # Open boxes and items.
    item_hints = {**(scene.get("items", {}) or {}), **(scene.get("blocks", {}) or {})}
    sizes = movable_sizes(ts, kinds)
    for n, k in kinds.items():
        if k not in MOVABLE:
            continue
        w = plain_words(n, descs[n])
        colour = next((COLOURS[c] for c in COLOURS if c in w), PALETTE[len(spec.objects) % len(PALETTE)])
        half, mass = sizes[n]
        sup = init_support.get(n)
        if sup is None or sup not in spec.objects and sup not in kinds:
            sup = tables[0] if tables else None
        spec.objects[n] = _declared(BodySpec(n, k, half=half, support=sup, rgba=colour, mass=mass), geo.get(n))
    # Positions: hinted ones are preferred spots; the others are chosen free at reset time.
    for o in spec.objects.values():
        if o.kind in MOVABLE:
            o.xy = tuple(item_hints[o.name]) if o.name in item_hints else None  # type: ignore[assignment]
    for n, g in geo.items():  # a declared position must be on what the object stands on
        o, sup = spec.objects.get(n), spec.objects.get(init_support.get(n, ""))
        if g.position is None or o is None or o.kind not in MOVABLE + (Kind.PLACE,) or sup is None \
                or sup.kind not in (Kind.SURFACE, Kind.PLACE):
            continue
        if o.kind == Kind.PLACE:
            sup = spec.objects.get(o.support or "")
            if sup is None:
                continue
        if abs(g.position[0] - sup.xy[0]) > sup.half[0] or abs(g.position[1] - sup.xy[1]) > sup.half[1]:
            lo = (round(sup.xy[0] - sup.half[0], 3), round(sup.xy[1] - sup.half[1], 3))
            hi = (round(sup.xy[0] + sup.half[0], 3), round(sup.xy[1] + sup.half[1], 3))
            raise InputError(f"{n} at {list(g.position)} is not on {sup.name}, which spans x {lo[0]}..{hi[0]}, "
                             f"y {lo[1]}..{hi[1]}", field=f"objects.{n}.position")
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


def _dual_half(n: str, init_support: dict[str, str], kinds, crowded_row: bool) -> tuple[float, float, float]:
    """Half extents (m) of a dual-arm table: room for a box or board it carries, for vessels and the
    hand that grasps them from the side, else a small table; ``crowded_row``: one of a row between
    the arms in a crowded scene (:data:`CROWDED_MOVABLES`)."""
    carries = any(init_support.get(m) == n and kinds[m] in (Kind.BOX, Kind.SURFACE) for m in kinds)
    wet = any(init_support.get(m) == n and kinds[m] == Kind.VESSEL for m in kinds)
    if carries:
        return (0.18, 0.28, 0.01)
    if wet:
        return (0.2, 0.2, 0.01)
    if crowded_row and sum(1 for k in kinds.values() if k in MOVABLE) > CROWDED_MOVABLES:
        return (0.16, 0.2, 0.01)
    return (0.14, 0.16, 0.01)


def _row(names: list[str], half_y) -> dict[str, float]:
    """The y of each table of a row across the front, 2 cm apart, centred on y = 0, each as wide as
    ``half_y(name)`` says."""
    widths = [2 * half_y(n) for n in names]
    total = sum(widths) + 0.02 * max(0, len(names) - 1)
    out, y = {}, -total / 2
    for n, w in zip(names, widths):
        out[n] = round(y + w / 2, 4)
        y += w + 0.02
    return out


def _place_grid(table: BodySpec, names: list[str], base, always: bool = False,
                strip: float = 0.12) -> dict[str, tuple[float, float]]:
    """Positions for more places than fit a row (``ROW_PLACES``), or for all with ``always``: rows
    across the table from its far side towards the arm at ``base``, each as wide as the arm reaches
    there (``REACH_OUT``), centred on the table; a ``strip`` nearest the arm is left for the items.
    ``{}`` when a row is enough (the layout of old)."""
    if len(names) <= ROW_PLACES and not always:
        return {}
    bx, by = base
    half_place = 0.035
    x_far = table.xy[0] + table.half[0] - half_place - 0.025
    out: dict[str, tuple[float, float]] = {}
    rest = list(names)
    x = x_far
    while rest:
        if x - half_place < table.xy[0] - table.half[0] + strip:  # keep a strip for the items
            raise UnsupportedError(f"{len(names)} places do not fit on table {table.name!r} within the arm's "
                                   "reach; give their positions in the task set's scene: places")
        # the row's span: on the table, and every centre within reach of the arm's base (a table
        # beside the arm is reached further along its side nearer the arm)
        margin = table.half[1] - half_place - 0.02
        r = math.sqrt(max(0.0, (REACH_OUT - 0.02) ** 2 - (x - bx) ** 2))
        lo, hi = max(table.xy[1] - margin, by - r), min(table.xy[1] + margin, by + r)
        per_row = max(1, int((hi - lo) / PLACE_PITCH) + 1) if hi >= lo else 1
        row, rest = rest[:per_row], rest[per_row:]
        mid = (lo + hi) / 2 if hi >= lo else table.xy[1]
        for j, n in enumerate(row):
            out[n] = (round(x, 4), round(mid + (j - (len(row) - 1) / 2) * PLACE_PITCH, 4))
        x -= PLACE_PITCH + 0.01
    return out


STAND_OFF = 0.5  # how far in front of a station the mobile robot stands
STATION_PITCH = 0.75  # m between neighbouring stations on the circle (more than nine stations widen it)


def _declared(o: BodySpec, g) -> BodySpec:
    """``o`` with the size, colour and position its task set declares."""
    if g is None:
        return o
    if g.position is not None:
        o.xy = g.position
    if g.half is not None:
        if o.kind == Kind.PLACE:
            o.half = (g.half[0], g.half[1], o.half[2])  # a marked area: flat whatever is declared
        else:
            o.half = g.half
    if g.rgba is not None:
        o.rgba = g.rgba
    return o


#: Tables beyond the first around a fixed single arm (half extents, centre): to its left and right,
#: then behind it on either side, each within the arm's reach (``REACH_OUT``) over most of it.
SIDE_TABLES = (((0.18, 0.18, 0.01), (0.05, 0.6)), ((0.18, 0.18, 0.01), (0.05, -0.6)),
               ((0.18, 0.18, 0.01), (-0.42, 0.42)), ((0.18, 0.18, 0.01), (-0.42, -0.42)))

#: Half extents (m) of each fixture kind: a chest with a lid or door, a drawer cabinet, a switch post.
FIXTURE_HALF = {Kind.DOOR: (0.12, 0.2, 0.08), Kind.APPLIANCE: (0.12, 0.2, 0.08), Kind.DRAWER: (0.15, 0.17, 0.08),
                Kind.SWITCH: (0.06, 0.06, 0.1)}
FIXTURE_RGBA = {Kind.DOOR: (0.85, 0.85, 0.8, 1), Kind.APPLIANCE: (0.85, 0.85, 0.8, 1), Kind.DRAWER: (0.55, 0.6, 0.65, 1),
                Kind.SWITCH: (0.6, 0.6, 0.6, 1)}
#: How far (m) from the arm's base a fixed arm's fixture stands (its front facing the base): the
#: handle (a lid's front edge; a drawer's, shut and pulled out) within reach of a grasp from above.
FIXTURE_RADIUS = {Kind.DOOR: 0.62, Kind.APPLIANCE: 0.62, Kind.DRAWER: 0.8, Kind.SWITCH: 0.5}


#: The most things a chest is built to hold, and their pitch in its row (m): a hand's thickness
#: between neighbours. Built for six, a cooler was too wide to stand beside a fixed arm's shelves,
#: and behind the arm its far end was out of reach for a put-in (measured).
CHEST_ROOM_MAX = 5
CHEST_PITCH = 0.075
#: How far (m) the outermost of more than three things stands from a chest's inner wall: as far as
#: the outer two of three do, room for the hand's body turned any way about a grasp (nearer the
#: wall, at 7 cm, a top-down pick from the chest closed on nothing, measured).
CHEST_SIDE = 0.094


def _fixture(n: str, k: Kind, xy, facing: float, g, room: int = 3) -> BodySpec:
    hx, hy, hz = FIXTURE_HALF[k]
    if k in CHESTS and room > 3:  # wide enough for a row of ``room`` (see PyBulletSimulator.chest_slots)
        inner = DrawerGeometry(FIXTURE_HALF[k]) if k == Kind.DRAWER else ChestGeometry(FIXTURE_HALF[k], False)
        wall = hy - inner.inner[1]
        hy = max(hy, round((room - 1) * CHEST_PITCH / 2 + CHEST_SIDE + wall, 3))
    return _declared(BodySpec(n, k, half=(hx, hy, hz), xy=xy, yaw=facing, rgba=FIXTURE_RGBA[k]), g)


def _footprint(o: BodySpec) -> list[tuple[float, float]]:
    """Points covering what a fixture takes of the floor, its drawer pulled out included."""
    hx, hy = o.half[0], o.half[1]
    front = hx + (DrawerGeometry(o.half).travel + 0.08 if o.kind == Kind.DRAWER else 0.06)
    c, s = math.cos(o.yaw), math.sin(o.yaw)
    pts = []
    for i in range(7):
        for j in range(5):
            lx, ly = -hx + (hx + front) * i / 6, -hy + 2 * hy * j / 4
            pts.append((o.xy[0] + c * lx - s * ly, o.xy[1] + s * lx + c * ly))
    return pts


def _lay_out_fixtures(spec: SceneSpec, kinds, geo, beside: dict[str, str] | None = None) -> None:
    """Fixed arms: each fixture beside the tables, its front facing its arm (the only one, or
    ``beside[fixture]`` of two: on that arm's outer side) at the distance its handle needs
    (``FIXTURE_RADIUS``), at the first side angle where it (with its drawer pulled out) overlaps no
    table and no other fixture; one with a declared position stands there."""
    taken = [o for o in spec.objects.values() if o.kind == Kind.SURFACE]
    for n, k in kinds.items():
        if k not in FIXTURES:
            continue
        arm = (beside or {}).get(n)
        base = spec.arms[arm] if arm in spec.arms else next(iter(spec.arms.values()))
        g = geo.get(n)
        declared = g is not None and g.position is not None
        if declared:
            spots = [g.position]
        else:
            r = FIXTURE_RADIUS[k]
            # one arm: either side, then behind it; one of two arms: its outer side only (the other
            # arm stands on the inner one)
            angles = (80, -80, 100, -100, 120, -120, 140, -140, 160, -160, 180) if arm is None else \
                tuple((1 if base[1] >= 0 else -1) * a for a in (80, 100, 120, 140, 160, 60))
            spots = [(base[0] + r * math.cos(math.radians(a)), base[1] + r * math.sin(math.radians(a)))
                     for a in angles]
        fits = (o for xy in spots
                for o in [_fixture(n, k, xy, math.atan2(base[1] - xy[1], base[0] - xy[0]), g, spec.room.get(n, 3))]
                if declared or _clear_of(o, taken))
        chosen = next(fits, None)
        if chosen is None:
            raise UnsupportedError(f"no room beside the tables for {n} ({k.value}); give its position: in the "
                                   "task set")
        spec.objects[n] = chosen
        taken.append(chosen)


def _clear_of(o: BodySpec, taken: list[BodySpec]) -> bool:
    """Whether fixture ``o``'s footprint keeps 2 cm from every table and 5 cm from every fixture of
    ``taken`` (footprints as point sets)."""
    mine = _footprint(o)
    for t in taken:
        if t.kind == Kind.SURFACE:
            if any(abs(px - t.xy[0]) < t.half[0] + 0.02 and abs(py - t.xy[1]) < t.half[1] + 0.02 for px, py in mine):
                return False
        elif any(math.dist(u, v) < 0.05 for u in mine for v in _footprint(t)):
            return False
    return True


def _lay_out_stations(ts, spec: SceneSpec, kinds, tables: list[str], scene, geo) -> None:
    """Mobile platform: tables and fixtures stand at stations around the room, fronts facing its
    centre; the robot drives to a stand pose in front of each."""
    hinted = scene.get("stations", {}) or {}
    stations = tables + [n for n, k in kinds.items() if k in FIXTURES]
    free = [n for n in stations if n not in hinted]
    for _i, n in enumerate(stations):
        if n in hinted:
            x, y = (float(v) for v in hinted[n])
        else:
            a = 2 * math.pi * free.index(n) / max(1, len(free))
            # the circle grows with the stations so that neighbours stay STATION_PITCH apart
            radius = max(1.1, STATION_PITCH * len(free) / (2 * math.pi))
            x, y = radius * math.cos(a), radius * math.sin(a)
        r = math.hypot(x, y) or 1.0
        facing = math.atan2(-y, -x)  # the front looks at the room's centre
        k = kinds[n]
        if k == Kind.SURFACE:
            o = _declared(BodySpec(n, k, half=(0.2, 0.2, 0.01), xy=(x, y), rgba=(0.72, 0.6, 0.45, 1)), geo.get(n))
        else:
            o = _fixture(n, k, (x, y), facing, geo.get(n), spec.room.get(n, 3))
        spec.objects[n] = o
        ux, uy = x / r, y / r
        # room to grasp the lid's handle head-on; a drawer's comes a long way out towards the robot
        off = o.half[0] + 0.4 + (DrawerGeometry(o.half).travel if k == Kind.DRAWER else 0.0) if k in CHESTS \
            else STAND_OFF
        spec.stands[n] = (x - ux * off, y - uy * off, math.atan2(uy, ux))
    spec.camera = ((0.0, -0.3, 3.2), (0.0, 0.0, 0.0))


def yaw_of(quat) -> float:
    x, y, z, w = quat
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
