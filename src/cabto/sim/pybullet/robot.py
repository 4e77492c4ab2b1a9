"""The PyBullet simulator's robot, as policy types see it: :class:`cabto.plugins.robot.Robot`.

Perception reads the bodies' poses and bounding boxes; motions are the Panda's; the motion
programs (the scripted skills) are those of :mod:`grasping`, :mod:`vessels`, :mod:`lids` and
:mod:`two_arms`.
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from collections.abc import Iterator, Mapping

import pybullet as p

from cabto.plugins.interfaces import PolicyFailure, UnrealizableState
from cabto.plugins.robot import Point, Robot
from cabto.scene import FIXTURES, Kind
from cabto.sim.pybullet import fixtures as FX
from cabto.sim.pybullet import grasping, lids, two_arms, vessels
from cabto.sim.pybullet.approach import drop_point, grasp_height
from cabto.sim.pybullet.navigation import navigate
from cabto.sim.pybullet.panda import down
from cabto.sim.pybullet.scene import yaw_of

#: program -> (function, how many arms it takes, how many objects). A function is called as
#: function(sim, arm or (arm, arm), *objects, hyperparameters).
PROGRAMS = {
    "pick": (grasping.pick, 1, 2), "place": (grasping.place, 1, 2), "stack": (grasping.stack, 1, 2),
    "place_beside": (grasping.place_beside, 1, 3),
    "put_in": (grasping.put_in, 1, 2), "pour": (vessels.pour, 1, 3), "open": (lids.open_, 1, 1),
    "close": (lids.close, 1, 1), "press": (lids.press, 1, 1),
    "handover": (two_arms.handover, 2, 1), "lift_together": (two_arms.lift_together, 2, 2),
    "place_together": (two_arms.place_together, 2, 2),
}


class PyBulletRobot(Robot):
    """The Panda arms of a loaded :class:`~cabto.sim.pybullet.sim.PyBulletSimulator`."""

    def __init__(self, sim):
        self.sim = sim

    def _body(self, name: str) -> int:
        if not isinstance(name, str) or name not in self.sim.world.bodies:
            raise ValueError(f"there is no object {name!r} in the scene")
        return self.sim.world.bodies[name]

    def _pose(self, name: str):
        return p.getBasePositionAndOrientation(self._body(name), physicsClientId=self.sim.world.cid)

    def _aabb(self, name: str):
        return p.getAABB(self._body(name), physicsClientId=self.sim.world.cid)

    # -- the scene --------------------------------------------------------------------

    @property
    def taskset(self):
        return self.sim.own_ts

    @property
    def arms(self) -> tuple[str, ...]:
        return tuple(self.sim.arms)

    def objects(self) -> list[str]:
        return sorted(self.sim.spec.objects)

    def has(self, name: str) -> bool:
        return isinstance(name, str) and name in self.sim.world.bodies

    # -- perception -------------------------------------------------------------------

    def position(self, name: str) -> Point:
        return tuple(self._pose(name)[0])

    def keypoint(self, name: str, part: str = "center") -> Point:
        (x, y, z), _ = self._pose(name)
        lo, hi = self._aabb(name)
        o = self.sim.spec.objects.get(name)
        if part == "center":
            return (x, y, z)
        if part == "top":
            return (x, y, hi[2])
        if part == "bottom":
            return (x, y, lo[2])
        if part == "grasp":
            if o is None or o.kind not in (Kind.ITEM, Kind.BOX, Kind.VESSEL):
                raise ValueError(f"{name} is not something to grasp")
            return (x, y, grasp_height(self.sim, name))
        if part == "drop":
            return tuple(drop_point(self.sim, name))
        if part == "button":
            if name not in self.sim.buttons:
                raise ValueError(f"{name} has no button")
            body, joint = self.sim.buttons[name]
            top = p.getLinkState(body, joint, computeForwardKinematics=True, physicsClientId=self.sim.world.cid)[4]
            return (top[0], top[1], top[2] + FX.BUTTON_HALF[2])
        raise ValueError(f"unknown part {part!r} (center, top, bottom, grasp, drop, button)")

    def size(self, name: str) -> Point:
        lo, hi = self._aabb(name)
        return (hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2])

    def yaw(self, name: str) -> float:
        return yaw_of(self._pose(name)[1])

    def free_spot(self, surface: str, name: str) -> Point:
        self._body(surface), self._body(name)
        t = self.sim.spec.objects.get(surface)
        if t is None or t.kind not in (Kind.SURFACE, Kind.PLACE):
            raise ValueError(f"{surface} is not a surface or a place")
        xy = t.xy if t.kind == Kind.PLACE else self.sim.free_spot(surface, self.sim.spec.objects[name])
        if xy is None:
            raise PolicyFailure(f"there is no free spot on {surface}")
        return (xy[0], xy[1], self.sim.top(surface))

    def holding(self, arm: str | None = None) -> str | None:
        a = self.sim.arm_for(arm)
        return None if a.held is None else self.sim.world.name_of(a.held)

    def gripper_position(self, arm: str | None = None) -> Point:
        return tuple(self.sim.arm_for(arm).ee_pose()[0])

    def gripper_open(self, arm: str | None = None) -> bool:
        return self.sim.arm_for(arm).finger_target > 0

    def joints(self, arm: str | None = None) -> tuple[float, ...]:
        return tuple(self.sim.arm_for(arm).joints())

    def between_fingers(self, arm: str | None = None) -> str | None:
        a = self.sim.arm_for(arm)
        for o in self.sim.movables():
            if a.touching(self.sim.body(o.name), dist=0.02):
                return o.name
        return None

    def image(self) -> bytes:
        return self.sim.render()

    # -- motion -----------------------------------------------------------------------

    def go_to(self, arm: str | None, name: str) -> Iterator[int]:
        self._body(name)
        return navigate(self.sim, self.sim.arm_for(arm), name)

    def move_to(self, arm: str | None, point: Point, yaw: float = 0.0, speed: float = 2.5) -> Iterator[int]:
        return self.sim.arm_for(arm).move_to(point, down(yaw), speed)

    def move_line(self, arm: str | None, point: Point, yaw: float = 0.0) -> Iterator[int]:
        return self.sim.arm_for(arm).move_line(point, down(yaw))

    def open_gripper(self, arm: str | None = None) -> Iterator[int]:
        return self.sim.arm_for(arm).open_gripper()

    def close_gripper(self, arm: str | None, name: str) -> Iterator[int]:
        a, body = self.sim.arm_for(arm), self._body(name)

        def motion():
            try:
                yield from a.close_gripper(body)
            except PolicyFailure:
                return False
            return True
        return motion()

    def close_fingers(self, arm: str | None = None) -> Iterator[int]:
        self.sim.arm_for(arm).finger_target = 0.0
        return self.sim.world.run(24)

    def home(self, arm: str | None = None) -> Iterator[int]:
        return self.sim.arm_for(arm).home()

    def wait(self, steps: int) -> Iterator[int]:
        return self.sim.world.run(int(steps))

    # -- motion programs --------------------------------------------------------------

    @property
    def programs(self) -> Mapping[str, tuple[int, int]]:
        return {name: (n_arms, n_objects) for name, (_, n_arms, n_objects) in PROGRAMS.items()}

    def run_program(self, name: str, arms: tuple[str | None, ...], objects: tuple[str, ...],
                    hyperparameters: Mapping[str, float]) -> Iterator[int]:
        function, n_arms, _ = PROGRAMS[name]
        if n_arms == 2:
            actor = self.sim.arm_for(arms[0]), self.sim.arm_for(arms[1])
            if actor[0] is actor[1]:
                raise PolicyFailure(f"{arms[0]} and {arms[1]} are one arm; this skill needs two different arms")
        else:
            actor = self.sim.arm_for(arms[0] if arms else None)
        for arm in actor if n_arms == 2 else (actor,):
            for name in objects:
                self._require_reach(arm, name)
        return function(self.sim, actor, *objects, dict(hyperparameters))

    def _table_of(self, name: str) -> str | None:
        """The table (a surface standing on nothing) or fixture that ``name`` is, stands on or lies
        in, by position; None for what an arm holds or what stands on no table."""
        sim = self.sim
        o = sim.spec.objects.get(name)
        if o is None:
            return None
        if o.kind == Kind.SURFACE:
            while o.support and o.support in sim.spec.objects:
                o = sim.spec.objects[o.support]
            return o.name
        if o.kind in FIXTURES:
            return o.name
        body = self._body(name)
        if any(a.held == body for a in sim.arms.values()):
            return None
        (x, y, _), _ = self._pose(name)
        for t in sim.spec.of(Kind.SURFACE):
            if not t.support and abs(x - t.xy[0]) <= t.half[0] + 0.02 and abs(y - t.xy[1]) <= t.half[1] + 0.02:
                return t.name
        for f in (f for k in FIXTURES for f in sim.spec.of(k)):  # in a cabinet, an oven, a drawer
            c, s_ = math.cos(f.yaw), math.sin(f.yaw)
            lx, ly = c * (x - f.xy[0]) + s_ * (y - f.xy[1]), -s_ * (x - f.xy[0]) + c * (y - f.xy[1])
            out = FX.DrawerGeometry(f.half).travel if f.kind == Kind.DRAWER else 0.0  # a drawer pulled out
            if -f.half[0] - 0.02 <= lx <= f.half[0] + out + 0.02 and abs(ly) <= f.half[1] + 0.02:
                return f.name
        return None

    def _require_reach(self, arm, name: str) -> None:
        """With two or more arms, an arm works only at the tables the task set gives it (the surfaces
        ``On(arm, s)`` names, or the ``scene: reach`` hint; :func:`cabto.scene.arm_reach`): another
        arm's table is outside its workspace, even where the kinematics would stretch to its edge."""
        sim = self.sim
        reach = sim.spec.reach.get(arm.name)
        if len(sim.arms) < 2 or not reach:
            return
        where = self._table_of(name)
        if where is not None and where not in {self._table_of(s) for s in reach}:
            at = "" if where == name else f" in {where}," if sim.spec.objects[where].kind in FIXTURES else f" on {where},"
            raise PolicyFailure(f"{name} is{at} outside {arm.name}'s workspace ({', '.join(sorted(reach))})")

    # -- bookkeeping ------------------------------------------------------------------

    @contextmanager
    def budget(self, max_steps: int):
        self.sim.world.budget = max_steps
        try:
            yield
        finally:
            self.sim.world.budget = None

    def recover(self) -> None:
        try:
            self.sim.reset(self.sim.observe())
        except (UnrealizableState, PolicyFailure):
            pass

