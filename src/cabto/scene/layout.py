"""Where things stand on a two-arm platform, from the task set's words and atoms, for any simulator:
which side a table is on and which table each marked place lies on. The simulator lays the scene out
by these rules and the skill catalogue gives each arm the places on its own tables (``Skill.reach``),
so both agree."""

from __future__ import annotations

from cabto.core.tasks import TaskSet
from cabto.scene.geometry import declared_geometry
from cabto.scene.kinds import words
from cabto.scene.roles import arm_reach, predicate_roles


def side_of(name: str, description: str) -> float:
    """+1 for something its words put on the left, -1 on the right, 0 otherwise."""
    w = words(name, description)
    return 1.0 if "left" in w else -1.0 if "right" in w else 0.0


def table_sides(ts: TaskSet, kinds: dict) -> dict[str, float]:
    """Two-arm platforms: the side of each table (+1 left, -1 right, 0 between the arms): the side its
    words say, else that of the arm standing at it (``On(arm, table)``); arms are on the side their
    words say, else the first named on the left."""
    kind = {n: getattr(k, "value", k) for n, k in kinds.items()}
    roles = predicate_roles(ts)
    descs = {o.name: o.description for o in ts.objects}
    arms = sorted((n for n in kind if kind[n] == "arm"), key=lambda n: -side_of(n, descs[n]) or 0)
    arm_side = {a: 1.0 if i == 0 else -1.0 for i, a in enumerate(arms)}
    support = {a.args[0]: a.args[1] for a in ts.init if roles.get(a.predicate) == "on" and len(a.args) == 2}
    at = {a.args[1]: a.args[0] for a in sorted(ts.init) if roles.get(a.predicate) == "on"
          and len(a.args) == 2 and kind.get(a.args[0]) == "arm"}
    out = {}
    for n, k in kind.items():
        if k != "surface" or n in support and kind.get(support[n]) == "surface":  # a board is not a table
            continue
        side = side_of(n, descs[n])
        if not side and at.get(n) in arm_side:
            side = arm_side[at[n]]
        out[n] = side
    return out


def place_tables(ts: TaskSet, kinds: dict) -> dict[str, str]:
    """Two-arm platforms: the table each place lies on (places without a position of their own): the
    one on the side its words say (left, right, centre), else the first table. Not the tables in
    turn: no atom says which arm reaches a place, so a model learned for one arm's places would
    claim the other's too."""
    kind = {n: getattr(k, "value", k) for n, k in kinds.items()}
    sides = table_sides(ts, kinds)
    tables = list(sides)
    hinted = ts.scene_dict().get("places", {}) or {}
    geo = declared_geometry(ts)
    descs = {o.name: o.description for o in ts.objects}
    out = {}
    for n, k in kind.items():
        if k != "place" or not tables or n in hinted or (n in geo and geo[n].position is not None):
            continue
        side = side_of(n, descs[n]) or (0.0 if words(n, descs[n]) & {"centre", "center", "middle"} else None)
        match = [t for t in tables if sides[t] == side] if side is not None else []
        out[n] = match[0] if match else tables[0]
    return out


def scene_warnings(ts: TaskSet, kinds: dict) -> list[str]:
    """What the scene will build that no STRIPS model of it can tell apart, said before anything
    runs (``cabto scene``, and ``cabto ground`` when it falls short): marked places of one type on
    tables that different arms reach, with no atom relating an arm to a place. A model learned for
    one arm's places then claims the other's too (and refinement cannot split them by type)."""
    if ts.platform.value != "dual-arm":
        return []
    kind = {n: getattr(k, "value", k) for n, k in kinds.items()}
    reach = arm_reach(ts, kinds)
    on_table = place_tables(ts, kinds)
    arms = set(reach)
    related = {x for a in ts.init if len(a.args) >= 2 and set(a.args) & arms for x in a.args if kind.get(x) == "place"}
    types = {o.name: o.type for o in ts.objects}
    order = [o.name for o in ts.objects]  # the task set's own order (p2 before p10)
    out = []
    for t in sorted({types[p] for p in on_table}):
        places = [p for p in order if p in on_table and types[p] == t and p not in related]
        by_arms: dict[tuple[str, ...], list[str]] = {}
        for p in places:
            by_arms.setdefault(tuple(sorted(a for a in arms if on_table[p] in reach[a])), []).append(p)
        if len(by_arms) > 1:
            sides = "; ".join(f"{', '.join(ps[:3])}{' ...' if len(ps) > 3 else ''} on {on_table[ps[0]]} "
                              f"({', '.join(a) or 'no arm'})" for a, ps in sorted(by_arms.items()))
            out.append(f"places of type {t!r} lie on tables that different arms reach ({sides}) and no atom "
                       "relates an arm to a place: no model can say which arm may place where; give each "
                       "table's places a type of their own (a subtype of "
                       f"{t!r}), or state which arm reaches each place in the initial state")
    return out
