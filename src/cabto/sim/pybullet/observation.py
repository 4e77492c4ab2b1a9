"""Observation: every observable atom decided from the bodies' poses, contacts and the liquid's particles.

What each predicate means is :mod:`cabto.scene.semantics`; this module measures the physical facts
(what rests on what, what lies in what, what each gripper holds, lid angles, fill levels) it is
computed from.
"""

from __future__ import annotations


import math

import pybullet as p

from cabto.core.atoms import Atom
from cabto.plugins.interfaces import UnrealizableState
from cabto.scene import FIXTURES, Facts, Kind
from cabto.scene.semantics import BESIDE
from cabto.sim.pybullet import fixtures as FX
from cabto.sim.pybullet.scene import WALL, BodySpec

REST_TOL = 0.012  # how far (m) a bottom may float above a support and still rest on it


class Observation:
    """The observing half of :class:`~cabto.sim.pybullet.sim.PyBulletSimulator` (a mixin)."""

    def _particles_inside(self) -> dict[str, list[int]]:
        """The particles inside each vessel (as ``fill_counts`` counts them)."""
        cid = self.world.cid
        frames = {}
        for v in self.spec.of(Kind.VESSEL):
            pos, orn = p.getBasePositionAndOrientation(self.body(v.name), physicsClientId=cid)
            frames[v.name] = (p.invertTransform(pos, orn), v.half)
        out: dict[str, list[int]] = {}
        for b in self.particles:
            pos, _ = p.getBasePositionAndOrientation(b, physicsClientId=cid)
            for name, ((inv_p, inv_o), (hx, hy, hz)) in frames.items():
                rel, _ = p.multiplyTransforms(inv_p, inv_o, pos, (0, 0, 0, 1))
                if abs(rel[0]) < hx and abs(rel[1]) < hy and -hz < rel[2] < hz + 0.005:
                    out.setdefault(name, []).append(b)
                    break
        return out

    # -- observation ---------------------------------------------------------------------------

    def fixed_supports(self) -> dict[str, str]:
        """What each fixed body stands on, a scene constant: boards on their tables, fixtures by
        theirs, tables on the ground (a floor)."""
        return {o.name: o.support or o.stands_on for o in self.spec.objects.values()
                if o.support and (o.kind == Kind.SURFACE or o.kind in FIXTURES) or o.stands_on}  # type: ignore[misc]

    def facts(self) -> Facts:
        w, cid = self.world, self.world.cid
        f = Facts(reach={a: s for a, s in self.spec.observed_reach.items() if a in self.kinds})
        for a, r in self.arms.items():  # an arm the task set does not name is ""
            f.held[a if a in self.kinds else ""] = w.name_of(r.held) if r.held is not None else None
        f.support.update(self.fixed_supports())
        held = {x for x in f.held.values() if x}
        mov = self.movables()
        aabb = {o.name: p.getAABB(self.body(o.name), physicsClientId=cid) for o in mov}
        poses = {o.name: p.getBasePositionAndOrientation(self.body(o.name), physicsClientId=cid) for o in mov}
        for o in mov:
            if o.name in held:
                continue
            pos, _ = poses[o.name]
            bottom = aabb[o.name][0][2]
            box = self._container_of(o, pos, poses)
            if box is not None:
                f.inside[o.name] = box
                continue
            sup = None
            for s in mov:  # resting on another movable (a block on a block)
                if s.name == o.name or s.name in held or s.kind in (Kind.BOX, Kind.VESSEL):
                    continue
                lo, hi = aabb[s.name]
                if abs(bottom - hi[2]) < REST_TOL and lo[0] < pos[0] < hi[0] and lo[1] < pos[1] < hi[1]:
                    sup = s.name
                    break
            if sup is None:
                for s in self.spec.of(Kind.PLACE):
                    if (abs(bottom - self.top(s.name)) < REST_TOL and abs(pos[0] - s.xy[0]) < s.half[0] + 0.01
                            and abs(pos[1] - s.xy[1]) < s.half[1] + 0.01):
                        sup = s.name
                        break
            if sup is None:
                for s in self.spec.of(Kind.SURFACE):
                    if (abs(bottom - self.top(s.name)) < REST_TOL and abs(pos[0] - s.xy[0]) < s.half[0]
                            and abs(pos[1] - s.xy[1]) < s.half[1]):
                        sup = s.name
                if sup is not None and not p.getClosestPoints(self.body(o.name), self.body(sup), 0.01,
                                                               physicsClientId=cid):
                    sup = None
            if sup is not None:
                f.support[o.name] = sup
        if self._beside:  # things side by side on one support
            on = [(x, s, poses[x][0]) for x, s in f.support.items() if x in poses]
            f.near = {frozenset((x, y)) for i, (x, s, a) in enumerate(on) for y, t, b in on[i + 1:]
                      if s == t and math.hypot(a[0] - b[0], a[1] - b[1]) <= BESIDE}
        f.fill = self.fill_counts()
        for name in self.chests:
            f.door[name] = self.door_state(name)
        f.switched = dict(self.switched)
        return f

    def _container_of(self, o: BodySpec, pos, poses) -> str | None:
        for name, body in self.chests.items():
            if self.spec.objects[name].kind == Kind.DRAWER:  # in the sliding drawer's box
                g = FX.DrawerGeometry(self.spec.objects[name].half)
                dpos, dorn = self.drawer_frame(name)
                inv_p, inv_o = p.invertTransform(dpos, dorn)
                rel, _ = p.multiplyTransforms(inv_p, inv_o, pos, (0, 0, 0, 1))
                (cx, _, cz), (ix, iy, iz) = g.box_centre, g.inner
                if abs(rel[0] - cx) < ix and abs(rel[1]) < iy and -iz < rel[2] - cz < iz + 0.01:
                    return name
                continue
            cpos, corn = p.getBasePositionAndOrientation(body, physicsClientId=self.world.cid)
            inv_p, inv_o = p.invertTransform(cpos, corn)
            rel, _ = p.multiplyTransforms(inv_p, inv_o, pos, (0, 0, 0, 1))
            ix, iy, _ = FX.ChestGeometry(self.spec.objects[name].half, False).inner
            if abs(rel[0]) < ix and abs(rel[1]) < iy and 0 < rel[2] < 2 * self.spec.objects[name].half[2]:
                return name
        return self._box_of(o, pos, poses)

    def _box_of(self, o: BodySpec, pos, poses) -> str | None:
        for c in self.spec.of(Kind.BOX):
            if c.name == o.name:
                continue
            cpos, corn = poses[c.name]
            inv_p, inv_o = p.invertTransform(cpos, corn)
            rel, _ = p.multiplyTransforms(inv_p, inv_o, pos, (0, 0, 0, 1))
            hx, hy, hz = c.half
            if abs(rel[0]) < hx - WALL and abs(rel[1]) < hy - WALL and -hz < rel[2] < hz + 0.01:
                return c.name
        return None

    def _observe(self) -> frozenset[Atom]:
        """The observed atoms of the canonical task set (:meth:`observe` turns them to the task set's)."""
        return self.semantics.atoms(self.facts())

    # -- reset ------------------------------------------------------------------------------------

    def initial_relations(self) -> dict[str, tuple[str, str]]:
        """:meth:`relations` of the task set's initial state: a constant of the loaded scene."""
        if self._initially is None:
            self._initially = self.relations(self.ts.init)[0]
        return self._initially

    def relations(self, state: frozenset[Atom]) -> tuple[dict[str, tuple[str, str]], list[Atom]]:
        """movable -> ("on"|"in"|"held", target) as the state says; and the contradictions."""
        rel: dict[str, tuple[str, str]] = {}
        said: dict[str, Atom] = {}  # the atom that put each object where rel says
        bad: list[Atom] = []
        roles = self.semantics.roles
        arm_names = [a for a in self.arms if a in self.kinds]
        for a in sorted(state):
            role = roles.get(a.predicate)
            if role in ("on", "in") and len(a.args) == 2 and self.kinds.get(a.args[0]) in ("item", "box", "vessel"):
                new = (role, a.args[1])
            elif role == "holding" and a.args:
                arm = a.args[0] if len(a.args) == 2 else (arm_names[0] if arm_names else "")
                new = ("held", arm)
            else:
                continue
            x = a.args[-1] if role == "holding" else a.args[0]
            if role == "holding" and self.kinds.get(x) not in ("item", "box", "vessel"):
                # well typed (Holds(hand, object)) but no state: an arm, a table or an oven is not held
                raise UnrealizableState(f"{x} is {article(self.kinds.get(x) or 'nothing the scene builds')}: no arm "
                                        "holds it", [a])
            if x in rel and rel[x] != new:
                if new[0] == "held" and rel[x][0] in ("held", "held2") and new[1] not in rel[x][1].split("|"):
                    new = ("held2", "|".join(sorted(rel[x][1].split("|") + [new[1]])))  # two arms carry it
                else:
                    bad += [b for b in (said[x], a) if b not in bad]  # both sides of the contradiction
            rel[x] = new
            said.setdefault(x, a)
        return rel, bad


def article(kind: str) -> str:
    return ("an " if kind[:1] in "aeiou" else "a ") + kind
