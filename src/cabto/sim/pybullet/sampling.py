"""Sampling varied, physically sensible states that include given atoms.

A state is drawn as a configuration — for every movable object, the support
it rests on, the container it lies in, or the gripper holding it — subject to
the types of the task set's predicates (a cube may stand on a cube only if
some ``On`` accepts that pair) and to capacity (one thing per place and per
block top, one per gripper, four per box, no cycles). The configuration's
atoms are derived by the same semantics that observation uses; draws are
repeated until they include the required atoms. ``reset`` then realizes the
state physically and verifies it by observation.
"""

from __future__ import annotations

import random

from cabto.core.atoms import Atom
from cabto.plugins.interfaces import UnrealizableState
from cabto.scene import Facts, Kind


def _options(sim, x: str) -> list[tuple[str, str]]:
    sem = sim.semantics
    out: list[tuple[str, str]] = []
    # Something only two arms can carry only ever stands where both arms reach.
    shared = None
    if sim.too_big_for_one_gripper(x) and len(sim.arms) > 1:
        shared = set.intersection(*(set(sim.spec.reach.get(a, ())) for a in sim.arms))
        shared |= {o.name for o in sim.spec.objects.values() if o.kind.value == "surface" and o.support in shared}
        shared.add(sim.spec.objects[x].support)  # where it stood at the start, it can stand
    for name, role in sem.roles.items():
        pred = sem.preds[name]
        if role == "on":
            out += [("on", s) for s, k in sim.kinds.items() if s != x and k in ("surface", "place", "item", "box")
                    and not (sim.kinds.get(x) == "vessel" and k != "surface")
                    and sem.fits(pred, (x, s))]
        elif role == "in":
            out += [("in", c) for c, k in sim.kinds.items() if k in ("box", "door", "drawer", "appliance") and c != x
                    and sem.fits(pred, (x, c))]
        elif role == "holding":
            arms = [a for a in sim.facts_arms() if sem.fits(pred, (x,) if pred.arity == 1 else (a, x))
                    and sem.graspable(a, x)]
            if sim.too_big_for_one_gripper(x):
                if len(arms) >= 2 and pred.arity == 2:
                    out.append(("held2", "|".join(sorted(arms[:2]))))
            else:
                out += [("held", a) for a in arms]
    if shared is not None:
        out = [(h, t) for h, t in out if h != "on" or sim.kinds.get(t) != "surface" or t in shared]
    return sorted(set(out))


def sample_state(sim, required: frozenset[Atom], rng: random.Random, tries: int = 400) -> frozenset[Atom]:
    fixed, bad = sim.relations(required)
    if bad:
        raise UnrealizableState("an object cannot be in two places at once", bad)
    movables = [o.name for o in sim.movables()]
    options = {x: _options(sim, x) for x in movables}
    for x, (how, target) in fixed.items():
        if how == "on" and sim.kinds.get(target) == "surface" and ("on", target) not in options.get(x, [("on", target)]):
            raise UnrealizableState(f"{x} never stands on {target}: it stood elsewhere, and the arms that "
                                    "must carry it together do not both reach it", sorted(required))
    for x, (how, target) in list(fixed.items()):
        if how == "held" and sim.too_big_for_one_gripper(x):
            raise UnrealizableState(f"{x} is too big for one gripper", sorted(required))
        if how == "held" and not sim.semantics.graspable(target, x):
            raise UnrealizableState(f"the task set says {target} cannot grasp {x}", sorted(required))
        if how == "held" and target == "" and sim.facts_arms():
            fixed[x] = ("held", sim.facts_arms()[0])
    reach = {a: s for a, s in sim.spec.observed_reach.items() if a in sim.kinds}
    roles = sim.semantics.roles
    # Where an arm reaches is fixed by the scene: asked for elsewhere, no draw can help (all of them
    # used to be spent finding that out).
    cannot = sorted(a for a in required if roles.get(a.predicate) == "on" and len(a.args) == 2
                    and a.args[0] in reach and a.args[1] not in reach[a.args[0]])
    if cannot:
        raise UnrealizableState("an arm is asked to be where it does not reach", cannot)
    standing = sim.fixed_supports()  # boards on tables, fixtures by theirs, tables on the floor
    # In a crowded scene free draws of every object rarely fit (a dozen items, a table full of places):
    # the later draws keep most unconstrained objects where the initial state has them (realisable
    # by definition), so the required atoms about a few objects still get a start.
    initially = sim.initial_relations()
    room = {c: sim.spec.room[c] for c in sim.chests}  # what each chest holds (SceneSpec.room)
    for n in range(tries):
        rel = dict(fixed)
        inside = {c: sum(1 for how, t in rel.values() if how == "in" and t == c) for c in room}
        for x in rng.sample(movables, len(movables)):
            if x in rel:
                continue
            opts = options[x]
            if n >= tries // 2 and initially.get(x) in opts and rng.random() < 0.8:
                rel[x] = initially[x]
                if initially[x][1] in inside:
                    inside[initially[x][1]] += 1
                continue
            # What is drawn freely leaves a chest a slot free: a put-in allowed by a model is then
            # never refused for want of room that no predicate of the task set can say (a cooler of
            # a dozen packs was full in one probe start in three, and the put-in's checks failed).
            opts = [o for o in opts if not (o[0] == "in" and o[1] in room and inside[o[1]] >= room[o[1]] - 1)]
            if not opts:
                continue
            # Prefer surfaces (most of a real table is free), but visit every kind of option.
            weights = [3.0 if sim.kinds.get(t) == "surface" else 1.0 for _, t in opts]
            rel[x] = rng.choices(opts, weights)[0]
            if rel[x][0] == "in" and rel[x][1] in inside:
                inside[rel[x][1]] += 1
        if not _feasible(sim, rel):
            continue
        f = Facts(reach=reach, support=dict(standing))
        for arm in sim.facts_arms():
            f.held[arm] = None
        for x, (how, t) in rel.items():
            if how == "on":
                f.support[x] = t
            elif how == "in":
                f.inside[x] = t
            else:
                for arm in t.split("|"):
                    f.held[arm] = x
        pairs = [a.args for a in required if sim.semantics.roles.get(a.predicate) == "beside" and len(a.args) == 2
                 and frozenset(a.args) not in sim.semantics.fixed_beside]  # furniture side by side: a constant
        if any(f.support.get(x) is None or f.support.get(x) != f.support.get(y) for x, y in pairs):
            continue  # side by side: on one support
        f.near = {frozenset(xy) for xy in pairs}
        f.fill = _sample_fill(sim, required, rng)
        if f.fill is None:
            continue
        _sample_fixtures(sim, required, rng, f)
        atoms = sim.semantics.atoms(f)
        if required <= atoms:
            try:
                sim.arrange(atoms)  # a dry placement finds what does not fit (no room on a table)
            except UnrealizableState:
                continue
            return atoms
    raise UnrealizableState(f"no sensible state with these atoms was found in {tries} draws", sorted(required))


def _footprint(o) -> float:
    """The table area an object needs: vessels also need room for the side-grasping hand."""
    pad = 0.06 if o.kind == Kind.VESSEL else 0.0
    return 4 * (o.half[0] + pad) * (o.half[1] + pad)


def _feasible(sim, rel: dict[str, tuple[str, str]]) -> bool:
    load: dict[tuple[str, str], int] = {}
    for how, t in rel.values():
        load[(how, t)] = load.get((how, t), 0) + 1
    for (how, t), n in load.items():
        k = sim.kinds.get(t)
        if how == "held" and n > 1:
            return False
        if how == "held2" and (n > 1 or any(h == "held" and a in t.split("|") for (h, a) in load)):
            return False
        if how == "on" and k in ("place", "item", "box") and n > 1:
            return False
        if how == "in" and n > (sim.spec.room[t] if t in sim.chests else 4):
            return False
    # Room on surfaces: footprints must fit; something bigger than its surface stands alone.
    spec = sim.spec.objects
    on_surface: dict[str, list[str]] = {}
    for x, (how, t) in rel.items():
        if how == "on" and sim.kinds.get(t) == "surface":
            on_surface.setdefault(t, []).append(x)
    for s, xs in on_surface.items():
        sh = spec[s].half
        fixed = sum(4 * o.half[0] * o.half[1] for o in spec.values() if o.support == s and o.kind.value in ("place", "surface"))
        if any(spec[x].half[0] > sh[0] or spec[x].half[1] > sh[1] for x in xs):
            if len(xs) > 1:
                return False
        elif fixed + sum(_footprint(spec[x]) for x in xs) > 0.5 * 4 * sh[0] * sh[1]:
            return False
    for x, (how, t) in rel.items():
        if how == "on" and sim.kinds.get(t) in ("item", "box"):
            # the support must itself rest on something, and stacks have no cycles
            seen = {x}
            cur = t
            while cur in rel and rel[cur][0] == "on" and sim.kinds.get(rel[cur][1]) in ("item", "box"):
                if cur in seen:
                    return False
                seen.add(cur)
                cur = rel[cur][1]
            if cur in seen or cur not in rel or rel[cur][0] != "on":
                return False
            if sim.kinds.get(x) == "box" and sim.kinds.get(t) == "item":
                return False
    return True


def _sample_fill(sim, required: frozenset[Atom], rng: random.Random) -> dict[str, int] | None:
    """Fill levels for the vessels: empty, half or full, within the liquid the world has."""
    vessels = [v.name for v in sim.spec.of(Kind.VESSEL)]
    if not vessels:
        return {}
    cap = sim.spec.capacity
    amount = {"full": cap, "halffull": cap // 2, "empty": 0}
    roles = sim.semantics.roles
    forced = {a.args[0]: amount[roles[a.predicate]] for a in required
              if roles.get(a.predicate) in amount and a.args and a.args[0] in vessels}
    budget = len(sim.particles) - sum(forced.values())
    if budget < 0:
        return None
    fill = dict(forced)
    for v in rng.sample(vessels, len(vessels)):
        if v in fill:
            continue
        opts = [n for n in (0, cap // 2, cap) if n <= budget]
        fill[v] = rng.choice(opts)
        budget -= fill[v]
    return fill


def _sample_fixtures(sim, required: frozenset[Atom], rng: random.Random, f: Facts) -> None:
    """Lids open or closed, devices on or off: as required, else at random."""
    roles = sim.semantics.roles
    want_door = {a.args[0]: roles[a.predicate] for a in required if roles.get(a.predicate) in ("open", "closed")}
    want_on = {a.args[0]: roles[a.predicate] == "switchedon" for a in required
               if roles.get(a.predicate) in ("switchedon", "switchedoff")}
    for name in sorted(sim.chests):
        f.door[name] = want_door.get(name) or rng.choice(["open", "closed"])
    for name in sorted(sim.buttons):
        f.switched[name] = want_on[name] if name in want_on else rng.random() < 0.5
