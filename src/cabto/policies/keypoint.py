"""Code-generated keypoint policies: the paper's Molmo + cuRobo policy type, for PyBullet.

A policy of this type is a short Python program written against a perception
and motion API: keypoints of objects and their parts (ground truth from the
simulator, where the paper points with Molmo), the gripper's position,
IK-based moves and straight-line moves (the paper plans them with cuRobo),
the gripper, and base motion on a mobile platform. The program is the policy
(``PolicyRef.params`` holds it as ``program``), so it is journaled, exported
in ``system.json`` and replayed exactly.

Programs run only in the sandbox of :mod:`cabto.policies.sandbox`: screened,
then executed in a worker process with a wall-clock limit and a step budget;
when the worker is killed, the simulator is rebuilt from the symbolic state
it observes (:meth:`KeypointPolicyType.execute`).

Without a language model the type samples from parameterised program
templates (:data:`TEMPLATES`): the program's numbers (approach height,
lift, clearance, speed, press depth) are the template's hyperparameters.
An LM backend writes programs itself (``sample_policy``), reading
:data:`API_DOC`.
"""

from __future__ import annotations

import math
import random
import string
from typing import Any, Iterator

from cabto.core.system import PolicyRef
from cabto.plugins.interfaces import HyperParameter, PolicyFailure, PolicyType, Skill
from cabto.policies.sandbox import Limits, WorkerKilled, run_program

API_DOC = """\
Perception (positions are [x, y, z] in metres, world frame, z up):
  objects() -> list of object names in the scene
  keypoint(name, part) -> [x, y, z]; part is one of
      "center", "top" (centre of the top face), "bottom" (centre of the bottom face),
      "grasp" (where a top-down grasp of a movable object closes),
      "drop" (where to let go of something put into the container ``name``),
      "button" (the top of a device's push button)
  size(name) -> [dx, dy, dz] extents of the object's bounding box
  yaw(name) -> the object's heading (radians); grasp_yaw(name) -> the gripper yaw that
      aligns the fingers with the object's faces
  free_spot(surface, name) -> [x, y, z]: a free place for ``name`` on ``surface``, z its top
  holding() -> the name of what the gripper holds, or None
  gripper_position() -> [x, y, z] of the grasp point between the fingertips
Motion (the gripper points down; yaw turns it about the vertical):
  go_to(name)              drive the base to where ``name`` is (no-op on a fixed base)
  move_to(point, yaw=0, speed=2.5)   move the grasp point to ``point`` (inverse kinematics)
  move_line(point, yaw=0)  move the grasp point along a straight line to ``point``
  open_gripper()           open the fingers (lets go of what they hold)
  close_gripper(name)      close on ``name``; True when it is grasped, False otherwise
  close_fingers()          close the fingers without grasping (to push things)
  home()                   back to the home pose
  wait(steps)              let the physics run ``steps`` steps (240 per second)
  fail(reason)             stop: the policy cannot do its job
Variables: the skill's parameters by name (e.g. x, s), the arm's name as arm (or None),
and args (all arguments in order). Plain Python only: no imports, no attributes except
list/dict/str methods, no names starting with "_"; sin, cos, atan2, sqrt, hypot, pi,
radians, degrees, floor, ceil, abs, min, max, round, len, range, ... are available."""

def _hyper() -> dict[str, HyperParameter]:
    """The scripted skills' hyperparameters that the templates share, and the press depth."""
    from cabto.sim.pybullet.skills import HYPER

    return {**{k: HYPER[k] for k in ("approach", "lift", "clearance", "speed")},
            "depth": HyperParameter("depth", 0.012, 0.006, 0.02, "how far to push a button down (m)")}

_PICK = """\
# pick up $x from $s
if holding() is not None:
    fail("the gripper already holds " + holding())
go_to($s)
g = keypoint($x, "grasp")
yaw = grasp_yaw($x)
open_gripper()
move_to([g[0], g[1], g[2] + $approach], yaw, $speed)
move_line(g, yaw)
if not close_gripper($x):
    fail("the gripper closed without grasping " + $x)
move_line([g[0], g[1], g[2] + $lift], yaw)
home()
"""
_LET_GO = """\
hold = max(size($x))
move_to([t[0], t[1], t[2] + hold + $approach], 0.0, $speed)
gap = gripper_position()[2] - keypoint($x, "bottom")[2]
move_line([t[0], t[1], t[2] + $clearance + gap], 0.0)
open_gripper()
move_line([t[0], t[1], t[2] + $clearance + gap + $approach], 0.0)
home()
"""
_HOLDING = """\
if holding() != $x:
    fail("the gripper does not hold " + $x)
"""
TEMPLATES: dict[str, tuple[str, tuple[str, ...]]] = {
    "pick": (_PICK, ("approach", "lift", "speed")),
    "place": ("# put the held $x down on $s\n" + _HOLDING + "go_to($s)\nt = free_spot($s, $x)\n" + _LET_GO,
              ("approach", "clearance", "speed")),
    "stack": ("# put the held $x on top of $s\n" + _HOLDING + "t = keypoint($s, \"top\")\n" + _LET_GO,
              ("approach", "clearance", "speed")),
    "put_in": ("# drop the held $x into $s\n" + _HOLDING + "go_to($s)\nt = keypoint($s, \"drop\")\n" + _LET_GO,
               ("approach", "clearance", "speed")),
    "press": ("""\
# press the button of $d
go_to($d)
b = keypoint($d, "button")
turn = yaw($d) + pi / 2
close_fingers()
move_to([b[0], b[1], b[2] + $approach], turn, $speed)
move_line([b[0], b[1], b[2] + 0.01 - $depth], turn)
wait(8)
move_line([b[0], b[1], b[2] + $approach], turn)
open_gripper()
home()
""", ("approach", "depth", "speed")),
}


def program_for(skill: Skill, params: dict[str, float]) -> str:
    """The template of ``skill`` with its parameter names and the numbers of ``params`` filled in."""
    text, hyper = TEMPLATES[skill.name]
    names = {p.name.lstrip("?"): p.name.lstrip("?") for p in skill.parameters}
    defaults = _hyper()
    values = {h: repr(round(float(params.get(h, defaults[h].default)), 4)) for h in hyper}
    return string.Template(text).substitute({**names, **values})


class KeypointPolicyType(PolicyType):
    """Policies as programs against a keypoint perception and motion API, run in the sandbox."""

    requires = frozenset({"pybullet"})

    def __init__(self, wall_s: float = 5.0, memory_mb: int = 256, max_calls: int = 400):
        self.limits = Limits(wall_s=float(wall_s), cpu_s=max(1, math.ceil(float(wall_s)) + 1),
                             memory_mb=int(memory_mb), max_calls=int(max_calls))
        self._skills: tuple[object, list[Skill]] = (None, [])  # (task set, its catalogue): execute reads it every run

    def skills(self, taskset) -> list[Skill]:
        from cabto.sim.pybullet.skills import catalogue

        if self._skills[0] is not taskset:
            hyper = _hyper()
            self._skills = taskset, [
                Skill(s.name, s.parameters, s.intent + " (a keypoint program)",
                      tuple(hyper[h] for h in TEMPLATES[s.name][1]), s.capabilities | {"program"})
                for s in catalogue(taskset) if s.name in TEMPLATES]
        return self._skills[1]

    def sample(self, skill: Skill, rng: random.Random, feedback=()) -> PolicyRef:
        if skill.name not in TEMPLATES:
            raise PolicyFailure(f"no program template for skill {skill.name!r}")
        params = dict(skill.defaults())
        if feedback:  # further from the template's defaults with every failed attempt
            spread = min(1.0, len(feedback) / 4)
            for h in skill.hyperparameters:
                x = rng.gauss(h.default, spread * (h.high - h.low) / 2)
                params[h.name] = round(min(h.high, max(h.low, x)), 4)
        return PolicyRef("keypoint", skill.name, (("program", program_for(skill, params)),))

    def execute(self, sim, policy: PolicyRef, args: tuple[str, ...], max_steps: int) -> Iterator[int]:
        from cabto.sim.pybullet.sim import PyBulletSimulator

        if not isinstance(sim, PyBulletSimulator):
            raise PolicyFailure("keypoint programs run only in the PyBullet simulator")
        source = dict(policy.params).get("program")
        if not source:
            raise PolicyFailure("the policy has no program")
        skill = next((s for s in self.skills(sim.ts) if s.name == policy.skill), None)
        names = [p.name.lstrip("?") for p in skill.parameters] if skill else []
        arm_name = args[0] if args and args[0] in sim.arms else None
        variables: dict[str, Any] = {"args": list(args), "arm": arm_name}
        if len(names) == len(args):
            variables.update(zip(names, args))
        for a in args:
            if a not in sim.world.bodies:
                raise PolicyFailure(f"there is no object {a!r} in the scene")
        api = KeypointAPI(sim, sim.arm_for(arm_name))
        sim.world.budget = max_steps
        try:
            yield from run_program(source, api.functions(), variables, self.limits, max_steps)
        except WorkerKilled:
            _rebuild(sim)
            raise
        finally:
            sim.world.budget = None


def _rebuild(sim) -> None:
    """After a killed worker: put the world back in the symbolic state it is observed in, settled."""
    from cabto.plugins.interfaces import UnrealizableState

    try:
        sim.reset(sim.observe())
    except (UnrealizableState, PolicyFailure):
        pass


def _point(v, what: str = "point") -> tuple[float, float, float]:
    if not isinstance(v, (list, tuple)) or len(v) != 3 or not all(isinstance(c, (int, float)) for c in v):
        raise ValueError(f"a {what} is a list of three numbers [x, y, z], got {v!r}")
    if not all(math.isfinite(c) and abs(c) < 10 for c in v):
        raise ValueError(f"{what} {v!r} is outside the workspace")
    return (float(v[0]), float(v[1]), float(v[2]))


def _number(v, what: str, low: float, high: float) -> float:
    if not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ValueError(f"{what} must be a number, got {v!r}")
    if not low <= v <= high:
        raise ValueError(f"{what} must be between {low} and {high}, got {v!r}")
    return float(v)


class KeypointAPI:
    """The functions a program may call, executed in the simulator (see :data:`API_DOC`)."""

    def __init__(self, sim, arm):
        self.sim, self.arm = sim, arm

    def functions(self) -> dict[str, Any]:
        return {n: getattr(self, n) for n in (
            "objects", "keypoint", "size", "yaw", "grasp_yaw", "free_spot", "holding", "gripper_position",
            "go_to", "move_to", "move_line", "open_gripper", "close_gripper", "close_fingers", "home", "wait",
            "fail")}

    def _name(self, name) -> str:
        if not isinstance(name, str) or name not in self.sim.world.bodies:
            raise ValueError(f"there is no object {name!r} in the scene")
        return name

    def _pose(self, name):
        import pybullet as p

        return p.getBasePositionAndOrientation(self.sim.body(name), physicsClientId=self.sim.world.cid)

    def _aabb(self, name):
        import pybullet as p

        return p.getAABB(self.sim.body(name), physicsClientId=self.sim.world.cid)

    # perception
    def objects(self) -> list[str]:
        return sorted(self.sim.spec.objects)

    def keypoint(self, name, part="center") -> list[float]:
        import pybullet as p

        from cabto.sim.pybullet import fixtures as FX
        from cabto.sim.pybullet.scene import Kind
        from cabto.sim.pybullet.skills import drop_point, grasp_height

        name = self._name(name)
        (x, y, z), _ = self._pose(name)
        lo, hi = self._aabb(name)
        o = self.sim.spec.objects.get(name)
        if part == "center":
            return [x, y, z]
        if part == "top":
            return [x, y, hi[2]]
        if part == "bottom":
            return [x, y, lo[2]]
        if part == "grasp":
            if o is None or o.kind not in (Kind.ITEM, Kind.BOX, Kind.VESSEL):
                raise ValueError(f"{name} is not something to grasp")
            return [x, y, grasp_height(self.sim, name)]
        if part == "drop":
            return list(drop_point(self.sim, name))
        if part == "button":
            if name not in self.sim.buttons:
                raise ValueError(f"{name} has no button")
            body, joint = self.sim.buttons[name]
            top = p.getLinkState(body, joint, computeForwardKinematics=True, physicsClientId=self.sim.world.cid)[4]
            return [top[0], top[1], top[2] + FX.BUTTON_HALF[2]]
        raise ValueError(f"unknown part {part!r} (center, top, bottom, grasp, drop, button)")

    def size(self, name) -> list[float]:
        lo, hi = self._aabb(self._name(name))
        return [hi[i] - lo[i] for i in range(3)]

    def yaw(self, name) -> float:
        from cabto.sim.pybullet.scene import yaw_of

        return yaw_of(self._pose(self._name(name))[1])

    def grasp_yaw(self, name) -> float:
        y = self.yaw(name)
        return (y + math.pi / 4) % (math.pi / 2) - math.pi / 4

    def free_spot(self, surface, name) -> list[float]:
        from cabto.sim.pybullet.scene import Kind

        surface, name = self._name(surface), self._name(name)
        t = self.sim.spec.objects.get(surface)
        if t is None or t.kind not in (Kind.SURFACE, Kind.PLACE):
            raise ValueError(f"{surface} is not a surface or a place")
        xy = t.xy if t.kind == Kind.PLACE else self.sim.free_spot(surface, self.sim.spec.objects[name])
        if xy is None:
            raise PolicyFailure(f"there is no free spot on {surface}")
        return [xy[0], xy[1], self.sim._top(surface)]

    def holding(self):
        return None if self.arm.held is None else self.sim.world.name_of(self.arm.held)

    def gripper_position(self) -> list[float]:
        return list(self.arm.ee_pose()[0])

    # motion
    def go_to(self, name):
        from cabto.sim.pybullet.skills import navigate

        return navigate(self.sim, self.arm, self._name(name))

    def move_to(self, point, yaw=0.0, speed=2.5):
        from cabto.sim.pybullet.robot import down

        return self.arm.move_to(_point(point), down(_number(yaw, "yaw", -10, 10)), _number(speed, "speed", 0.2, 4.0))

    def move_line(self, point, yaw=0.0):
        from cabto.sim.pybullet.robot import down

        return self.arm.move_line(_point(point), down(_number(yaw, "yaw", -10, 10)))

    def open_gripper(self):
        return self.arm.open_gripper()

    def close_gripper(self, name):
        body = self.sim.body(self._name(name))

        def motion():
            try:
                yield from self.arm.close_gripper(body)
            except PolicyFailure:
                return False
            return True
        return motion()

    def close_fingers(self):
        self.arm.finger_target = 0.0
        return self.sim.world.run(24)

    def home(self):
        return self.arm.home()

    def wait(self, steps):
        return self.sim.world.run(int(_number(steps, "steps", 0, 2400)))

    def fail(self, reason="the program gave up"):
        raise PolicyFailure(str(reason)[:200])
