"""The Franka Panda in PyBullet: iterated IK, joint-space motions, a coupled gripper
and contact-gated grasping.

Measured techniques (see the project's NOTES): the fingers are coupled by a gear
constraint so a grasped object does not slip; an object is attached (a fixed
constraint) only once both finger pads touch it; IK from the current state can
be centimetres off, so it is iterated with the joints reset to each solution
and clipped to the joint limits; descents follow Cartesian waypoints.

Every motion is a generator that steps the world and yields the number of
steps each chunk took, so a BT runtime can tick between chunks.
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from collections.abc import Iterator

import pybullet as p

from cabto.plugins.interfaces import PolicyFailure

ARM_JOINTS = tuple(range(7))
FINGERS = (9, 10)
EE_LINK = 11  # panda_grasptarget, between the finger pads
HOME = (0.0, -0.5, 0.0, -2.3, 0.0, 1.8, 0.785)
DOWN = p.getQuaternionFromEuler((math.pi, 0.0, 0.0))
FINGER_OPEN = 0.04
CHUNK = 8  # steps per yield


def side(yaw: float = 0.0, tilt: float = 0.0) -> tuple[float, float, float, float]:
    """A gripper orientation pointing horizontally along ``yaw`` (fingers closing sideways),
    rolled by ``tilt`` about that pointing axis (what pouring does)."""
    q = p.multiplyTransforms((0, 0, 0), p.getQuaternionFromEuler((0.0, 0.0, yaw)),
                             (0, 0, 0), p.getQuaternionFromEuler((0.0, math.pi / 2, 0.0)))[1]
    if tilt:
        axis = (math.cos(yaw), math.sin(yaw), 0.0)
        roll = p.getQuaternionFromAxisAngle(axis, tilt)
        q = p.multiplyTransforms((0, 0, 0), roll, (0, 0, 0), q)[1]
    return q


def down(yaw: float = 0.0) -> tuple[float, float, float, float]:
    """A gripper orientation pointing down, rotated by ``yaw`` about the vertical."""
    return p.getQuaternionFromEuler((math.pi, 0.0, yaw))


class Panda:
    """One Panda arm, its gripper, and what it holds."""

    def __init__(self, world, name: str, base: tuple[float, float, float], yaw: float = 0.0,
                 meshes: bool = True):
        self.world = world
        self.name = name
        self.cid = world.cid
        self.base = base
        self.yaw = yaw
        self.body = p.loadURDF("franka_panda/panda.urdf", base, p.getQuaternionFromEuler((0, 0, yaw)),
                               useFixedBase=True, physicsClientId=self.cid,
                               flags=p.URDF_ENABLE_CACHED_GRAPHICS_SHAPES if meshes else p.URDF_IGNORE_VISUAL_SHAPES)
        info = [p.getJointInfo(self.body, j, physicsClientId=self.cid) for j in ARM_JOINTS]
        self.lower = [i[8] for i in info]
        self.upper = [i[9] for i in info]
        self.ranges = [u - lo for lo, u in zip(self.lower, self.upper)]
        gear = p.createConstraint(self.body, FINGERS[0], self.body, FINGERS[1], p.JOINT_GEAR, (1, 0, 0),
                                  (0, 0, 0), (0, 0, 0), physicsClientId=self.cid)
        p.changeConstraint(gear, gearRatio=-1, erp=0.1, maxForce=50, physicsClientId=self.cid)
        for link in FINGERS:
            p.changeDynamics(self.body, link, lateralFriction=1.5, spinningFriction=0.01,
                             physicsClientId=self.cid)
        self._ik_memo: dict = {}
        self.held: int | None = None  # body id of the attached object
        self._held_link = -1
        self._off: set[tuple[int, int]] = set()  # (body, link) pairs whose finger contacts are off
        self._grasp: int | None = None  # its fixed constraint
        self.q_target = list(HOME)
        self.finger_target = FINGER_OPEN
        self.set_joints(HOME, FINGER_OPEN)

    # -- the (mobile) base ---------------------------------------------------------

    def set_base(self, x: float, y: float, yaw: float) -> None:
        """Put the base at ``(x, y)`` facing ``yaw`` (kinematic: the base is driven, not pushed)."""
        self.base = (x, y, self.base[2])
        self.yaw = yaw
        p.resetBasePositionAndOrientation(self.body, self.base, p.getQuaternionFromEuler((0, 0, yaw)),
                                          physicsClientId=self.cid)

    def drive_to(self, x: float, y: float, yaw: float, speed: float = 0.8, turn: float = 2.0) -> Iterator[int]:
        """Drive the base to a pose: turn towards the goal, go straight, turn to ``yaw``. A held
        object follows through its grasp constraint."""
        def turn_to(goal: float) -> Iterator[int]:
            d = (goal - self.yaw + math.pi) % (2 * math.pi) - math.pi
            n = max(1, int(abs(d) / turn * self.world.hz))
            start = self.yaw
            for k in range(1, n + 1):
                self.set_base(self.base[0], self.base[1], start + d * k / n)
                if k % CHUNK == 0 or k == n:
                    yield from self.world.run(1)
                else:
                    self.world.step(1)

        dist = math.hypot(x - self.base[0], y - self.base[1])
        if dist > 1e-3:
            yield from turn_to(math.atan2(y - self.base[1], x - self.base[0]))
            sx, sy = self.base[0], self.base[1]
            n = max(1, int(dist / speed * self.world.hz))
            for k in range(1, n + 1):
                f = k / n
                f = f * f * (3 - 2 * f)
                self.set_base(sx + (x - sx) * f, sy + (y - sy) * f, self.yaw)
                if k % CHUNK == 0 or k == n:
                    yield from self.world.run(1)
                else:
                    self.world.step(1)
        yield from turn_to(yaw)
        yield from self.world.run(CHUNK)

    # -- state --------------------------------------------------------------------

    def joints(self) -> list[float]:
        return [s[0] for s in p.getJointStates(self.body, ARM_JOINTS, physicsClientId=self.cid)]

    def set_joints(self, q, fingers: float | None = None) -> None:
        """Teleport the arm (used by reset, never by a skill)."""
        for j, v in zip(ARM_JOINTS, q):
            p.resetJointState(self.body, j, v, 0.0, physicsClientId=self.cid)
        if fingers is not None:
            for j in FINGERS:
                p.resetJointState(self.body, j, fingers, 0.0, physicsClientId=self.cid)
            self.finger_target = fingers
        self.q_target = list(q)
        self.hold_targets()

    def put(self, q) -> None:
        """Put the arm's joints at ``q`` without stepping physics or moving the motor targets
        (planning tries configurations out this way, inside :meth:`trial`)."""
        for j, v in zip(ARM_JOINTS, q):
            p.resetJointState(self.body, j, v, physicsClientId=self.cid)

    @contextmanager
    def trial(self, q=None):
        """Try things out in another configuration: the joints are put at ``q`` (or left where they
        are) and restored afterwards, without stepping physics (for planning)."""
        saved = self.joints()
        try:
            if q is not None:
                self.put(q)
            yield
        finally:
            self.put(saved)

    def hold_targets(self) -> None:
        """Send the current joint and finger targets to the motors (called every step)."""
        p.setJointMotorControlArray(self.body, ARM_JOINTS, p.POSITION_CONTROL, targetPositions=self.q_target,
                                    forces=[240.0] * 7, positionGains=[0.3] * 7, physicsClientId=self.cid)
        p.setJointMotorControlArray(self.body, FINGERS, p.POSITION_CONTROL,
                                    targetPositions=[self.finger_target] * 2, forces=[40.0, 40.0],
                                    physicsClientId=self.cid)

    def ee_pose(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        s = p.getLinkState(self.body, EE_LINK, computeForwardKinematics=True, physicsClientId=self.cid)
        return s[4], s[5]

    def finger_width(self) -> float:
        return sum(s[0] for s in p.getJointStates(self.body, FINGERS, physicsClientId=self.cid))

    # -- kinematics -----------------------------------------------------------------

    def ik(self, pos, orn=DOWN, iterations: int = 6, tol: float = 1e-3, near: bool = False) -> list[float]:
        """Joint angles that put the grasp target at ``pos`` with ``orn``.

        Iterated from the current configuration, which is restored afterwards.
        The null space is first pulled towards the home pose (tidy elbow-up
        solutions); orientations far from it (side grasps, pouring) need the
        rest pose to follow the iterate, and sometimes a restart from another
        configuration (deterministic). Raises PolicyFailure when the pose is out
        of reach.
        """
        # Remembered for the life of this arm (one scene, one unit of work): a unit asks the same IK
        # again and again (each start of a check holds a thing at the same pose; a carry tries the
        # same poses). Kept per scene, as the IK itself is, so a unit's result depends on the unit
        # alone (a memo shared by a process's units made results depend on the units before).
        key = (self.base, self.yaw,
               tuple(s[0] for s in p.getJointStates(self.body, _ALL_JOINTS, physicsClientId=self.cid)),
               tuple(pos), tuple(orn), iterations, tol, near, self.held is None)
        hit = self._ik_memo.get(key)
        if hit is None:
            try:
                hit = tuple(self._ik(pos, orn, iterations, tol, near))
            except PolicyFailure as e:
                hit = e.reason
            if len(self._ik_memo) >= 20_000:  # a long deployment on one scene: start afresh
                self._ik_memo.clear()
            self._ik_memo[key] = hit
        else:
            self.put(self.joints())  # as a computed IK ends: the joints put back, their velocities zero
        if isinstance(hit, str):
            raise PolicyFailure(hit)
        return list(hit)

    def _ik(self, pos, orn, iterations: int, tol: float, near: bool) -> list[float]:
        import random

        saved = self.joints()
        q = saved
        err = float("inf")
        rng = random.Random(0)  # restarts are deterministic
        # A parallel gripper is symmetric: turned half a turn about its axis it grasps the same way,
        # and that turn can keep the wrist inside its joint limits.
        # (Not while holding something: the flip would turn it upside down.)
        flips = [orn]
        if self.held is None:
            flips.append(p.multiplyTransforms((0, 0, 0), orn, (0, 0, 0), p.getQuaternionFromEuler((0, 0, math.pi)))[1])
        # ``near``: a waypoint of a path, solved next to the current configuration first, so that
        # the arm does not swing through another configuration with the same hand pose.
        phases = ((False, 2 * iterations), (True, iterations)) if near else ((True, iterations),
                                                                              (False, 2 * iterations))
        starts = [(saved, rest_home, n, o) for o in flips for rest_home, n in phases]
        starts += [([rng.uniform(lo, hi) for lo, hi in zip(self.lower, self.upper)], False, 2 * iterations, o)
                   for _ in range(3) for o in flips]
        best: tuple[float, list[float]] | None = None
        try:
            for start, rest_home, n, target in starts:
                q = list(start)
                self.put(q)
                for _ in range(n):
                    sol = p.calculateInverseKinematics(
                        self.body, EE_LINK, pos, target, lowerLimits=self.lower, upperLimits=self.upper,
                        jointRanges=self.ranges, restPoses=list(HOME) if rest_home else q,
                        maxNumIterations=100, residualThreshold=1e-5, physicsClientId=self.cid)
                    q = [min(max(v, lo), hi) for v, lo, hi in zip(sol[:7], self.lower, self.upper)]
                    self.put(q)
                    err = math.dist(self.ee_pose()[0], pos)
                    if err < tol:
                        break
                if best is None or err < best[0]:
                    best = (err, q)
                if err < 4 * tol:  # good enough: keep the earliest (nearest) kind of solution
                    break
        finally:
            self.put(saved)
        err, q = best if best is not None else (float("inf"), saved)
        if err > 0.01:
            raise PolicyFailure(f"{self.name}: pose {tuple(round(c, 3) for c in pos)} is out of reach "
                                f"(IK error {err * 100:.1f} cm)")
        return q

    # -- motions (generators) -----------------------------------------------------------

    def move_joints(self, q, speed: float = 1.5, settle: int = CHUNK) -> Iterator[int]:
        """Interpolate to joint angles ``q`` at about ``speed`` rad/s, then settle."""
        yield from self.move_path([q], speed, settle)

    def move_path(self, path, speed: float = 1.5, settle: int = CHUNK) -> Iterator[int]:
        """Follow joint-space waypoints without stopping, smoothed at the ends, then settle."""
        yield from move_together([(self, path)], speed, settle)

    def move_to(self, pos, orn=DOWN, speed: float = 1.5) -> Iterator[int]:
        yield from self.move_joints(self.ik(pos, orn), speed)

    def move_line(self, pos, orn=DOWN, step: float = 0.03, speed: float = 1.2) -> Iterator[int]:
        """A Cartesian straight line to ``pos`` through IK waypoints ``step`` apart."""
        yield from self.move_path(line_path(self, pos, orn, step), speed)

    def home(self) -> Iterator[int]:
        yield from self.move_joints(HOME)

    def open_gripper(self) -> Iterator[int]:
        """Let go and open. Finger contacts come back only once the fingers are open: a grasp
        squeezes the pads slightly into the object, and re-enabling contacts there would kick it."""
        body, link = self.held, self._held_link
        self.release(restore_contacts=False)
        self.finger_target = FINGER_OPEN
        yield from self.world.run(2 * CHUNK)
        if body is not None:
            self._contacts(body, link, True)

    def close_gripper(self, body: int, max_steps: int = 120) -> Iterator[int]:
        """Close on ``body``; attach it once both finger pads touch it. PolicyFailure if they never do."""
        self.finger_target = 0.0
        taken = 0
        while taken < max_steps:
            yield from self.world.run(4)
            taken += 4
            if self.touching(body):
                # squeeze a little more, then attach at the current relative pose
                yield from self.world.run(CHUNK)
                self.attach(body)
                return
        raise PolicyFailure(f"{self.name}: the gripper closed without grasping {self.world.name_of(body)}")

    # -- grasping --------------------------------------------------------------------------

    def touching(self, body: int, dist: float = 0.002, link: int | None = None) -> bool:
        """Both finger pads within ``dist`` of ``body`` (of its ``link``, if given)."""
        extra = {} if link is None else {"linkIndexB": link}
        return all(p.getClosestPoints(self.body, body, dist, linkIndexA=f, physicsClientId=self.cid, **extra)
                   for f in FINGERS)

    def attach(self, body: int) -> None:
        hand_pos, hand_orn = self.ee_pose()
        obj_pos, obj_orn = p.getBasePositionAndOrientation(body, physicsClientId=self.cid)
        inv_pos, inv_orn = p.invertTransform(hand_pos, hand_orn)
        rel_pos, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, obj_pos, obj_orn)
        self._grasp = p.createConstraint(self.body, EE_LINK, body, -1, p.JOINT_FIXED, (0, 0, 0), rel_pos,
                                         (0, 0, 0), rel_orn, physicsClientId=self.cid)
        p.changeConstraint(self._grasp, maxForce=400, physicsClientId=self.cid)
        # The constraint carries the object now; finger-object contacts would only cost solver time.
        self._contacts(body, -1, False)
        self.held = body

    def attach_point(self, body: int, link: int) -> None:
        """Hold ``body``'s ``link`` by a point (a bar the hand may turn about)."""
        hand_pos, _ = self.ee_pose()
        state = p.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=self.cid)
        inv_p, inv_o = p.invertTransform(state[0], state[1])  # constraint frames are in the COM frame
        local, _ = p.multiplyTransforms(inv_p, inv_o, hand_pos, (0, 0, 0, 1))
        self._grasp = p.createConstraint(self.body, EE_LINK, body, link, p.JOINT_POINT2POINT, (0, 0, 0), (0, 0, 0),
                                         local, physicsClientId=self.cid)
        p.changeConstraint(self._grasp, maxForce=300, physicsClientId=self.cid)
        self.held = body
        self._held_link = link

    def attach_link(self, body: int, link: int) -> None:
        """Hold ``body``'s ``link`` (a handle) rigidly at the current relative pose."""
        hand_pos, hand_orn = self.ee_pose()
        state = p.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=self.cid)
        inv_p, inv_o = p.invertTransform(hand_pos, hand_orn)
        rel_pos, rel_orn = p.multiplyTransforms(inv_p, inv_o, state[0], state[1])  # the link's COM frame
        self._grasp = p.createConstraint(self.body, EE_LINK, body, link, p.JOINT_FIXED, (0, 0, 0), rel_pos,
                                         (0, 0, 0), rel_orn, physicsClientId=self.cid)
        p.changeConstraint(self._grasp, maxForce=300, physicsClientId=self.cid)
        self._contacts(body, link, False)
        self.held = body
        self._held_link = link

    def attach_at(self, body: int, rel_pos=(0.0, 0.0, 0.0), rel_orn=(0, 0, 0, 1)) -> None:
        """Put ``body`` in the closed gripper at a relative pose (reset only)."""
        hand_pos, hand_orn = self.ee_pose()
        pos, orn = p.multiplyTransforms(hand_pos, hand_orn, rel_pos, rel_orn)
        p.resetBasePositionAndOrientation(body, pos, orn, physicsClientId=self.cid)
        self.attach(body)

    def _contacts(self, body: int, link: int, on: bool) -> None:
        for f in (8,) + FINGERS:
            p.setCollisionFilterPair(self.body, body, f, link, int(on), physicsClientId=self.cid)
        # Collision filters are not part of PyBullet's saved state: remember what is off, so that a
        # reset can turn it back on (a policy stopped between letting go and the fingers opening
        # used to leave them passing through that object in every later unit of the worker).
        if on:
            self._off.discard((body, link))
        else:
            self._off.add((body, link))

    def restore_contacts(self) -> None:
        """Finger and hand contacts back on for everything a grasp turned them off for."""
        for body, link in sorted(self._off):
            for f in (8,) + FINGERS:
                p.setCollisionFilterPair(self.body, body, f, link, 1, physicsClientId=self.cid)
        self._off.clear()

    def release(self, restore_contacts: bool = True) -> None:
        if self._grasp is not None:
            p.removeConstraint(self._grasp, physicsClientId=self.cid)
            if restore_contacts:
                self._contacts(self.held, self._held_link, True)
        self._grasp = None
        self.held = None
        self._held_link = -1


#: Every joint of the Panda URDF (the IK's state): the arm's seven, the fixed ones, the fingers.
_ALL_JOINTS = tuple(range(12))


def line_path(arm: Panda, pos, orn, step: float = 0.03) -> list[list[float]]:
    """IK waypoints of a Cartesian line from ``arm``'s grasp target to ``pos`` (joints restored)."""
    here, here_orn = arm.ee_pose()
    turn = p.getAxisAngleFromQuaternion(p.getDifferenceQuaternion(here_orn, orn))[1]
    turn = min(abs(turn), 2 * math.pi - abs(turn))
    # waypoints every ``step`` metres and every 0.15 rad of turn: the orientation is interpolated
    # too, so a carried cup is never swung through a tilted pose between waypoints
    n = max(1, int(math.ceil(math.dist(here, pos) / step)), int(math.ceil(turn / 0.15)))
    saved = arm.joints()
    path = []
    with arm.trial():
        for k in range(1, n + 1):
            q = arm.ik(tuple(h + (t - h) * k / n for h, t in zip(here, pos)),
                       p.getQuaternionSlerp(here_orn, orn, k / n), near=True)
            prev = path[-1] if path else saved
            if arm.held is not None and max(abs(a - b) for a, b in zip(q, prev)) > 1.2:
                # the only solution is another arm configuration: moving there in joint space
                # would sweep what the hand holds far off the line (and tip it)
                raise PolicyFailure(f"{arm.name}: no continuous path along the line to "
                                    f"{tuple(round(c, 3) for c in pos)} (a joint limit is in the way)")
            path.append(q)
            arm.put(q)
    return path


def line_paths(arm: Panda, targets) -> list[list[list[float]]]:
    """Joint paths of consecutive Cartesian lines through ``targets`` (position, orientation), each
    starting where the previous one ends; PolicyFailure if any of them has no continuous path."""
    paths = []
    with arm.trial():
        for pos, orn in targets:
            paths.append(line_path(arm, pos, orn))
            arm.put(paths[-1][-1])
    return paths


def move_together(moves: list[tuple[Panda, list[list[float]]]], speed: float = 1.2,
                  settle: int = CHUNK) -> Iterator[int]:
    """Move several arms along their joint paths in lockstep (same start, same end), e.g. carrying
    one object together; each arm's path is resampled to the common number of steps."""
    world = moves[0][0].world
    plans = []
    n = 4
    for arm, path in moves:
        pts = [list(arm.q_target)] + [list(q) for q in path]
        lens = [max(abs(a - b) for a, b in zip(u, v)) for u, v in zip(pts, pts[1:])]
        plans.append((arm, pts, lens, sum(lens)))
        n = max(n, int(math.ceil(sum(lens) / speed * world.hz)))
    for k in range(1, n + 1):
        f = k / n
        f = f * f * (3 - 2 * f)
        for arm, pts, lens, total in plans:
            d = f * total
            i = 0
            while i < len(lens) - 1 and d > lens[i]:
                d -= lens[i]
                i += 1
            t = d / lens[i] if lens[i] > 0 else 1.0
            arm.q_target = [a + (b - a) * t for a, b in zip(pts[i], pts[i + 1])]
        if k % CHUNK == 0 or k == n:
            yield from world.run(1)
        else:
            world.step(1)
    if settle:
        yield from world.run(settle)
