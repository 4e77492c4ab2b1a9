"""The PyBullet simulator: scenes built from task sets, reset to symbolic states,
observation from geometry, and rendering.

``reset(state)`` puts every movable object where the state says (on a
support, in a container, in a gripper), at a free spot drawn from the
simulator's seeded generator, lets the world settle, and verifies by
observation. ``observe()`` decides every observable atom from poses and
closest points (see :mod:`cabto.sim.pybullet.semantics` for what each
predicate means).
"""

from __future__ import annotations

import math
import random

import pybullet as p

from cabto.core.atoms import Atom
from cabto.core.tasks import TaskSet
from cabto.plugins.interfaces import Simulator, UnrealizableState, check_state_vocabulary
from cabto.sim.pybullet.robot import DOWN, HOME, Panda, side
from cabto.sim.pybullet import fixtures as FX
from cabto.sim.pybullet.scene import (CHESTS, MOVABLE, PARTICLE_RADIUS, Kind, ObjectSpec, SceneSpec, build_spec,
                                      classify, too_big_for_one_gripper)
from cabto.sim.pybullet.semantics import Facts, Semantics
from cabto.sim.pybullet.world import World

LID_OPEN = 1.0     # rad: a lid open at least this far is open
LID_SHUT = 0.08    # rad: within this of shut is closed
REST_TOL = 0.012  # how far (m) a bottom may float above a support and still rest on it
WALL = 0.006      # box wall thickness
VESSEL_WALL = 0.007


class PyBulletSimulator(Simulator):
    """Franka Panda scenes in PyBullet (DIRECT mode): single-arm and dual-arm tabletop."""

    def __init__(self, settle_steps: int = 24):
        self.settle_steps = settle_steps
        self.world: World | None = None
        self.capabilities = frozenset({"physics", "vision", "pybullet"})

    # -- building ------------------------------------------------------------------------

    def load(self, taskset: TaskSet, seed: int = 0, *, meshes: bool = True) -> None:
        """Build the scene of ``taskset`` for ``seed`` in a new physics client and reset it to the
        initial state. ``meshes=False`` gives the arms their collision geometry to look at instead of
        their visual meshes (4x faster to build; physics is the same, images are plainer)."""
        if self.world is not None:
            self.world.close()
        self.ts = taskset
        self.spec: SceneSpec = build_spec(taskset)
        self.kinds = {n: k.value for n, k in classify(taskset).items()}
        self._seed = seed
        self.rng = random.Random(seed)
        self._spots: dict[str, tuple[float, float]] = {}
        self._spots_for: frozenset[Atom] | None = None
        self._sampled = False
        self.world = w = World()
        p.resetBasePositionAndOrientation(w.ground, (0, 0, self.spec.table_z - 0.75), (0, 0, 0, 1),
                                          physicsClientId=w.cid)
        self.chests: dict[str, int] = {}                 # container -> body (joint 0: the lid hinge)
        self.buttons: dict[str, tuple[int, int]] = {}     # device -> (body, joint)
        self.switched: dict[str, bool] = {}
        self._pressed: dict[str, bool] = {}
        self.arms: dict[str, Panda] = {}
        for name, (x, y) in self.spec.arms.items():
            arm = Panda(w, name, (x, y, self.spec.table_z), meshes=meshes)
            self.arms[name] = arm
            w.robots.append(arm)
        for o in self.spec.objects.values():
            self._build(o)
        if self.buttons:
            w.hooks.append(self._latch)
        self.particles = [self._particle(i) for i in range(self.spec.particles)]
        # The liquid never touches the gripper: a grasp squeezes the pads a little into a vessel's
        # wall, and pads touching the particles inside pinned them there (a bottle picked up for
        # real then poured nothing, while one put in the hand by reset poured fine).
        from cabto.sim.pybullet.robot import FINGERS

        for arm in self.arms.values():
            for q in self.particles:
                for link in (8,) + FINGERS:
                    p.setCollisionFilterPair(arm.body, q, link, -1, 0, physicsClientId=w.cid)
        self.semantics = Semantics(taskset, self.kinds, capacity=self.spec.capacity)
        for i, o in enumerate(self.movables()):  # parked apart, out of the way
            p.resetBasePositionAndOrientation(self.body(o.name), (5 + 0.3 * i, 5, 1), (0, 0, 0, 1),
                                              physicsClientId=w.cid)
        self._park_particles(self.particles)
        # Every reset starts from this snapshot: teleporting bodies over stale contact
        # manifolds makes Bullet push them apart, and a reset must not depend on history.
        self._clean = p.saveState(physicsClientId=w.cid)
        self.capabilities = frozenset({"physics", "vision", "pybullet", "tabletop"}
                                      | ({"dual-arm"} if len(self.arms) == 2 else {"single-arm"}))
        self.reset(taskset.init)
        w.steps = 0

    def fresh(self, render: bool = False) -> None:
        """Rebuild the loaded scene in a new physics client (a unit of work starts here).

        Bullet keeps state that no saved state covers: the order of its contact manifolds, which
        every removal reshuffles, decides the order its solver visits contacts in. After any
        history a reset therefore settles a few ulps differently, and poured liquid turns such
        differences into other outcomes, so a unit's result depended on the units its worker ran
        before (``--jobs 2`` gave other systems than ``--jobs 1``). Nothing short of a new client
        clears it. Units that take no images build the arms without visual meshes, which is most
        of the cost."""
        self.load(self.ts, self._seed, meshes=render)

    def _top(self, name: str) -> float:
        """The z of the top face of a surface or place (static)."""
        o = self.spec.objects[name]
        if o.kind == Kind.PLACE:
            return self._top(o.support) if o.support else self.spec.table_z
        if o.support:
            return self._top(o.support) + 2 * o.half[2]
        return self.spec.table_z

    def _build(self, o: ObjectSpec) -> None:
        w, cid = self.world, self.world.cid
        if o.kind == Kind.ARM:
            w.add(o.name, self.arms[o.name].body)
            return
        if o.kind == Kind.SURFACE:
            top = self._top(o.name)
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=o.half, physicsClientId=cid)
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=o.half, rgbaColor=o.rgba, physicsClientId=cid)
            b = p.createMultiBody(0, col, vis, (o.xy[0], o.xy[1], top - o.half[2]), physicsClientId=cid)
            p.changeDynamics(b, -1, lateralFriction=1.0, physicsClientId=cid)
            w.add(o.name, b)
        elif o.kind == Kind.PLACE:
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=o.half, rgbaColor=o.rgba, physicsClientId=cid)
            b = p.createMultiBody(0, -1, vis, (o.xy[0], o.xy[1], self._top(o.name) + o.half[2]),
                                  physicsClientId=cid)
            w.add(o.name, b)
        elif o.kind == Kind.ITEM:
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=o.half, physicsClientId=cid)
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=o.half, rgbaColor=o.rgba, physicsClientId=cid)
            b = p.createMultiBody(o.mass, col, vis, (0, 0, -0.5), physicsClientId=cid)
            p.changeDynamics(b, -1, lateralFriction=1.0, spinningFriction=0.002, rollingFriction=0.0001,
                             physicsClientId=cid)
            w.add(o.name, b)
        elif o.kind in CHESTS or o.kind == Kind.SWITCH:
            if o.kind == Kind.SWITCH:
                urdf = FX.switch_urdf(o.half)
            else:
                urdf = FX.chest_urdf(FX.ChestGeometry(o.half, button=o.kind == Kind.APPLIANCE), o.rgba)
            lift = FX.COUNTER if o.kind in CHESTS else 0.0  # chests stand on a counter, at the arm's height
            b = p.loadURDF(FX.urdf_file(urdf), (o.xy[0], o.xy[1], self.spec.table_z + lift),
                           p.getQuaternionFromEuler((0, 0, o.yaw)), useFixedBase=True, physicsClientId=cid)
            w.add(o.name, b)
            if o.kind in CHESTS:
                self.chests[o.name] = b
                # joint friction holds the lid where it is left
                p.setJointMotorControl2(b, 0, p.VELOCITY_CONTROL, targetVelocity=0, force=0.8, physicsClientId=cid)
            if o.kind in (Kind.APPLIANCE, Kind.SWITCH):
                joint = p.getNumJoints(b, physicsClientId=cid) - 1
                self.buttons[o.name] = (b, joint)
                # a weak spring pushes the button back up
                p.setJointMotorControl2(b, joint, p.POSITION_CONTROL, targetPosition=0, force=3,
                                        physicsClientId=cid)
                self.switched[o.name] = False
                self._pressed[o.name] = False
        elif o.kind in (Kind.BOX, Kind.VESSEL):
            # An open box or vessel: a compound of five boxes (concave meshes cannot move in Bullet).
            hx, hy, hz = o.half
            t = WALL if o.kind == Kind.BOX else VESSEL_WALL
            parts = [((hx, hy, t / 2), (0, 0, -hz + t / 2)),
                     ((t / 2, hy, hz), (hx - t / 2, 0, 0)), ((t / 2, hy, hz), (-hx + t / 2, 0, 0)),
                     ((hx, t / 2, hz), (0, hy - t / 2, 0)), ((hx, t / 2, hz), (0, -hy + t / 2, 0))]
            col = p.createCollisionShapeArray([p.GEOM_BOX] * 5, halfExtents=[h for h, _ in parts],
                                              collisionFramePositions=[c for _, c in parts], physicsClientId=cid)
            vis = p.createVisualShapeArray([p.GEOM_BOX] * 5, halfExtents=[h for h, _ in parts],
                                           visualFramePositions=[c for _, c in parts],
                                           rgbaColors=[o.rgba] * 5, physicsClientId=cid)
            b = p.createMultiBody(o.mass, col, vis, (0, 0, -0.5), physicsClientId=cid)
            p.changeDynamics(b, -1, lateralFriction=0.8, physicsClientId=cid)
            w.add(o.name, b)

    def _latch(self) -> None:
        """After every step: a button pushed past 60% of its travel toggles its device once."""
        cid = self.world.cid
        for name, (b, j) in self.buttons.items():
            down = p.getJointState(b, j, physicsClientId=cid)[0] < -0.6 * FX.BUTTON_TRAVEL
            if down and not self._pressed[name]:
                self._set_switch(name, not self.switched[name])
            self._pressed[name] = down

    def _set_switch(self, name: str, on: bool) -> None:
        self.switched[name] = on
        b, j = self.buttons[name]
        p.changeVisualShape(b, j, rgbaColor=(0.1, 0.8, 0.2, 1) if on else (0.8, 0.1, 0.1, 1),
                            physicsClientId=self.world.cid)

    def lid_angle(self, name: str) -> float:
        return p.getJointState(self.chests[name], 0, physicsClientId=self.world.cid)[0]

    def _particle(self, i: int) -> int:
        cid = self.world.cid
        col = p.createCollisionShape(p.GEOM_SPHERE, radius=PARTICLE_RADIUS, physicsClientId=cid)
        vis = p.createVisualShape(p.GEOM_SPHERE, radius=PARTICLE_RADIUS, rgbaColor=(0.97, 0.97, 0.95, 1),
                                  physicsClientId=cid)
        b = p.createMultiBody(0.003, col, vis, (0, 0, -0.5), physicsClientId=cid)
        p.changeDynamics(b, -1, lateralFriction=0.1, rollingFriction=0.0, restitution=0.0,
                         ccdSweptSphereRadius=0.8 * PARTICLE_RADIUS, physicsClientId=cid)
        return b

    def _park_particles(self, bodies) -> None:
        for i, b in enumerate(bodies):  # far away, apart: liquid that is nowhere
            p.resetBasePositionAndOrientation(b, (-5 - 0.05 * (i % 20), -5 - 0.05 * (i // 20), 0.5), (0, 0, 0, 1),
                                              physicsClientId=self.world.cid)
            p.resetBaseVelocity(b, (0, 0, 0), (0, 0, 0), physicsClientId=self.world.cid)

    def fill_counts(self) -> dict[str, int]:
        """Particles inside each vessel (in its frame, within its inner walls)."""
        inside = self._particles_inside()
        return {v.name: len(inside.get(v.name, ())) for v in self.spec.of(Kind.VESSEL)}

    def _pour_into(self, vessel: str, n: int, bodies: list[int]) -> None:
        """Put ``n`` particles (taken from ``bodies``) in layers inside ``vessel``, upright at its pose."""
        v = self.spec.objects[vessel]
        pos, orn = p.getBasePositionAndOrientation(self.body(vessel), physicsClientId=self.world.cid)
        inner = v.half[0] - VESSEL_WALL - PARTICLE_RADIUS - 0.001
        per_row = max(1, int(2 * inner / (2 * PARTICLE_RADIUS + 0.0005)) + 1)
        step = 2 * inner / (per_row - 1) if per_row > 1 else 0.0
        for k in range(n):
            layer, cell = divmod(k, per_row * per_row)
            i, j = divmod(cell, per_row)
            local = (-inner + i * step, -inner + j * step,
                     -v.half[2] + VESSEL_WALL + PARTICLE_RADIUS + 0.001 + layer * 2.05 * PARTICLE_RADIUS)
            world, _ = p.multiplyTransforms(pos, orn, local, (0, 0, 0, 1))
            b = bodies.pop()
            p.resetBasePositionAndOrientation(b, world, (0, 0, 0, 1), physicsClientId=self.world.cid)
            p.resetBaseVelocity(b, (0, 0, 0), (0, 0, 0), physicsClientId=self.world.cid)

    # -- interface ---------------------------------------------------------------------------

    def observable_predicates(self) -> frozenset[str]:
        return self.semantics.observable

    @property
    def steps(self) -> int:
        return self.world.steps

    def close(self) -> None:
        if self.world is not None:
            self.world.close()
        self.world = None

    def render(self, width: int = 320, height: int = 240) -> bytes:
        eye, target = self.spec.camera
        return self.world.render(eye, target, width, height)

    def jitter(self, rng: random.Random, xy: float = 0.012, yaw: float = 0.25) -> bool:
        """Nudge every resting movable object by up to ``xy`` metres and ``yaw`` radians (a vessel's
        liquid moves with it), settle, and keep the nudge only if the observed atoms stay the same:
        a varied layout of the same state, for deployment runs. ``True`` when kept."""
        from cabto.sim.pybullet.scene import yaw_of

        cid = self.world.cid
        before = self.observe()
        held = {r.held for r in self.arms.values() if r.held is not None}
        saved = {b: p.getBasePositionAndOrientation(b, physicsClientId=cid) for b in self.particles}
        inside = self._particles_inside()
        for o in self.movables():
            b = self.body(o.name)
            if b in held:
                continue
            pos, orn = p.getBasePositionAndOrientation(b, physicsClientId=cid)
            saved[b] = (pos, orn)
            new = (pos[0] + rng.uniform(-xy, xy), pos[1] + rng.uniform(-xy, xy), pos[2] + 0.002)
            turn = 0.0 if o.kind == Kind.VESSEL else rng.uniform(-yaw, yaw)
            new_orn = p.getQuaternionFromEuler((0, 0, yaw_of(orn) + turn))
            p.resetBasePositionAndOrientation(b, new, new_orn, physicsClientId=cid)
            # carry the liquid along: the same rigid motion for the particles inside
            inv_p, inv_o = p.invertTransform(pos, orn)
            for q in inside.get(o.name, ()):
                qp, qo = saved[q]
                rel = p.multiplyTransforms(inv_p, inv_o, qp, qo)
                moved = p.multiplyTransforms(new, new_orn, rel[0], rel[1])
                p.resetBasePositionAndOrientation(q, moved[0], moved[1], physicsClientId=cid)
        self.world.step(self.settle_steps)
        if self.observe() == before:
            return True
        for b, (pos, orn) in saved.items():
            p.resetBasePositionAndOrientation(b, pos, orn, physicsClientId=cid)
            p.resetBaseVelocity(b, (0, 0, 0), (0, 0, 0), physicsClientId=cid)
        self.world.step(self.settle_steps)
        return False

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

    def body(self, name: str) -> int:
        return self.world.bodies[name]

    def movables(self) -> list[ObjectSpec]:
        return [o for o in self.spec.objects.values() if o.kind in MOVABLE]

    def too_big_for_one_gripper(self, name: str) -> bool:
        return too_big_for_one_gripper(self.spec.objects[name])

    def facts_arms(self) -> list[str]:
        """The arms as observation names them ("" for the one arm a task set does not name)."""
        return [a if a in self.kinds else "" for a in self.arms]

    def arm_for(self, name: str | None) -> Panda:
        if not name:
            return next(iter(self.arms.values()))
        return self.arms[name]

    # -- observation ---------------------------------------------------------------------------

    def facts(self) -> Facts:
        w, cid = self.world, self.world.cid
        f = Facts(reach={a: s for a, s in self.spec.observed_reach.items() if a in self.kinds})
        for a, r in self.arms.items():  # an arm the task set does not name is ""
            f.held[a if a in self.kinds else ""] = w.name_of(r.held) if r.held is not None else None
        for o in self.spec.of(Kind.SURFACE):  # boards are fixed on their tables
            if o.support:
                f.support[o.name] = o.support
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
                    if (abs(bottom - self._top(s.name)) < REST_TOL and abs(pos[0] - s.xy[0]) < s.half[0] + 0.01
                            and abs(pos[1] - s.xy[1]) < s.half[1] + 0.01):
                        sup = s.name
                        break
            if sup is None:
                for s in self.spec.of(Kind.SURFACE):
                    if (abs(bottom - self._top(s.name)) < REST_TOL and abs(pos[0] - s.xy[0]) < s.half[0]
                            and abs(pos[1] - s.xy[1]) < s.half[1]):
                        sup = s.name
                if sup is not None and not p.getClosestPoints(self.body(o.name), self.body(sup), 0.01,
                                                               physicsClientId=cid):
                    sup = None
            if sup is not None:
                f.support[o.name] = sup
        f.fill = self.fill_counts()
        for name in self.chests:
            a = self.lid_angle(name)
            f.door[name] = "open" if a >= LID_OPEN else "closed" if a <= LID_SHUT else None
        f.switched = dict(self.switched)
        return f

    def _container_of(self, o: ObjectSpec, pos, poses) -> str | None:
        for name, body in self.chests.items():
            cpos, corn = p.getBasePositionAndOrientation(body, physicsClientId=self.world.cid)
            inv_p, inv_o = p.invertTransform(cpos, corn)
            rel, _ = p.multiplyTransforms(inv_p, inv_o, pos, (0, 0, 0, 1))
            ix, iy, _ = FX.ChestGeometry(self.spec.objects[name].half, False).inner
            if abs(rel[0]) < ix and abs(rel[1]) < iy and 0 < rel[2] < 2 * self.spec.objects[name].half[2]:
                return name
        return self._box_of(o, pos, poses)

    def _box_of(self, o: ObjectSpec, pos, poses) -> str | None:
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

    def observe(self) -> frozenset[Atom]:
        return self.semantics.atoms(self.facts())

    # -- reset ------------------------------------------------------------------------------------

    def _relations(self, state: frozenset[Atom]) -> tuple[dict[str, tuple[str, str]], list[Atom]]:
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
            if x in rel and rel[x] != new:
                if new[0] == "held" and rel[x][0] in ("held", "held2") and new[1] not in rel[x][1].split("|"):
                    new = ("held2", "|".join(sorted(rel[x][1].split("|") + [new[1]])))  # two arms carry it
                else:
                    bad += [b for b in (said[x], a) if b not in bad]  # both sides of the contradiction
            rel[x] = new
            said.setdefault(x, a)
        return rel, bad

    def _reseed(self, seed: object) -> None:
        """Make what follows a function of ``seed`` only, not of the calls before it: the random
        spots ``arrange`` draws, and the layout it remembers. Without this, the same start arranged
        after a different history lands elsewhere, and runs differ with the number of workers."""
        self.rng = random.Random(f"{self._seed}:{seed}")
        self._spots, self._spots_for = {}, None

    def reset(self, state: frozenset[Atom]) -> None:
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
        got = self.observe()
        missing = sorted(state - got)
        if missing:
            raise UnrealizableState("after settling the scene does not show these atoms", missing)

    def arrange(self, state: frozenset[Atom]) -> None:
        """Put every body where ``state`` says, without stepping physics (reset = arrange + settle + verify).

        The spots chosen for the last arranged state are remembered, so a reset to a state that
        ``sample_state`` has just arranged reuses its layout (a crowded table stays solvable)."""
        self._new_spots: dict[str, tuple[float, float]] = {}
        self._arrange(state)
        self._spots, self._spots_for = self._new_spots, state

    def _arrange(self, state: frozenset[Atom]) -> None:
        check_state_vocabulary(self.ts, state)
        rel, bad = self._relations(state)
        if bad:
            raise UnrealizableState("an object cannot be in two places at once", bad)
        init_rel, _ = self._relations(self.ts.init)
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
        pending = dict(rel)
        for _ in range(len(pending) + 1):
            progress = False
            for x, (how, target) in sorted(pending.items()):
                o = self.spec.objects[x]
                if how == "on" and self.kinds.get(target) in ("item", "box") and target not in placed:
                    continue  # its support is not placed yet
                if how == "on" and self.kinds.get(target) in ("item", "box") and \
                        any(t == ("on", target) for y, t in rel.items() if y != x and y in placed):
                    raise UnrealizableState(f"{target} cannot carry two things",
                                            [Atom(a.predicate, a.args) for a in state if a.args[-1:] == (target,)])
                self._place(o, how, target, placed, occupied, state)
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
        for a in sorted(self.ts.init) + sorted(state):  # the state overrides the initial defaults
            role = roles.get(a.predicate)
            if role in ("open", "closed") and a.args and a.args[0] in self.chests:
                door[a.args[0]] = role
            elif role in ("switchedon", "switchedoff") and a.args and a.args[0] in self.buttons:
                on[a.args[0]] = role == "switchedon"
        for kind, table in (("door", door), ("switch", on)):
            for a in state:
                r = roles.get(a.predicate)
                if a.args and ((kind == "door" and r in ("open", "closed") and door.get(a.args[0]) != r) or
                               (kind == "switch" and r in ("switchedon", "switchedoff")
                                and on.get(a.args[0]) != (r == "switchedon"))):
                    raise UnrealizableState(f"{a.args[0]} cannot be both", [b for b in state if b.args == a.args
                                                                            and roles.get(b.predicate) == r])
        cid = self.world.cid
        for name, body in self.chests.items():
            p.resetJointState(body, 0, 1.35 if door.get(name) == "open" else 0.0, 0.0, physicsClientId=cid)
        for name, (body, j) in self.buttons.items():
            p.resetJointState(body, j, 0.0, 0.0, physicsClientId=cid)
            self._pressed[name] = False
            self._set_switch(name, on.get(name, False))

    def chest_slots(self, name: str) -> list[tuple[float, float, float]]:
        """Two spots on the bottom of a chest, side by side (world frame, on the bottom's top face)."""
        o = self.spec.objects[name]
        ix, iy, _ = FX.ChestGeometry(o.half, False).inner
        pos, orn = p.getBasePositionAndOrientation(self.chests[name], physicsClientId=self.world.cid)
        return [p.multiplyTransforms(pos, orn, (0.0, sy * iy / 2, FX.WALL), (0, 0, 0, 1))[0] for sy in (1, -1)]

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

    def _place(self, o: ObjectSpec, how: str, target: str, placed, occupied, state) -> None:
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
            hold = (s.xy[0], s.xy[1] * 0.6 + arm.base[1] * 0.4, self._top(s.name) + 0.22)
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
            xyz = (tgt.xy[0], tgt.xy[1], self._top(target) + hz + 0.001)
        elif tgt.kind == Kind.SURFACE:
            prefer = self._spots.get(o.name) if self._spots_for == state else o.xy
            xy = self.free_spot(target, o, occupied, prefer=prefer)
            self._new_spots[o.name] = xy
            if xy is None:
                raise UnrealizableState(f"no room on {target} for {o.name}", [a for a in state if o.name in a.args])
            xyz = (xy[0], xy[1], self._top(target) + hz + 0.001)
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

    def _place_held_by_two(self, o: ObjectSpec, arm_names: list[str], placed) -> None:
        shared = set.intersection(*(set(self.spec.reach.get(a, ())) for a in arm_names)) or \
            {s.name for s in self.spec.of(Kind.SURFACE)}
        s = self.spec.objects[sorted(shared)[0]]
        center = (s.xy[0], s.xy[1], self._top(s.name) + o.half[2] + 0.12)
        body = self.body(o.name)
        p.resetBasePositionAndOrientation(body, center, (0, 0, 0, 1), physicsClientId=self.world.cid)
        grasps = self.wall_grasps(o.name, (center, (0, 0, 0, 1)))
        for a in arm_names:
            arm = self.arms[a]
            arm.set_joints(arm.ik(grasps[a], DOWN), fingers=WALL / 2)
            arm.attach(body)
        placed[o.name] = center

    @staticmethod
    def _corridor_blocked(arm, xy, taken, strict: bool) -> bool:
        """Whether something stands where a side-grasping hand (about 20 cm wide) and its wrist come
        in from ``arm``'s base towards ``xy`` (the last 25 cm)."""
        if not strict:
            return False
        yaw = math.atan2(xy[1] - arm.base[1], xy[0] - arm.base[0])
        ux, uy = math.cos(yaw), math.sin(yaw)
        for tx, ty, thx, thy in taken:
            rx, ry = tx - xy[0], ty - xy[1]
            along = -(rx * ux + ry * uy)
            across = abs(-rx * uy + ry * ux)
            if 0.0 < along < 0.25 and across < 0.1 + max(thx, thy):
                return True
        return False

    def free_spot(self, surface: str, o: ObjectSpec, occupied=None, prefer=None):
        """A spot on ``surface`` where ``o`` touches nothing and no place (None if there is none)."""
        s = self.spec.objects[surface]
        if occupied is None:
            occupied = {}
            f = self.facts()
            for x, sup in f.support.items():
                if sup == surface and x != o.name:
                    pos = p.getBasePositionAndOrientation(self.body(x), physicsClientId=self.world.cid)[0]
                    q = self.spec.objects[x]
                    occupied.setdefault(surface, []).append((pos[0], pos[1], q.half[0], q.half[1]))
        # Footprints are axis-aligned rectangles (objects are reset and placed upright, yaw 0).
        taken = list(occupied.get(surface, []))
        taken += [(q.xy[0], q.xy[1], q.half[0], q.half[1]) for q in self.spec.objects.values()
                  if q.kind in (Kind.PLACE, Kind.SURFACE) and q.support == surface]
        hx, hy = o.half[0], o.half[1]
        mx, my = max(0.0, s.half[0] - hx - 0.015), max(0.0, s.half[1] - hy - 0.015)
        candidates = [tuple(prefer)] if prefer else []
        candidates += [(s.xy[0] + self.rng.uniform(-mx, mx), s.xy[1] + self.rng.uniform(-my, my)) for _ in range(60)]
        # then a systematic scan, so a crowded table's last free spot is found
        candidates += [(s.xy[0] + mx * (i / 4 - 1), s.xy[1] + my * (j / 4 - 1)) for i in range(9) for j in range(9)]
        # Vessels are grasped from the side: room for the hand if possible, else a little less.
        for gap in ((0.12, 0.07) if o.kind == Kind.VESSEL else (0.02,)):
            for xy in candidates:
                if abs(xy[0] - s.xy[0]) > mx + 1e-9 or abs(xy[1] - s.xy[1]) > my + 1e-9:
                    continue
                if o.kind == Kind.VESSEL and any(
                        not 0.47 < math.hypot(xy[0] - a.base[0], xy[1] - a.base[1]) < 0.75
                        or self._corridor_blocked(a, xy, taken, gap == 0.12)
                        for a in self.arms.values() if surface in self.spec.reach.get(a.name, ())):
                    continue  # room between the arm's base and the vessel, and within reach
                if all(abs(xy[0] - tx) > hx + thx + gap or abs(xy[1] - ty) > hy + thy + gap
                       for tx, ty, thx, thy in taken):
                    return xy
        return None

    # -- sampling ------------------------------------------------------------------------------

    def sample_state(self, required: frozenset[Atom], rng: random.Random) -> frozenset[Atom]:
        from cabto.sim.pybullet.sampling import sample_state

        self._reseed(rng.getrandbits(64))  # the reset that follows arranges with this seed
        out = sample_state(self, frozenset(required), rng)
        self._sampled = True
        return out
