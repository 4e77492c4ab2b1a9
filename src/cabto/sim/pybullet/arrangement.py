"""Arrangement: putting the world into a symbolic state (``reset``), finding free spots, sampling states.

``reset(state)`` puts every movable object where the state says (on a support, in a container, in
a gripper), at a free spot drawn from the simulator's seeded generator, lets the world settle, and
verifies by observation.
"""

from __future__ import annotations

import math
import random

import pybullet as p

from cabto.core.atoms import Atom
from cabto.plugins.interfaces import UnrealizableState, check_state_vocabulary
from cabto.scene import Kind
from cabto.sim.pybullet import fixtures as FX
from cabto.sim.pybullet.panda import DOWN, HOME, side
from cabto.sim.pybullet.scene import CHEST_SIDE, REACH_IN, REACH_OUT, WALL, BodySpec
from cabto.scene.semantics import BESIDE
from cabto.sim.pybullet.observation import article



class Arrangement:
    """The arranging half of :class:`~cabto.sim.pybullet.sim.PyBulletSimulator` (a mixin)."""

    def _reseed(self, seed: object) -> None:
        """Make what follows a function of ``seed`` only, not of the calls before it: the random
        spots ``arrange`` draws, and the layout it remembers. Without this, the same start arranged
        after a different history lands elsewhere, and runs differ with the number of workers."""
        self.rng = random.Random(f"{self._seed}:{seed}")
        self._spots, self._spots_for = {}, None

    def _reset(self, state: frozenset[Atom]) -> None:
        """:meth:`reset` to a state of the canonical task set."""
        state = frozenset(state)
        if not self._sampled:  # a reset on its own: its layout depends on the state alone
            self._reseed(",".join(sorted(map(str, state))))
        self._sampled = False
        for attempt in range(6):  # free spots are drawn at random; a crowded table may need a redraw
            try:
                self.arrange(state)
                break
            except UnrealizableState as e:
                if not e.reason.startswith("no room") or attempt == 5:
                    raise
        self.world.step(self.settle_steps)
        got = self._observe()
        missing = sorted(state - got)
        if missing:
            raise UnrealizableState("after settling the scene does not show these atoms", missing)
        self._sleep_resting()

    def _sleep_resting(self) -> None:
        """Put what rests to sleep, at rest: every movable thing no hand holds, and the liquid. Bullet
        then skips them until something touches them (a hand, a falling thing, poured liquid wakes
        them, and all they touch), instead of solving their resting contacts at every step of the
        skill that follows (measured: most of a step's cost in a scene of resting things). Its own
        timer would put them to sleep only after two seconds at rest. What is still settling (the
        liquid moves at about 1 cm/s after the settling steps) is stopped first, so that it wakes
        from rest."""
        cid = self.world.cid
        held = {r.held for r in self.arms.values() if r.held is not None}
        for b in self._loose_bodies():
            if b not in held:
                p.resetBaseVelocity(b, (0, 0, 0), (0, 0, 0), physicsClientId=cid)
                p.changeDynamics(b, -1, activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING | p.ACTIVATION_STATE_SLEEP,
                                 physicsClientId=cid)

    def _loose_bodies(self) -> list[int]:
        """The bodies that can move: every movable thing and every particle of liquid."""
        return [self.body(o.name) for o in self.movables()] + list(self.particles)

    def _wake(self) -> None:
        """Wake every movable thing and the liquid, and let none fall asleep by itself again (as
        Bullet's bodies are by default): before anything is teleported, since a sleeping body put
        somewhere else would hang there (neither ``restoreState`` nor a new pose wakes it)."""
        cid = self.world.cid
        for b in self._loose_bodies():
            p.changeDynamics(b, -1, activationState=p.ACTIVATION_STATE_WAKE_UP | p.ACTIVATION_STATE_DISABLE_SLEEPING,
                             physicsClientId=cid)

    def arrange(self, state: frozenset[Atom]) -> None:
        """Put every body where ``state`` says, without stepping physics (reset = arrange + settle + verify).

        The spots chosen for the last arranged state are remembered, so a reset to a state that
        ``sample_state`` has just arranged reuses its layout (a crowded table stays solvable)."""
        self._new_spots: dict[str, tuple[float, float]] = {}
        self._arrange(state)
        self._spots, self._spots_for = self._new_spots, state

    def _arrange(self, state: frozenset[Atom]) -> None:
        check_state_vocabulary(self.ts, state)
        rel, bad = self.relations(state)
        if bad:
            raise UnrealizableState("an object cannot be in two places at once", bad)
        init_rel = self.initial_relations()
        for o in self.movables():  # objects the state says nothing about stay where init puts them
            rel.setdefault(o.name, init_rel.get(o.name, ("on", o.support or "")))
        holders = [arm for how, t in rel.values() if how in ("held", "held2") for arm in t.split("|")]
        if len(holders) != len(set(holders)):
            raise UnrealizableState("a gripper cannot hold two things",
                                    [a for a in state if self.semantics.roles.get(a.predicate) == "holding"])
        cid = self.world.cid
        for arm in self.arms.values():
            arm.release()
            arm.restore_contacts()
        self._wake()  # what the last reset put to sleep would hang where it is put now
        p.restoreState(self._clean, physicsClientId=cid)
        # restoreState keeps the contact pairs of the old layout; a collision pass with the
        # bodies parked apart drops them (else a stale manifold shoves the new stack apart).
        p.performCollisionDetection(physicsClientId=cid)
        if self.spec.platform.value == "mobile":
            for arm in self.arms.values():
                arm.set_base(0.0, 0.0, 0.0)  # the robot waits in the middle of the room
        for arm in self.arms.values():
            arm.set_joints(HOME, 0.04)
        self._arrange_fixtures(state)
        placed: dict[str, tuple[float, float, float]] = {}
        occupied: dict[str, list[tuple[float, float, float]]] = {}  # support -> [(x, y, radius)]
        vessels_at: dict[str, list[tuple[float, float]]] = {}  # support -> the vessels placed on it so far
        pending = dict(rel)
        # vessels first: the others then keep out of the side-grasping hand's way to them
        order = {x: (self.spec.objects[x].kind != Kind.VESSEL, x) for x in pending}
        for _ in range(len(pending) + 1):
            progress = False
            for x, (how, target) in sorted(pending.items(), key=lambda kv: order[kv[0]]):
                o = self.spec.objects[x]
                if how == "on" and self.kinds.get(target) in ("item", "box") and target not in placed:
                    continue  # its support is not placed yet
                if how == "on" and self.kinds.get(target) in ("item", "box") and \
                        any(t == ("on", target) for y, t in rel.items() if y != x and y in placed):
                    raise UnrealizableState(f"{target} cannot carry two things",
                                            [Atom(a.predicate, a.args) for a in state if a.args[-1:] == (target,)])
                self._place(o, how, target, placed, occupied, state, vessels_at)
                del pending[x]
                progress = True
                break
            if not pending:
                break
            if not progress:
                raise UnrealizableState("objects stand on each other in a cycle",
                                        [a for a in state if a.args and a.args[0] in pending])
        self._arrange_liquid(state)

    def _arrange_fixtures(self, state: frozenset[Atom]) -> None:
        roles = self.semantics.roles
        door: dict[str, str] = {}
        on: dict[str, bool] = {}
        for a in sorted(self.ts.init):  # the initial state's, where nothing below decides
            role = roles.get(a.predicate)
            if role in ("open", "closed") and a.args and a.args[0] in self.chests:
                door[a.args[0]] = role
            elif role in ("switchedon", "switchedoff") and a.args and a.args[0] in self.buttons:
                on[a.args[0]] = role == "switchedon"
        # Where the predicates that fit a lid (or a button) all say one side (open, or switched on),
        # an atom of them missing from the state says the other side: the state is what is
        # observed, and nothing else could observe it. (A set with only "open" had its cabinets that
        # started open kept open in every state that left them out, and never saw the open skill
        # work.) With predicates of both sides, a state saying neither leaves it as it starts.
        sides: dict[str, dict[str, list[str]]] = {}  # thing -> role -> the predicates of it that fit
        for name, role in roles.items():
            pred = self.semantics.preds[name]
            if role in ("open", "closed", "switchedon", "switchedoff") and pred.arity == 1:
                for x in (self.chests if role in ("open", "closed") else self.buttons):
                    if self.semantics.fits(pred, (x,)):
                        sides.setdefault(x, {}).setdefault(role, []).append(name)
        other = {"open": "closed", "closed": "open", "switchedon": False, "switchedoff": True}
        for x, by_role in sides.items():
            if len(by_role) == 1:
                (role, names), = by_role.items()
                if not any(Atom(n, (x,)) in state for n in names):
                    (door if role in ("open", "closed") else on)[x] = other[role]  # type: ignore[index]
        for a in sorted(state):  # what the state says
            role = roles.get(a.predicate)
            if role in ("open", "closed") and a.args and a.args[0] in self.chests:
                door[a.args[0]] = role
            elif role in ("switchedon", "switchedoff") and a.args and a.args[0] in self.buttons:
                on[a.args[0]] = role == "switchedon"
        for kind in ("door", "switch"):
            for a in sorted(state):
                r = roles.get(a.predicate)
                if not a.args or not ((kind == "door" and r in ("open", "closed") and door.get(a.args[0]) != r) or
                                      (kind == "switch" and r in ("switchedon", "switchedoff")
                                       and on.get(a.args[0]) != (r == "switchedon"))):
                    continue
                x = a.args[0]
                said = {"open": "open", "closed": "closed", "switchedon": "switched on", "switchedoff": "switched off"}
                if x not in (self.chests if kind == "door" else self.buttons):
                    what = article(self.kinds.get(x) or "thing")
                    has = "no lid, door or drawer" if kind == "door" else "no on/off button"
                    fix = "door, drawer or appliance" if kind == "door" else "switch or appliance"
                    raise UnrealizableState(
                        f"{a} says {x} is {said[r]}, but {x} is built as {what}, which has {has} (read so because "
                        f"{self._why(x)}); declare its kind: as a {fix}", [a])
                other = [b for b in sorted(state) if b.args[:1] == (x,) and b != a
                         and roles.get(b.predicate) in (("open", "closed") if kind == "door" else ("switchedon", "switchedoff"))]
                raise UnrealizableState(
                    f"{a} says {x} is {said[r]}, but " + (f"{other[0]} says it is {said[roles[other[0].predicate]]}"
                                                          if other else "the initial state says otherwise"), [a, *other])
        cid = self.world.cid
        for name, body in self.chests.items():
            p.resetJointState(body, 0, self.open_position(name) if door.get(name) == "open" else 0.0, 0.0,
                              physicsClientId=cid)
        for name, (body, j) in self.buttons.items():
            p.resetJointState(body, j, 0.0, 0.0, physicsClientId=cid)
            self._pressed[name] = False
            self._set_switch(name, on.get(name, False))

    def _why(self, name: str) -> str:
        """Why the reading gave ``name`` its kind (for error messages)."""
        from cabto.scene import read

        o = read(self.ts).objects.get(name)
        return o.why if o is not None else "nothing says otherwise"

    def chest_slots(self, name: str) -> list[tuple[float, float, float]]:
        """The spots on the bottom of a chest, in a row across it (world frame, on the bottom's top
        face): three (the two sides first, then the middle), or as many as the scene made the chest
        for (``SceneSpec.room``), evenly spread; in a drawer, in its part that is out of the carcass
        when it is open. The hand comes down with its fingers along the chest's depth, so things
        stand in a row across it, a hand's thickness apart."""
        o = self.spec.objects[name]
        n = self.spec.room[name]

        def row(iy: float) -> list[float]:  # offsets across the chest
            if n <= 3:
                return [iy / 2, -iy / 2, 0.0]
            span = max(0.0, iy - CHEST_SIDE)  # the hand about a grasp clears the walls
            ys = [span - 2 * span * j / (n - 1) for j in range(n)]
            return ys[::n - 1] + ys[1:-1]  # the two sides first, as with three
        if o.kind == Kind.DRAWER:
            g = FX.DrawerGeometry(o.half)
            (cx, _, cz), (ix, iy, iz) = g.box_centre, g.inner
            x = max(cx - ix + 0.03, o.half[0] - g.travel / 2)  # mid-way out of the carcass when open
            pos, orn = self.drawer_frame(name)
            return [p.multiplyTransforms(pos, orn, (x, y, cz - iz), (0, 0, 0, 1))[0] for y in row(iy)]
        ix, iy, _ = FX.ChestGeometry(o.half, False).inner
        pos, orn = p.getBasePositionAndOrientation(self.chests[name], physicsClientId=self.world.cid)
        return [p.multiplyTransforms(pos, orn, (0.0, y, FX.WALL), (0, 0, 0, 1))[0] for y in row(iy)]

    def _arrange_liquid(self, state: frozenset[Atom]) -> None:
        vessels = [v.name for v in self.spec.of(Kind.VESSEL)]
        if not vessels:
            return
        roles = self.semantics.roles
        cap = self.spec.capacity
        amount = {"full": cap, "halffull": cap // 2, "empty": 0}
        want: dict[str, int] = {}
        for a in sorted(state):
            role = roles.get(a.predicate)
            if role in amount and a.args and a.args[0] in vessels:
                if a.args[0] in want and want[a.args[0]] != amount[role]:
                    raise UnrealizableState(f"{a.args[0]} cannot have two fill levels",
                                            [b for b in state if b.args[:1] == a.args[:1] and roles.get(b.predicate) in amount])
                want[a.args[0]] = amount[role]
        total = sum(want.values())
        if total > len(self.particles):
            raise UnrealizableState(f"there is liquid for {len(self.particles)} particles, the state asks for {total}",
                                    [a for a in state if roles.get(a.predicate) in ("full", "halffull")])
        bodies = list(reversed(self.particles))
        for v in vessels:
            if want.get(v):
                self._pour_into(v, want[v], bodies)
        self._park_particles(bodies)

    def _place(self, o: BodySpec, how: str, target: str, placed, occupied, state, vessels_at) -> None:
        cid = self.world.cid
        body = self.body(o.name)
        hz = o.half[2]
        if how == "held2":
            self._place_held_by_two(o, target.split("|"), placed)
            return
        if how == "held" and self.too_big_for_one_gripper(o.name):
            raise UnrealizableState(f"{o.name} is too big for one gripper",
                                    [a for a in state if a.args[-1:] == (o.name,)])
        if how == "held":
            arm = self.arm_for(target or None)
            reach = sorted(self.spec.reach.get(arm.name, ())) or [s.name for s in self.spec.of(Kind.SURFACE)]
            # hold it over the arm's own side, out of the other arm's way
            s = min((self.spec.objects[n] for n in reach), key=lambda o: (abs(o.xy[1] - arm.base[1]), o.name))
            hold = (s.xy[0], s.xy[1] * 0.6 + arm.base[1] * 0.4, self.top(s.name) + 0.22)
            if self.spec.platform.value == "mobile":  # in front of the robot, wherever it is
                hold = (arm.base[0] + 0.45 * math.cos(arm.yaw), arm.base[1] + 0.45 * math.sin(arm.yaw),
                        self.spec.table_z + 0.25)
            orient = DOWN
            if o.kind == Kind.VESSEL:  # vessels are carried upright in a side grasp
                orient = side(math.atan2(hold[1] - arm.base[1], hold[0] - arm.base[0]))
            arm.set_joints(arm.ik(hold, orient), fingers=min(o.half[0], o.half[1]))
            inv = p.invertTransform((0, 0, 0), orient)[1]
            arm.attach_at(body, (0, 0, 0), inv)
            placed[o.name] = hold
            return
        tgt = self.spec.objects.get(target)
        if tgt is None:
            raise UnrealizableState(f"{o.name} has nowhere to be", [a for a in state if o.name in a.args])
        if how == "in" and target in self.chests:
            n = len(occupied.setdefault(target, []))
            slots = self.chest_slots(target)
            if n >= len(slots):
                raise UnrealizableState(f"{target} is full", [a for a in state if a.args[-1:] == (target,)])
            sx, sy, sz = slots[n]  # (the placement is recorded in ``occupied`` below)
            xyz = (sx, sy, sz + hz + 0.002)
        elif how == "in":
            cpos = placed.get(target)
            if cpos is None:
                raise UnrealizableState(f"{target} is not placed", [])
            n = len(occupied.setdefault(target, []))
            if n >= 4:
                raise UnrealizableState(f"{target} is full", [a for a in state if a.args[-1:] == (target,)])
            dx = (tgt.half[0] - WALL) / 2 * (1 if n % 2 else -1)
            dy = (tgt.half[1] - WALL) / 2 * (1 if n // 2 else -1)
            xyz = (cpos[0] + dx * 0.5, cpos[1] + dy * 0.5, cpos[2] - tgt.half[2] + WALL + hz + 0.002)
        elif tgt.kind in (Kind.ITEM, Kind.BOX):
            sx, sy, sz = placed[target]
            xyz = (sx, sy, sz + tgt.half[2] + hz + 0.001)
        elif tgt.kind == Kind.PLACE:
            if occupied.get(target):
                raise UnrealizableState(f"{target} can hold one thing", [a for a in state if a.args[-1:] == (target,)])
            occupied[target] = [(tgt.xy[0], tgt.xy[1], 0.0, 0.0)]
            xyz = (tgt.xy[0], tgt.xy[1], self.top(target) + hz + 0.001)
        elif tgt.kind == Kind.SURFACE:
            prefer = self._spots.get(o.name) if self._spots_for == state else o.xy
            partners = sorted({y for a in state if self.semantics.roles.get(a.predicate) == "beside" and o.name in a.args
                               for y in a.args if y != o.name and y in placed})
            ref = partners[0] if partners else None
            if ref is not None:  # asked side by side: beside each placed partner, or not at all
                xy = self.beside_spot(target, o, ref, occupied, also=tuple(partners[1:]))
                if xy is None:
                    raise UnrealizableState(f"no room beside {' and '.join(partners)} on {target} for {o.name}",
                                            [a for a in state if self.semantics.roles.get(a.predicate) == "beside"
                                             and o.name in a.args])
            else:
                xy = self.free_spot(target, o, occupied, prefer=prefer, vessels=vessels_at.get(target, ()),
                                    apart=self._beside)
            self._new_spots[o.name] = xy
            if xy is None:
                raise UnrealizableState(f"no room on {target} for {o.name}", [a for a in state if o.name in a.args])
            if o.kind == Kind.VESSEL:
                vessels_at.setdefault(target, []).append(xy)
            xyz = (xy[0], xy[1], self.top(target) + hz + 0.001)
        else:
            raise UnrealizableState(f"{o.name} cannot be on {target}", [a for a in state if o.name in a.args])
        occupied.setdefault(target, []).append((xyz[0], xyz[1], o.half[0], o.half[1]))
        yaw = 0.0
        p.resetBasePositionAndOrientation(body, xyz, p.getQuaternionFromEuler((0, 0, yaw)), physicsClientId=cid)
        placed[o.name] = xyz

    def wall_grasps(self, name: str, pose=None) -> dict[str, tuple[float, float, float]]:
        """Where each arm grasps a big box: the top of the side wall facing it (world frame)."""
        o = self.spec.objects[name]
        (bx, by, bz), _ = pose or p.getBasePositionAndOrientation(self.body(name), physicsClientId=self.world.cid)
        out = {}
        for arm_name, arm in self.arms.items():
            side = 1.0 if arm.base[1] > by else -1.0
            out[arm_name] = (bx, by + side * (o.half[1] - WALL / 2), bz + o.half[2] - 0.02)
        return out

    def _place_held_by_two(self, o: BodySpec, arm_names: list[str], placed) -> None:
        shared = set.intersection(*(set(self.spec.reach.get(a, ())) for a in arm_names)) or \
            {s.name for s in self.spec.of(Kind.SURFACE)}
        s = self.spec.objects[sorted(shared)[0]]
        center = (s.xy[0], s.xy[1], self.top(s.name) + o.half[2] + 0.12)
        body = self.body(o.name)
        p.resetBasePositionAndOrientation(body, center, (0, 0, 0, 1), physicsClientId=self.world.cid)
        grasps = self.wall_grasps(o.name, (center, (0, 0, 0, 1)))
        for a in arm_names:
            arm = self.arms[a]
            arm.set_joints(arm.ik(grasps[a], DOWN), fingers=WALL / 2)
            arm.attach(body)
        placed[o.name] = center

    @staticmethod
    def _corridor_blocked(base, xy, taken, strict: bool, margin: float = 0.0, length: float = 0.25) -> bool:
        """Whether something stands where a side-grasping hand (about 20 cm wide) and its wrist come
        in from an arm's ``base`` (x, y) towards ``xy`` (the last ``length`` metres), ``margin`` wider."""
        if not strict:
            return False
        yaw = math.atan2(xy[1] - base[1], xy[0] - base[0])
        ux, uy = math.cos(yaw), math.sin(yaw)
        for tx, ty, thx, thy in taken:
            rx, ry = tx - xy[0], ty - xy[1]
            along = -(rx * ux + ry * uy)
            across = abs(-rx * uy + ry * ux)
            if 0.0 < along < length and across < 0.1 + max(thx, thy) + margin:
                return True
        return False

    def beside_spot(self, surface: str, o: BodySpec, ref: str, occupied=None, arm=None, also=()):
        """A free spot on ``surface`` for ``o`` beside ``ref`` (centres at most ``BESIDE`` apart) and
        beside each of ``also``, the nearest free one round ``ref``; None if there is none."""
        def xy(n):
            return p.getBasePositionAndOrientation(self.body(n), physicsClientId=self.world.cid)[0][:2]

        rx, ry = xy(ref)
        others = [xy(n) for n in also if n != ref]
        q = self.spec.objects[ref]
        d = max(q.half[0], q.half[1]) + max(o.half[0], o.half[1]) + 0.025
        for k in range(12):
            a = 2 * math.pi * k / 12
            want = (rx + d * math.cos(a), ry + d * math.sin(a))
            got = self.free_spot(surface, o, occupied, prefer=want, arm=arm, apart=True, beside=ref,
                                 near=tuple(n for n in also if n != ref))
            if got is not None and all(math.hypot(got[0] - x, got[1] - y) <= BESIDE for x, y in [(rx, ry), *others]):
                return got
        return None

    def free_spot(self, surface: str, o: BodySpec, occupied=None, prefer=None, arm=None, vessels=(),
                  apart: bool | None = None, beside: str | None = None, near: tuple[str, ...] = ()):
        """A spot on ``surface`` where ``o`` touches nothing and no place (None if there is none);
        with ``arm``, one that arm reaches (else one some arm working on the surface reaches).
        ``occupied`` and ``vessels`` (x, y): what an arrangement has placed so far; without
        ``occupied``, what stands on the surface now. Where the task set relates things side by
        side (``apart``, the default then), the spot is further than ``BESIDE`` from every other
        thing on the surface but ``beside`` and ``near``: nothing is side by side unless asked."""
        if apart is None:
            apart = self._beside
        s = self.spec.objects[surface]
        vessels = list(vessels)
        if occupied is None:
            occupied = {}
            f = self.facts()
            for x, sup in f.support.items():
                if sup == surface and x != o.name:
                    pos = p.getBasePositionAndOrientation(self.body(x), physicsClientId=self.world.cid)[0]
                    q = self.spec.objects[x]
                    occupied.setdefault(surface, []).append((pos[0], pos[1], q.half[0], q.half[1]))
                    if q.kind == Kind.VESSEL:
                        vessels.append((pos[0], pos[1]))
        # Footprints are axis-aligned rectangles (objects are reset and placed upright, yaw 0).
        taken = list(occupied.get(surface, []))
        asked = [p.getBasePositionAndOrientation(self.body(n), physicsClientId=self.world.cid)[0][:2]
                 for n in ((beside,) if beside is not None else ()) + tuple(near)]
        neighbours = [(tx, ty) for tx, ty, _, _ in taken
                      if all(math.hypot(tx - rx, ty - ry) > 1e-3 for rx, ry in asked)]
        taken += [(q.xy[0], q.xy[1], q.half[0], q.half[1]) for q in self.spec.objects.values()
                  if q.kind in (Kind.PLACE, Kind.SURFACE) and q.support == surface]
        hx, hy = o.half[0], o.half[1]
        mx, my = max(0.0, s.half[0] - hx - 0.015), max(0.0, s.half[1] - hy - 0.015)
        candidates = [tuple(prefer)] if prefer else []
        candidates += [(s.xy[0] + self.rng.uniform(-mx, mx), s.xy[1] + self.rng.uniform(-my, my)) for _ in range(60)]
        # then a systematic scan, so a crowded table's last free spot is found
        candidates += [(s.xy[0] + mx * (i / 4 - 1), s.xy[1] + my * (j / 4 - 1)) for i in range(9) for j in range(9)]
        # Within reach of an arm that works on this surface; the mobile robot works on it from the
        # stand pose in front of its station (it drives there), wherever it is now.
        if self.spec.platform.value == "mobile":
            stand = self._stand_of(surface)
            bases = [stand] if stand is not None else []
            vessel_bases = bases
        else:
            bases = [arm.base] if arm is not None else \
                [a.base for a in self.arms.values() if surface in self.spec.reach.get(a.name, (surface,))]
            vessel_bases = [a.base for a in self.arms.values() if surface in self.spec.reach.get(a.name, ())]
        # Vessels are grasped from the side: room for the hand if possible, else a little less. Other
        # things: room for a finger beside them if possible (a pick between two neighbours 2 cm away
        # on both sides pushed one over), else 2 cm.
        gaps = (0.12, 0.07) if o.kind == Kind.VESSEL else (0.035, 0.02)
        passes = [(gap, candidates) for gap in gaps]
        if prefer and o.kind != Kind.VESSEL:
            # A preferred spot (a hint, or the layout the sampler just chose) is kept wherever it is
            # valid at all; only the free choice looks for the roomier spots first.
            passes.insert(0, (gaps[-1], candidates[:1]))
        for gap, tried in passes:
            for xy in tried:
                if abs(xy[0] - s.xy[0]) > mx + 1e-9 or abs(xy[1] - s.xy[1]) > my + 1e-9:
                    continue
                if bases and not any(REACH_IN <= math.hypot(xy[0] - b[0], xy[1] - b[1]) <= REACH_OUT
                                     for b in bases):
                    continue
                if o.kind == Kind.VESSEL and any(
                        not 0.47 < math.hypot(xy[0] - b[0], xy[1] - b[1]) < 0.75
                        or self._corridor_blocked(b, xy, taken, gap == 0.12)
                        for b in vessel_bases):
                    continue  # room between the arm's base and the vessel, and within reach
                # not in the way of the hand that grasps a vessel here from the side (an item in
                # its corridor is swept off the table; measured: one 27 cm before the vessel), where
                # there is room for that; 3 cm wider, for the nudge a deployment's layout gets
                if o.kind != Kind.VESSEL and gap == gaps[0] and any(
                        self._corridor_blocked(b, v, [(xy[0], xy[1], hx, hy)], True, margin=0.03, length=0.4)
                        for v in vessels for b in vessel_bases):
                    continue
                if apart and any(math.hypot(xy[0] - nx, xy[1] - ny) <= BESIDE + 0.01 for nx, ny in neighbours):
                    continue
                if all(abs(xy[0] - tx) > hx + thx + gap or abs(xy[1] - ty) > hy + thy + gap
                       for tx, ty, thx, thy in taken):
                    return xy
        return None

    def _stand_of(self, surface: str) -> tuple[float, float] | None:
        """Where the mobile robot stands to work on ``surface`` (its station's stand pose)."""
        seen = set()
        while surface not in self.spec.stands:
            seen.add(surface)
            surface = self.spec.objects[surface].support
            if surface is None or surface in seen:
                return None
        return self.spec.stands[surface][:2]

    # -- sampling ------------------------------------------------------------------------------

    def _sample_state(self, required: frozenset[Atom], rng: random.Random) -> frozenset[Atom]:
        """:meth:`sample_state` in the canonical task set's atoms."""
        from cabto.sim.pybullet.sampling import sample_state

        self._reseed(rng.getrandbits(64))  # the reset that follows arranges with this seed
        out = sample_state(self, frozenset(required), rng)
        self._sampled = True
        return out
