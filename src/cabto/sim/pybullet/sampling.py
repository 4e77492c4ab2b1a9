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
from cabto.sim.pybullet.semantics import Facts


def _options(sim, x: str) -> list[tuple[str, str]]:
    sem = sim.semantics
    out: list[tuple[str, str]] = []
    for name, role in sem.roles.items():
        pred = sem.preds[name]
        if role == "on":
            out += [("on", s) for s, k in sim.kinds.items() if s != x and k in ("surface", "place", "item", "box")
                    and sem._fits(pred, (x, s))]
        elif role == "in":
            out += [("in", c) for c, k in sim.kinds.items() if k == "box" and c != x and sem._fits(pred, (x, c))]
        elif role == "holding":
            for arm in sim.facts_arms():
                if sem._fits(pred, (x,) if pred.arity == 1 else (arm, x)):
                    out.append(("held", arm))
    return sorted(set(out))


def sample_state(sim, required: frozenset[Atom], rng: random.Random, tries: int = 400) -> frozenset[Atom]:
    fixed, bad = sim._relations(required)
    if bad:
        raise UnrealizableState("an object cannot be in two places at once", bad)
    movables = [o.name for o in sim.movables()]
    options = {x: _options(sim, x) for x in movables}
    for x, (how, target) in list(fixed.items()):
        if how == "held" and target == "" and sim.facts_arms():
            fixed[x] = ("held", sim.facts_arms()[0])
    reach = {a: s for a, s in sim.spec.reach.items() if a in sim.kinds}
    for _ in range(tries):
        rel = dict(fixed)
        for x in rng.sample(movables, len(movables)):
            if x in rel:
                continue
            opts = options[x]
            if not opts:
                continue
            # Prefer surfaces (most of a real table is free), but visit every kind of option.
            weights = [3.0 if sim.kinds.get(t) == "surface" else 1.0 for _, t in opts]
            rel[x] = rng.choices(opts, weights)[0]
        if not _feasible(sim, rel):
            continue
        f = Facts(reach=reach)
        for arm in sim.facts_arms():
            f.held[arm] = None
        for x, (how, t) in rel.items():
            if how == "on":
                f.support[x] = t
            elif how == "in":
                f.inside[x] = t
            else:
                f.held[t] = x
        atoms = sim.semantics.atoms(f)
        if required <= atoms:
            return atoms
    raise UnrealizableState(f"no sensible state with these atoms was found in {tries} draws", sorted(required))


def _feasible(sim, rel: dict[str, tuple[str, str]]) -> bool:
    load: dict[tuple[str, str], int] = {}
    for how, t in rel.values():
        load[(how, t)] = load.get((how, t), 0) + 1
    for (how, t), n in load.items():
        k = sim.kinds.get(t)
        if how == "held" and n > 1:
            return False
        if how == "on" and k in ("place", "item", "box") and n > 1:
            return False
        if how == "in" and n > 4:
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
