"""Where things stand on a two-arm platform, from the task set's words and atoms, for any simulator:
which side each arm and table is on, which table each marked place lies on, which arm each fixture
stands beside, and so what each arm reaches. The simulator lays the scene out by these rules and the
skill catalogue gives each arm the places and fixtures of its own side (``Skill.reach``), so both
agree."""

from __future__ import annotations

import re

from cabto.core.tasks import TaskSet
from cabto.scene.geometry import declared_geometry
from cabto.scene.kind import Kind
from cabto.scene.kinds import plain_words
from cabto.scene.orientation import canonical
from cabto.scene.roles import predicate_roles


def side_of(name: str, description: str) -> float:
    """+1 for something its words put on the left, -1 on the right, 0 otherwise."""
    w = plain_words(name, description)
    return 1.0 if "left" in w else -1.0 if "right" in w else 0.0


def arm_reach(ts: TaskSet, kinds: dict) -> dict[str, frozenset[str]]:
    """Each arm's surfaces: the ``scene: reach`` hint, else the surfaces ``On(arm, s)`` of the initial
    state names (the paper's convention: a robot stands at the table it works at) and those no arm
    stands at (a table between the arms is shared; another arm's table is not), else every surface;
    on the two-arm platform also the fixtures beside it (:func:`fixture_arms`).
    ``kinds``: object -> kind (its value or the :class:`~cabto.scene.kinds.Kind`)."""
    ts = canonical(ts)  # a support first (Supports(desk, book)) read the other way round
    roles = predicate_roles(ts)
    kind = {n: getattr(k, "value", k) for n, k in kinds.items()}
    surfaces = frozenset(n for n, k in kind.items() if k == "surface")
    hints = ts.scene_dict().get("reach", {}) or {}
    arms = sorted(n for n, k in kind.items() if k == "arm")
    stands = {arm: frozenset(a.args[1] for a in ts.init if roles.get(a.predicate) == "on" and a.args[:1] == (arm,))
              for arm in arms}
    claimed = frozenset().union(*stands.values()) if stands else frozenset()
    # a surface standing on a claimed table (a board on it) belongs to that table's arm; one standing
    # on the ground (a table on the floor the arms stand on) is a table of its own
    ground = grounds(ts, kinds)
    support = {a.args[0]: a.args[1] for a in ts.init if roles.get(a.predicate) == "on" and len(a.args) == 2
               and a.args[0] in surfaces and a.args[1] in surfaces and a.args[1] not in ground}
    shared = frozenset(s for s in surfaces - claimed if support.get(s) not in claimed)
    fixtures = fixture_arms(ts, kinds)
    out = {}
    for arm in arms:
        own = stands[arm] | {s for s in surfaces if support.get(s) in stands[arm]}
        out[arm] = frozenset(hints[arm]) if hints.get(arm) else (frozenset(own) | shared) if own else surfaces
        out[arm] |= {f for f, a in fixtures.items() if a == arm}
    return out


def arm_sides(ts: TaskSet, kinds: dict) -> dict[str, float]:
    """Two-arm platforms: each arm's side (+1 left, -1 right): the side its words say, else the first
    named (in the task set's order) on the left."""
    kind = {n: getattr(k, "value", k) for n, k in kinds.items()}
    descs = {o.name: o.description for o in ts.objects}
    arms = [o.name for o in ts.objects if kind.get(o.name) == "arm"]
    arms.sort(key=lambda n: -side_of(n, descs[n]) or 0)
    return {a: 1.0 if i == 0 else -1.0 for i, a in enumerate(arms)}


def fixture_arms(ts: TaskSet, kinds: dict) -> dict[str, str]:
    """Two-arm platforms: the arm each fixture (a cabinet, an appliance, a drawer, a switch) stands
    beside, the only arm that works it: the one its declared position is nearer, else the arm a
    ``scene: reach`` hint gives it, else the side its words say ("the oven on the right"), else the
    arm an initial atom stands at it (``On(arm, oven)``), else the arm whose tables the things that go
    into it start on (so that they need not be handed over), else the arms in turn. {} elsewhere."""
    ts = canonical(ts)  # a support first (Supports(desk, book)) read the other way round
    if ts.platform.value != "dual-arm":
        return {}
    kind = {n: getattr(k, "value", k) for n, k in kinds.items()}
    sides = arm_sides(ts, kinds)
    if len(sides) != 2:
        return {}
    by_side = {s: a for a, s in sides.items()}
    roles = predicate_roles(ts)
    descs = {o.name: o.description for o in ts.objects}
    geo = declared_geometry(ts)
    hints = ts.scene_dict().get("reach", {}) or {}
    init_on = {a.args[0]: a.args[1] for a in sorted(ts.init) if roles.get(a.predicate) in ("on", "in") and len(a.args) == 2}
    tables = table_sides(ts, kinds)
    goal_in = [a for _, g in ts.goals for a in sorted(g) if roles.get(a.predicate) == "in" and len(a.args) == 2]
    out: dict[str, str] = {}
    turn = 0
    for o in ts.objects:
        n = o.name
        if kind.get(n) not in ("door", "drawer", "appliance", "switch"):
            continue
        g = geo.get(n)
        hinted = [a for a in sides if n in (hints.get(a) or ())]
        side = side_of(n, descs[n])
        stands = [a.args[0] for a in sorted(ts.init) if roles.get(a.predicate) == "on" and a.args[1:] == (n,)
                  and a.args[0] in sides]
        start_sides = [tables.get(init_on.get(a.args[0], ""), 0.0) for a in goal_in if a.args[1] == n]
        lean = sum(start_sides)
        if g is not None and g.position is not None:
            out[n] = by_side[1.0 if g.position[1] >= 0 else -1.0]
        elif hinted:
            out[n] = hinted[0]
        elif side:
            out[n] = by_side[side]
        elif stands:
            out[n] = stands[0]
        elif lean:
            out[n] = by_side[1.0 if lean > 0 else -1.0]
        else:
            out[n] = by_side[1.0 if turn % 2 == 0 else -1.0]
            turn += 1
    return out


def table_sides(ts: TaskSet, kinds: dict) -> dict[str, float]:
    """Two-arm platforms: the side of each table (+1 left, -1 right, 0 between the arms): the side its
    words say, else that of the arm standing at it (``On(arm, table)``); arms are on the side their
    words say, else the first named on the left."""
    ts = canonical(ts)  # a support first (Supports(desk, book)) read the other way round
    kind = {n: getattr(k, "value", k) for n, k in kinds.items()}
    roles = predicate_roles(ts)
    descs = {o.name: o.description for o in ts.objects}
    arm_side = arm_sides(ts, kinds)
    ground = grounds(ts, kinds)  # a table on the floor is a table, not a board
    support = {a.args[0]: a.args[1] for a in ts.init if roles.get(a.predicate) == "on" and len(a.args) == 2
               and a.args[1] not in ground}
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


def moved_by_goals(ts: TaskSet, roles: dict[str, str]) -> frozenset[str]:
    """The objects some goal puts somewhere the initial state does not (on, in, held, beside), in
    the canonical task set's atoms (a support or container second)."""
    out = set()
    for _, g in ts.goals:
        for a in g - ts.init:
            role = roles.get(a.predicate)
            if role in ("on", "in") and len(a.args) == 2:
                out.add(a.args[0])
            elif role == "holding" and a.args:
                out.add(a.args[-1])
            elif role == "beside":
                out.update(a.args)
    return frozenset(out)


def grounds(ts: TaskSet, kinds: dict) -> frozenset[str]:
    """The supports that are the ground the furniture stands on (a floor), not a table: a surface
    that stands on nothing and, in the initial state, bears fixed things (tables, cabinets, a crib,
    a container that no goal moves), at least one of them a surface, and either three or more of
    them, or two where an arm stands too (the robot on the floor between two benches).
    A surface standing on the ground is a table of its own, laid out where tables are, and that it
    stands there is a scene constant, observed as the initial state says. A table bearing one
    board (a chessboard, a pallet beside the crate that goes onto it), or two and no arm, keeps
    them as boards. Decided by structure, whatever the objects are called."""
    ts = canonical(ts)  # a support first (Supports(desk, book)) read the other way round
    kind = {n: getattr(k, "value", k) for n, k in kinds.items()}
    roles = predicate_roles(ts)
    rel = [(a.args[0], a.args[1], roles[a.predicate]) for a in sorted(ts.init)
           if roles.get(a.predicate) in ("on", "in") and len(a.args) == 2]
    stands_on = {x for x, _, r in rel if r == "on" and kind.get(x) != "arm"}
    moved = moved_by_goals(ts, roles)
    bearers = {y for _, y, _ in rel} | {a.args[1] for _, g in ts.goals for a in g
                                        if roles.get(a.predicate) in ("on", "in") and len(a.args) == 2}
    fixtures = {k.value for k in (Kind.DOOR, Kind.DRAWER, Kind.APPLIANCE, Kind.SWITCH)}
    out = set()
    for s, k in kind.items():
        if k != "surface" or s in stands_on:
            continue
        on_s = [x for x, y, r in rel if y == s and r == "on"]
        fixed = [x for x in on_s if kind.get(x) != "arm" and x not in moved
                 and (kind.get(x) == "surface" or kind.get(x) in fixtures or x in bearers)]
        surfaces = [x for x in fixed if kind.get(x) == "surface"]
        arm_here = any(kind.get(x) == "arm" for x in on_s)
        if surfaces and (len(fixed) >= 3 or (len(fixed) >= 2 and arm_here)):
            out.add(s)
    return frozenset(out)


def _phrase(text: str) -> str:
    """``text``'s lower-case words in order, one space apart (``dispatch_desk`` is "dispatch desk")."""
    return " ".join(re.findall(r"[a-z0-9]+", text.lower().replace("_", " ")))


_PREPOSITIONS = frozenset({"in", "on", "at", "of", "by", "beside", "with", "for", "near", "under", "behind", "between",
                          "where", "that", "which", "to", "from", "next", "opposite"})


def _core(description: str) -> str:
    """A description's head phrase: its words up to the first preposition, articles dropped ("the
    dispatch desk by the door" -> "dispatch desk")."""
    out = []
    for w in _phrase(description).split():
        if w in _PREPOSITIONS:
            break
        if w not in ("the", "a", "an", "this", "that"):
            out.append(w)
    return " ".join(out)


def named_table(ts: TaskSet, name: str, tables: list[str]) -> str | None:
    """The table of ``tables`` that ``name``'s description names ("a slot on the dispatch desk"): by
    the table's name or the head phrase of its description, the longest match; None if none or a tie."""
    descs = {o.name: o.description for o in ts.objects}
    text = f" {_phrase(descs[name])} "
    best: dict[str, int] = {}
    for t in tables:
        for phrase in (_phrase(t), _core(descs.get(t, ""))):
            if phrase and f" {phrase} " in text:
                best[t] = max(best.get(t, 0), len(phrase))
    if not best:
        return None
    top = max(best.values())
    winners = [t for t, n in best.items() if n == top]
    return winners[0] if len(winners) == 1 else None


def place_tables(ts: TaskSet, kinds: dict) -> dict[str, str]:
    """Two-arm platforms: the table each place lies on (places without a position of their own): the
    one its description names ("a slot on the dispatch desk"), else the one on the side its words
    say (left, right, centre), else the first table. Not the tables in turn: no atom says which arm
    reaches a place, so a model learned for one arm's places would claim the other's too."""
    ts = canonical(ts)  # a support first (Supports(desk, book)) read the other way round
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
        # a table its description names ("a slot on the dispatch desk"), else the side its words say
        named = named_table(ts, n, tables)
        side = side_of(n, descs[n]) or (0.0 if plain_words(n, descs[n]) & {"centre", "center", "middle"} else None)
        match = [t for t in tables if sides[t] == side] if side is not None else []
        out[n] = named if named else match[0] if match else tables[0]
    return out


def scene_warnings(ts: TaskSet, kinds: dict) -> list[str]:
    """What the scene will build that no STRIPS model of it can tell apart, said before anything
    runs (``cabto scene``, and ``cabto ground`` when it falls short): marked places of one type on
    tables that different arms reach, with no atom relating an arm to a place. A model learned for
    one arm's places then claims the other's too (and refinement cannot split them by type)."""
    ts = canonical(ts)  # a support first (Supports(desk, book)) read the other way round
    if ts.platform.value != "dual-arm":
        return []
    kind = {n: getattr(k, "value", k) for n, k in kinds.items()}
    reach = arm_reach(ts, kinds)
    out = _fixture_warnings(ts, kinds, set(reach))
    on_table = place_tables(ts, kinds)
    arms = set(reach)
    related = {x for a in ts.init if len(a.args) >= 2 and set(a.args) & arms for x in a.args if kind.get(x) == "place"}
    types = {o.name: o.type for o in ts.objects}
    order = [o.name for o in ts.objects]  # the task set's own order (p2 before p10)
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


def _fixture_warnings(ts: TaskSet, kinds: dict, arms: set[str]) -> list[str]:
    """Fixtures that one arm alone works (:func:`fixture_arms`) with no initial atom relating an arm
    to them: a model of opening or filling one says nothing of which arm may do it, and one learned
    for the arm beside it claims the other arm too."""
    related = {x for a in ts.init if set(a.args) & arms for x in a.args}
    lone = {f: arm for f, arm in fixture_arms(ts, kinds).items() if f not in related}
    if not lone:
        return []
    listed = ", ".join(f"{f} beside {arm}" for f, arm in lone.items())
    f, arm = next(iter(lone.items()))
    roles = predicate_roles(ts)
    # the task set's own predicate for where an arm stands (On(arm, table)), if it has one
    stands = sorted({a.predicate for a in ts.init if roles.get(a.predicate) == "on" and a.args[:1] and a.args[0] in arms})
    name = stands[0] if stands else "Reaches"
    return [f"fixtures stand beside one arm each ({listed}) and no atom relates an arm to them: no model can "
            "say which arm may open, fill or switch them; state it in the initial state with a predicate "
            f"whose arguments admit an arm and a fixture (for example {name}({arm}, {f}), the way an arm "
            "stands at its table)"]
