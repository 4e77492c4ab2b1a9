"""The PyBullet simulator: scenes built from task sets, reset to symbolic states,
observation from geometry, and rendering.

``reset(state)`` puts every movable object where the state says (on a
support, in a container, in a gripper), at a free spot drawn from the
simulator's seeded generator, lets the world settle, and verifies by
observation. ``observe()`` decides every observable atom from poses and
closest points (see :mod:`cabto.scene.semantics` for what each
predicate means). Observation and arrangement live in their own modules (mixins).
"""

from __future__ import annotations

import random

import pybullet as p

from cabto.core.atoms import Atom
from cabto.core.tasks import TaskSet
from cabto.plugins.interfaces import Simulator, UnrealizableState
from cabto.sim.pybullet.panda import Panda
from cabto.sim.pybullet import fixtures as FX
from cabto.scene import CHESTS, MOVABLE, Kind, Semantics, classify, read, too_big_for_one_gripper
from cabto.scene.orientation import canonical, flip, reversed_predicates
from cabto.sim.pybullet.scene import PARTICLE_RADIUS, VESSEL_WALL, WALL, BodySpec, SceneSpec, build_spec
from cabto.sim.pybullet.arrangement import Arrangement
from cabto.sim.pybullet.observation import Observation
from cabto.sim.pybullet.physics import HZ, Physics

LID_OPEN = 1.0     # rad: a lid open at least this far is open
LID_SHUT = 0.08    # rad: within this of shut is closed
REST_TOL = 0.012  # how far (m) a bottom may float above a support and still rest on it


class PyBulletSimulator(Observation, Arrangement, Simulator):
    """Franka Panda scenes in PyBullet (DIRECT mode): single-arm and dual-arm tabletop."""

    steps_per_second = HZ

    def __init__(self, settle_steps: int = 24):
        self.settle_steps = settle_steps
        self.world: Physics | None = None
        self._robot = None
        self.capabilities = frozenset({"physics", "vision", "pybullet", "robot"})

    # -- building ------------------------------------------------------------------------

    def load(self, taskset: TaskSet, seed: int = 0, *, meshes: bool = True, reset: bool = True) -> None:
        """Build the scene of ``taskset`` for ``seed`` in an empty physics world and reset it to the
        initial state. ``meshes=False`` is for scenes that take no images: the arms get no visual
        meshes, the things and the liquid no visual shapes (4x faster to build; the physics is the
        same bitwise, but an image would show only the arms' collision geometry and the fixtures).
        ``reset=False`` leaves the movable things parked (for a caller that resets next)."""
        # The client is kept and emptied (half the cost of connecting a new one, the same physics).
        reuse = self.world.cid if self.world is not None and self.world.cid is not None else None
        # Inside, the world speaks the canonical task set (a support or container second:
        # cabto.scene.orientation); observe, reset and sample_state turn atoms at the boundary.
        read(taskset).check()  # what the reader cannot decide stops here, naming the line to add
        self.own_ts = taskset  # as given (what fresh() reloads, what the robot API shows)
        self._reversed = reversed_predicates(taskset)
        self.ts = taskset = canonical(taskset)
        self.spec: SceneSpec = build_spec(taskset)
        self.kinds = {n: k.value for n, k in classify(taskset).items()}
        self._seed = seed
        self.rng = random.Random(seed)
        self._spots: dict[str, tuple[float, float]] = {}
        self._spots_for: frozenset[Atom] | None = None
        self._sampled = False
        self._initially: dict[str, tuple[str, str]] | None = None  # relations(init), on first use
        self.world = w = Physics(reuse)
        # Without meshes nothing is rendered: the things and the liquid get no visual shapes either
        # (half the cost of making a body; places and fixtures keep theirs, they are few).
        self._visuals = meshes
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
        self.particles = self._make_particles(self.spec.particles)
        # The liquid never touches the gripper: a grasp squeezes the pads a little into a vessel's
        # wall, and pads touching the particles inside pinned them there (a bottle picked up for
        # real then poured nothing, while one put in the hand by reset poured fine).
        from cabto.sim.pybullet.panda import FINGERS

        for arm in self.arms.values():
            for q in self.particles:
                for link in (8,) + FINGERS:
                    p.setCollisionFilterPair(arm.body, q, link, -1, 0, physicsClientId=w.cid)
        self.semantics = Semantics(taskset, self.kinds, capacity=self.spec.capacity)
        self._beside = "beside" in self.semantics.roles.values()
        for i, o in enumerate(self.movables()):  # parked apart, out of the way
            p.resetBasePositionAndOrientation(self.body(o.name), (5 + 0.3 * i, 5, 1), (0, 0, 0, 1),
                                              physicsClientId=w.cid)
        self._park_particles(self.particles)
        # Every reset starts from this snapshot: teleporting bodies over stale contact
        # manifolds makes Bullet push them apart, and a reset must not depend on history.
        self._clean = p.saveState(physicsClientId=w.cid)
        self.capabilities = frozenset({"physics", "vision", "pybullet", "robot", "tabletop"}
                                      | ({"dual-arm"} if len(self.arms) == 2 else {"single-arm"}))
        if reset:
            try:
                self._reset(taskset.init)
            except UnrealizableState as e:
                raise self._turned(e) from None
        w.steps = 0

    # -- the task set's own atoms (cabto.scene.orientation) -----------------------------------

    def _own(self, atoms) -> frozenset[Atom]:
        """Canonical atoms in the task set's own argument order, and back (the swap is its own inverse)."""
        return flip(atoms, self._reversed) if self._reversed else frozenset(atoms)

    def _turned(self, e: UnrealizableState) -> UnrealizableState:
        return UnrealizableState(e.reason, sorted(self._own(e.atoms))) if self._reversed else e

    def observe(self) -> frozenset[Atom]:
        return self._own(self._observe())

    def reset(self, state: frozenset[Atom]) -> None:
        try:
            self._reset(self._own(state))
        except UnrealizableState as e:
            raise self._turned(e) from None

    def sample_state(self, required: frozenset[Atom], rng: random.Random) -> frozenset[Atom]:
        try:
            return self._own(self._sample_state(self._own(required), rng))
        except UnrealizableState as e:
            raise self._turned(e) from None

    def fresh(self, render: bool = False) -> None:
        """Rebuild the loaded scene in an emptied physics world (a unit of work starts here).

        Bullet keeps state that no saved state covers: the order of its contact manifolds, which
        every removal reshuffles, decides the order its solver visits contacts in. After any
        history a reset therefore settles a few ulps differently, and poured liquid turns such
        differences into other outcomes, so a unit's result depended on the units its worker ran
        before (``--jobs 2`` gave other systems than ``--jobs 1``). Nothing short of a new dynamics
        world clears it (``resetSimulation`` makes one; so does a new client, at twice the
        cost). Units that take no images build the arms without visual meshes, which is most
        of the cost. The scene is left unarranged: the caller resets to the state it needs next
        (every unit of work does), so the initial state is not arranged and settled for nothing."""
        self.load(self.own_ts, self._seed, meshes=render, reset=False)

    def top(self, name: str) -> float:
        """The z of the top face of a surface or place (static)."""
        o = self.spec.objects[name]
        if o.kind == Kind.PLACE:
            return self.top(o.support) if o.support else self.spec.table_z
        if o.support:
            return self.top(o.support) + 2 * o.half[2]
        return self.spec.table_z

    def _build(self, o: BodySpec) -> None:
        w, cid = self.world, self.world.cid
        if o.kind == Kind.ARM:
            w.add(o.name, self.arms[o.name].body)
            return
        if o.kind == Kind.SURFACE:
            top = self.top(o.name)
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=o.half, physicsClientId=cid)
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=o.half, rgbaColor=o.rgba, physicsClientId=cid)
            b = p.createMultiBody(0, col, vis, (o.xy[0], o.xy[1], top - o.half[2]), physicsClientId=cid)
            p.changeDynamics(b, -1, lateralFriction=1.0, physicsClientId=cid)
            w.add(o.name, b)
        elif o.kind == Kind.PLACE:
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=o.half, rgbaColor=o.rgba, physicsClientId=cid)
            b = p.createMultiBody(0, -1, vis, (o.xy[0], o.xy[1], self.top(o.name) + o.half[2]),
                                  physicsClientId=cid)
            w.add(o.name, b)
        elif o.kind == Kind.ITEM:
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=o.half, physicsClientId=cid)
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=o.half, rgbaColor=o.rgba,
                                      physicsClientId=cid) if self._visuals else -1
            b = p.createMultiBody(o.mass, col, vis, (0, 0, -0.5), physicsClientId=cid)
            p.changeDynamics(b, -1, lateralFriction=1.0, spinningFriction=0.002, rollingFriction=0.0001,
                             physicsClientId=cid)
            w.add(o.name, b)
        elif o.kind in CHESTS or o.kind == Kind.SWITCH:
            if o.kind == Kind.SWITCH:
                urdf = FX.switch_urdf(o.half)
            elif o.kind == Kind.DRAWER:
                urdf = FX.drawer_urdf(FX.DrawerGeometry(o.half), o.rgba)
            else:
                urdf = FX.chest_urdf(FX.ChestGeometry(o.half, button=o.kind == Kind.APPLIANCE), o.rgba)
            lift = FX.COUNTER if o.kind in CHESTS else 0.0  # chests stand on a counter, at the arm's height
            b = p.loadURDF(FX.urdf_file(urdf), (o.xy[0], o.xy[1], self.spec.table_z + lift),
                           p.getQuaternionFromEuler((0, 0, o.yaw)), useFixedBase=True, physicsClientId=cid)
            w.add(o.name, b)
            if o.kind in CHESTS:
                self.chests[o.name] = b
                # joint friction holds the lid (or drawer) where it is left
                p.setJointMotorControl2(b, 0, p.VELOCITY_CONTROL, targetVelocity=0,
                                        force=4.0 if o.kind == Kind.DRAWER else 0.8, physicsClientId=cid)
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
                                           rgbaColors=[o.rgba] * 5, physicsClientId=cid) if self._visuals else -1
            b = p.createMultiBody(o.mass, col, vis, (0, 0, -0.5), physicsClientId=cid)
            p.changeDynamics(b, -1, lateralFriction=0.8, physicsClientId=cid)
            w.add(o.name, b)

    def _latch(self) -> None:
        """After every step: a button pushed past 60% of its travel toggles its device once. An
        appliance with a door has an interlock: with the door not shut it does not switch on (it
        does switch off)."""
        cid = self.world.cid
        for name, (b, j) in self.buttons.items():
            down = p.getJointState(b, j, physicsClientId=cid)[0] < -0.6 * FX.BUTTON_TRAVEL
            if down and not self._pressed[name]:
                interlocked = name in self.chests and self.door_state(name) != "closed"
                if self.switched[name] or not interlocked:
                    self._set_switch(name, not self.switched[name])
            self._pressed[name] = down

    def _set_switch(self, name: str, on: bool) -> None:
        self.switched[name] = on
        b, j = self.buttons[name]
        p.changeVisualShape(b, j, rgbaColor=(0.1, 0.8, 0.2, 1) if on else (0.8, 0.1, 0.1, 1),
                            physicsClientId=self.world.cid)

    def lid_angle(self, name: str) -> float:
        """The position of a chest's joint: its lid's angle (rad), or how far its drawer is out (m)."""
        return p.getJointState(self.chests[name], 0, physicsClientId=self.world.cid)[0]

    def door_state(self, name: str) -> str | None:
        """``open``, ``closed`` or neither (ajar) for a chest's lid, door or drawer."""
        q = self.lid_angle(name)
        if self.spec.objects[name].kind == Kind.DRAWER:
            travel = FX.DrawerGeometry(self.spec.objects[name].half).travel
            return "open" if q >= FX.DRAWER_OPEN * travel else "closed" if q <= FX.DRAWER_SHUT else None
        return "open" if q >= LID_OPEN else "closed" if q <= LID_SHUT else None

    def open_position(self, name: str) -> float:
        """Where a reset, and the open skill, put a chest's joint when it is open: a lid at 1.35 rad,
        well past "open" (1 rad); a drawer all the way out."""
        if self.spec.objects[name].kind == Kind.DRAWER:
            return FX.DrawerGeometry(self.spec.objects[name].half).travel
        return min(FX.LID_MAX, 1.35)

    def drawer_frame(self, name: str):
        """(position, orientation) of a drawer's sliding link (the carcass frame when shut)."""
        s = p.getLinkState(self.chests[name], 0, computeForwardKinematics=True, physicsClientId=self.world.cid)
        return s[4], s[5]

    def _make_particles(self, n: int) -> list[int]:
        """``n`` particles of liquid, sharing one collision and one visual shape."""
        if not n:
            return []
        cid = self.world.cid
        col = p.createCollisionShape(p.GEOM_SPHERE, radius=PARTICLE_RADIUS, physicsClientId=cid)
        vis = p.createVisualShape(p.GEOM_SPHERE, radius=PARTICLE_RADIUS, rgbaColor=(0.97, 0.97, 0.95, 1),
                                  physicsClientId=cid) if self._visuals else -1
        out = []
        for _ in range(n):
            b = p.createMultiBody(0.003, col, vis, (0, 0, -0.5), physicsClientId=cid)
            p.changeDynamics(b, -1, lateralFriction=0.1, rollingFriction=0.0, restitution=0.0,
                             ccdSweptSphereRadius=0.8 * PARTICLE_RADIUS, physicsClientId=cid)
            out.append(b)
        return out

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

    def describe(self, taskset: TaskSet) -> dict:
        """The generic description plus the PyBullet layout: positions, sizes, supports, reach."""
        out = super().describe(taskset)
        spec = build_spec(taskset)
        for name, o in spec.objects.items():
            entry = out["objects"].setdefault(name, {"kind": o.kind.value, "evidence": "the platform's arm"})
            if o.kind != Kind.ARM:  # an arm is the Panda, whatever the task set says
                entry["size_m"] = [round(2 * h, 3) for h in o.half]
            if o.xy is not None:
                entry["position_m"] = [round(v, 3) for v in o.xy]
            if o.support or o.stands_on:
                entry["stands_on"] = o.support or o.stands_on
            if name in spec.room:
                entry["holds"] = spec.room[name]  # things put in it, at most
        every = sorted(o.name for o in spec.of(Kind.SURFACE))  # an arm the task set does not name works on all
        out["arms"] = {a: sorted(spec.reach[a]) if a in spec.reach else every for a in spec.arms}
        return out

    def robot(self):
        """The motion-and-perception API of this scene (the policy types' way to the arms)."""
        from cabto.sim.pybullet.robot import PyBulletRobot

        if self._robot is None:
            self._robot = PyBulletRobot(self)
        return self._robot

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
        before = self._observe()
        self._wake()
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
        if self._observe() == before:
            return True
        for b, (pos, orn) in saved.items():
            p.resetBasePositionAndOrientation(b, pos, orn, physicsClientId=cid)
            p.resetBaseVelocity(b, (0, 0, 0), (0, 0, 0), physicsClientId=cid)
        self.world.step(self.settle_steps)
        return False

    def body(self, name: str) -> int:
        return self.world.bodies[name]

    def movables(self) -> list[BodySpec]:
        return [o for o in self.spec.objects.values() if o.kind in MOVABLE]

    def too_big_for_one_gripper(self, name: str) -> bool:
        return too_big_for_one_gripper(self.spec.objects[name].half)

    def facts_arms(self) -> list[str]:
        """The arms as observation names them ("" for the one arm a task set does not name)."""
        return [a if a in self.kinds else "" for a in self.arms]

    def arm_for(self, name: str | None) -> Panda:
        if not name:
            return next(iter(self.arms.values()))
        return self.arms[name]


