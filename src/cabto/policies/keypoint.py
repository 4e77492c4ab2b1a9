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
from dataclasses import replace
from typing import Any
from collections.abc import Iterator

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
    from cabto.policies.scripted import HYPER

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

    requires = frozenset({"robot"})

    def __init__(self, wall_s: float = 5.0, memory_mb: int = 256, max_calls: int = 400):
        self.limits = Limits(wall_s=float(wall_s), cpu_s=max(1, math.ceil(float(wall_s)) + 1),
                             memory_mb=int(memory_mb), max_calls=int(max_calls))
        self._skills: tuple[object, list[Skill]] = (None, [])  # (task set, its catalogue): execute reads it every run

    def skills(self, taskset) -> list[Skill]:
        from cabto.policies.scripted import catalogue

        if self._skills[0] is not taskset:
            hyper = _hyper()
            self._skills = taskset, [
                replace(s, intent=s.intent + " (a keypoint program)",  # objects, reach and needs as scripted
                        hyperparameters=tuple(hyper[h] for h in TEMPLATES[s.name][1]),
                        capabilities=s.capabilities | {"program"})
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
        robot = sim.robot()
        if robot is None:
            raise PolicyFailure("keypoint programs need a simulator that offers the robot API")
        source = dict(policy.params).get("program")
        if not source:
            raise PolicyFailure("the policy has no program")
        skill = next((s for s in self.skills(robot.taskset) if s.name == policy.skill), None)
        names = [p.name.lstrip("?") for p in skill.parameters] if skill else []
        arm_name = args[0] if args and args[0] in robot.arms else None
        variables: dict[str, Any] = {"args": list(args), "arm": arm_name}
        if len(names) == len(args):
            variables.update(zip(names, args))
        for a in args:
            if not robot.has(a):
                raise PolicyFailure(f"there is no object {a!r} in the scene")
        api = KeypointAPI(robot, arm_name)
        with robot.budget(max_steps):
            try:
                yield from run_program(source, api.functions(), variables, self.limits, max_steps)
            except WorkerKilled:
                robot.recover()  # the world as it is observed, settled
                raise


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
    """The functions a program may call (see :data:`API_DOC`): the robot API, for one arm, with
    every argument checked (a program's mistake is a ValueError it can see)."""

    def __init__(self, robot, arm: str | None):
        self.robot, self.arm = robot, arm

    def functions(self) -> dict[str, Any]:
        return {n: getattr(self, n) for n in (
            "objects", "keypoint", "size", "yaw", "grasp_yaw", "free_spot", "holding", "gripper_position",
            "go_to", "move_to", "move_line", "open_gripper", "close_gripper", "close_fingers", "home", "wait",
            "fail")}

    # perception
    def objects(self) -> list[str]:
        return self.robot.objects()

    def keypoint(self, name, part="center") -> list[float]:
        return list(self.robot.keypoint(name, part))

    def size(self, name) -> list[float]:
        return list(self.robot.size(name))

    def yaw(self, name) -> float:
        return self.robot.yaw(name)

    def grasp_yaw(self, name) -> float:
        y = self.yaw(name)
        return (y + math.pi / 4) % (math.pi / 2) - math.pi / 4

    def free_spot(self, surface, name) -> list[float]:
        return list(self.robot.free_spot(surface, name))

    def holding(self):
        return self.robot.holding(self.arm)

    def gripper_position(self) -> list[float]:
        return list(self.robot.gripper_position(self.arm))

    # motion
    def go_to(self, name):
        return self.robot.go_to(self.arm, name)

    def move_to(self, point, yaw=0.0, speed=2.5):
        return self.robot.move_to(self.arm, _point(point), _number(yaw, "yaw", -10, 10), _number(speed, "speed", 0.2, 4.0))

    def move_line(self, point, yaw=0.0):
        return self.robot.move_line(self.arm, _point(point), _number(yaw, "yaw", -10, 10))

    def open_gripper(self):
        return self.robot.open_gripper(self.arm)

    def close_gripper(self, name):
        return self.robot.close_gripper(self.arm, name)

    def close_fingers(self):
        return self.robot.close_fingers(self.arm)

    def home(self):
        return self.robot.home(self.arm)

    def wait(self, steps):
        return self.robot.wait(int(_number(steps, "steps", 0, 2400)))

    def fail(self, reason="the program gave up"):
        raise PolicyFailure(str(reason)[:200])
