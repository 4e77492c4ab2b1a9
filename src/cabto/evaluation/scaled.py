"""Task sets at scale, generated like the paper's: Cover with K items and K places, Blocks with N blocks.

They share the vocabulary and reference domains of the built-in Cover and Blocks, so any of
cabto's planners can be measured on them as they grow (``benchmarks/bench_planning_scale.py``).
"""

from __future__ import annotations

from dataclasses import replace

from cabto.core import Atom, Object, TaskSet
from cabto.io.taskset import builtin_taskset_dir, load_taskset


def cover_k(k: int) -> TaskSet:
    """Cover with ``k`` items on the table and ``k`` empty places; goals: one item on its place
    (``one``), every item on its place (``all``), every item on the next item's place (``shifted``)."""
    base = load_taskset(builtin_taskset_dir() / "cover.yaml")
    items, places = [f"i{j}" for j in range(k)], [f"p{j}" for j in range(k)]
    objects = tuple(Object(n, "item", f"item {n}") for n in items) + tuple(
        Object(n, "place", f"a marked square {n}") for n in places) + (Object("table", "surface", "the table"),)
    init = frozenset({Atom("IsHandEmpty", ())} | {Atom("IsEmpty", (p,)) for p in places}
                     | {Atom("On", (i, "table")) for i in items})
    goals = (("one", frozenset({Atom("On", (items[0], places[0]))})),
             ("all", frozenset(Atom("On", (i, p)) for i, p in zip(items, places))),
             ("shifted", frozenset(Atom("On", (i, places[(j + 1) % k])) for j, i in enumerate(items))))
    return replace(base, name=f"cover-{k}", objects=objects, init=init, goals=goals, scene={}).validate()


def handover_k(k: int) -> TaskSet:
    """Handover with ``k`` boxes on the left table (dual-arm: each arm reaches only its own table);
    goals: one box to the right table (``one``), every box to the right table (``all``), the first
    box held by the right arm and the last on the right table (``swap``)."""
    base = load_taskset(builtin_taskset_dir() / "handover.yaml")
    boxes = [f"box{j}" for j in range(k)]
    objects = tuple(o for o in base.objects if o.type != "item") + tuple(
        Object(b, "item", f"small box {b} on the left table") for b in boxes)
    init = frozenset({a for a in base.init if a.predicate != "On" or a.args[0].endswith("franka")}
                     | {Atom("On", (b, "left_table")) for b in boxes})
    goals = (("one", frozenset({Atom("On", (boxes[0], "right_table"))})),
             ("all", frozenset(Atom("On", (b, "right_table")) for b in boxes)),
             ("swap", frozenset({Atom("IsHolding", ("right_franka", boxes[0])),
                                 Atom("On", (boxes[-1], "right_table"))})))
    scene = base.scene_dict()
    # each box the size Handover's boxes declare
    size = next(iter((scene.get("geometry") or {}).values()), {}).get("size")
    scene["geometry"] = {b: {"size": size} for b in boxes} if size else {}
    return replace(base, name=f"handover-{k}", objects=objects, init=init, goals=goals, scene=scene).validate()


def stations_k(k: int) -> TaskSet:
    """The mobile platform with ``k`` tables around the room, an item on each; goals: one item to the
    next table (``one``), every item to the next table round (``round``), every item onto the first
    table (``gather``). Its own vocabulary (no reference domain)."""
    from cabto.core import Parameter, Platform, Predicate, TypeHierarchy

    items, tables = [f"item{j}" for j in range(k)], [f"table{j}" for j in range(k)]
    types = TypeHierarchy.from_mapping({"item": "object", "table": "object"})
    preds = (Predicate("IsHandEmpty", (), "the gripper holds nothing"),
             Predicate("IsHolding", (Parameter("x", "item"),), "the gripper holds the item"),
             Predicate("On", (Parameter("x", "item"), Parameter("s", "table")), "the item stands on the table"))
    objects = tuple(Object(n, "item", f"a small cube {n}") for n in items) + tuple(
        Object(n, "table", f"table {n}, one station of the room") for n in tables)
    init = frozenset({Atom("IsHandEmpty", ())} | {Atom("On", (i, t)) for i, t in zip(items, tables)})
    goals = (("one", frozenset({Atom("On", (items[0], tables[1 % k]))})),
             ("round", frozenset(Atom("On", (i, tables[(j + 1) % k])) for j, i in enumerate(items))),
             ("gather", frozenset(Atom("On", (i, tables[0])) for i in items)))
    return TaskSet(f"stations-{k}", types, preds, objects, init, goals, Platform.MOBILE,
                   f"A mobile robot and {k} tables around the room, an item on each.", {}).validate()


def dual_cover_k(k: int) -> TaskSet:
    """Cover on the dual-arm platform: ``k`` items on the left arm's table, ``k`` marked places on the
    right arm's (their descriptions say so), so that every item is handed over; goals: one item on
    its place (``one``), every item on its place (``all``). Its own vocabulary (no reference domain)."""
    return _dual_places(f"dual-cover-{k}", k, ["right"] * k, typed=False,
                        description=f"Two arms, {k} items on the left table and {k} places on the right one.")


def dual_split_k(k: int, *, typed: bool = True) -> TaskSet:
    """The dual-arm platform with ``k`` items on the left arm's table and ``k`` marked places, the
    first ceil(k/2) on the right arm's table, the rest on the left arm's (their descriptions say
    which); goals as :func:`dual_cover_k`'s. With ``typed`` the places are typed by their side
    (``right_place``, ``left_place``), the only way a STRIPS model can tell which arm reaches a
    place; without it, they share one type."""
    sides = ["right" if j < (k + 1) // 2 else "left" for j in range(k)]
    return _dual_places(f"dual-split-{k}{'' if typed else '-untyped'}", k, sides, typed=typed,
                        description=f"Two arms, {k} items on the left table, places on both tables.")


def _dual_places(name: str, k: int, sides: list[str], *, typed: bool, description: str) -> TaskSet:
    """Two arms at their tables, ``k`` items on the left table and ``k`` places, place j on the
    ``sides[j]`` table (typed ``{side}_place`` when ``typed``); goals ``one`` and ``all``."""
    from cabto.core import Parameter, Platform, Predicate, TypeHierarchy

    items, places = [f"i{j}" for j in range(k)], [f"p{j}" for j in range(k)]
    hierarchy = {"robot": "object", "item": "object", "location": "object", "place": "location",
                 "surface": "location"}
    if typed:
        hierarchy |= {f"{side}_place": "place" for side in sorted(set(sides))}
    preds = (Predicate("IsHandEmpty", (Parameter("r", "robot"),), "the robot's gripper holds nothing"),
             Predicate("IsHolding", (Parameter("r", "robot"), Parameter("x", "item")), "the robot holds the item"),
             Predicate("IsEmpty", (Parameter("p", "place"),), "nothing stands on the place"),
             Predicate("On", (Parameter("x", "object"), Parameter("s", "location")),
                       "the item rests on the place or surface; a robot stands at its table"))
    objects = (Object("left_franka", "robot", "the left Franka arm"), Object("right_franka", "robot", "the right Franka arm"),
               Object("left_table", "surface", "the table on the left"),
               Object("right_table", "surface", "the table on the right"))
    objects += tuple(Object(i, "item", f"a small cube {i}") for i in items)
    objects += tuple(Object(p, f"{side}_place" if typed else "place", f"a marked square {p} on the {side} table")
                     for p, side in zip(places, sides))
    init = {Atom("IsHandEmpty", ("left_franka",)), Atom("IsHandEmpty", ("right_franka",)),
            Atom("On", ("left_franka", "left_table")), Atom("On", ("right_franka", "right_table"))}
    init |= {Atom("On", (i, "left_table")) for i in items} | {Atom("IsEmpty", (p,)) for p in places}
    goals = (("one", frozenset({Atom("On", (items[0], places[0]))})),
             ("all", frozenset(Atom("On", (i, p)) for i, p in zip(items, places))))
    return TaskSet(name, TypeHierarchy.from_mapping(hierarchy), preds, objects, frozenset(init), goals,
                   Platform.DUAL_ARM, description, {}).validate()


def blocks_n(n: int) -> TaskSet:
    """Blocks with ``n`` blocks in one tower b0 on b1 on ... on the table; goal ``reversed``: the
    tower upside down (b{n-1} on ... on b0 on the table)."""
    base = load_taskset(builtin_taskset_dir() / "blocks.yaml")
    blocks = [f"b{j}" for j in range(n)]
    objects = tuple(Object(b, "block", f"block {b}") for b in blocks) + (Object("table", "surface", "the table"),)
    init = {Atom("IsHandEmpty", ()), Atom("Clear", (blocks[0],)), Atom("On", (blocks[-1], "table"))}
    init |= {Atom("On", (blocks[j], blocks[j + 1])) for j in range(n - 1)}
    goal = {Atom("On", (blocks[0], "table"))} | {Atom("On", (blocks[j + 1], blocks[j])) for j in range(n - 1)}
    return replace(base, name=f"blocks-{n}", objects=objects, init=frozenset(init),
                   goals=(("reversed", frozenset(goal)),), scene={}).validate()
