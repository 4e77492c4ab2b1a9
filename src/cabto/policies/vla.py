"""The end-to-end (VLA) policy type: an observation with an image in, a chunk of actions out.

cabto bundles no weights. A model comes from a plugin: an installed
distribution that declares an entry point in the group ``cabto.vla_models``
(its name is what ``--policy-option model=NAME`` selects), or a
``module:attribute`` path given as the ``model`` option. Either must name a
factory that returns a :class:`VLAModel`. Without one, every execution fails
with an execution context that says so, and the grounding loop treats it like
any other inconsistent policy.

The loop drives it like any policy type: ``sample`` gives a policy (the model
name and its sampling temperature), ``execute`` runs the closed loop
observe → ``act`` → apply the chunk, yielding simulation steps per action so a
BT runtime can tick (and pre-empt) between them.
"""

from __future__ import annotations

import importlib
import math
import random
from abc import ABC, abstractmethod
from dataclasses import dataclass, field, replace
from collections.abc import Iterator

from cabto.core.system import PolicyRef
from cabto.errors import CabtoError
from cabto.plugins.interfaces import HyperParameter, PolicyFailure, PolicyType, Skill

MODEL_GROUP = "cabto.vla_models"


@dataclass(frozen=True)
class VLAObservation:
    """What a VLA model sees at one step."""

    instruction: str  # the skill's intent with its arguments, e.g. "pick up a from table with the gripper"
    image: bytes  # PNG from the scene's fixed camera
    ee_position: tuple[float, float, float]
    gripper_open: bool
    holding: str | None
    joints: tuple[float, ...]
    #: ground-truth object positions (a model may ignore them and use the image only)
    objects: dict[str, tuple[float, float, float]] = field(default_factory=dict)
    step: int = 0


@dataclass(frozen=True)
class VLAAction:
    """One end-effector action: a displacement of the grasp point (m), a yaw, and the gripper."""

    dx: float = 0.0
    dy: float = 0.0
    dz: float = 0.0
    yaw: float = 0.0
    close: bool = False


@dataclass(frozen=True)
class ActionChunk:
    actions: tuple[VLAAction, ...] = ()
    done: bool = False  # the model thinks the instruction is carried out


#: The names these classes had before (a VLA plugin may import them): the same classes.
Observation = VLAObservation
Action = VLAAction


class VLAModel(ABC):
    """What a plugin that brings weights implements."""

    @abstractmethod
    def act(self, observation: VLAObservation) -> ActionChunk:
        """The next actions for ``observation``."""

    def reset(self, instruction: str, seed: int) -> None:  # noqa: B027 (optional: for models with memory)
        """Called before each execution (a model with memory clears it here)."""


class NoModelInstalled(CabtoError):
    pass


def load_model(name: str | None, options: dict | None = None) -> VLAModel:
    """The VLA model called ``name`` (an entry point of :data:`MODEL_GROUP` or ``module:attribute``)."""
    from importlib.metadata import entry_points

    found = {ep.name: ep for ep in entry_points(group=MODEL_GROUP)}
    if not name:
        if len(found) == 1:
            name = next(iter(found))
        else:
            raise NoModelInstalled(
                "no VLA model is installed: cabto bundles no weights. Install a plugin that declares an "
                f"entry point in the group {MODEL_GROUP!r}, or pass --policy-option model=module:factory"
                + (f" (installed: {', '.join(sorted(found))}; choose one)" if found else ""))
    if name in found:
        factory = found[name].load()
    elif ":" in name:
        mod, _, attr = name.partition(":")
        try:
            factory = getattr(importlib.import_module(mod), attr)
        except (ImportError, AttributeError) as e:
            raise NoModelInstalled(f"VLA model {name!r} cannot be loaded: {e}") from None
    else:
        raise NoModelInstalled(f"no VLA model named {name!r} is installed (entry point group {MODEL_GROUP!r}"
                               + (f": {', '.join(sorted(found))})" if found else ": empty)"))
    model = factory(**(options or {}))
    if not callable(getattr(model, "act", None)):
        raise NoModelInstalled(f"VLA model {name!r} has no act(observation) method")
    return model


class VLAPolicyType(PolicyType):
    """End-to-end policies: one per skill of the scripted catalogue, run by a VLA model."""

    requires = frozenset({"robot", "vision"})  # it looks at rendered images

    def __init__(self, model: str | None = None, max_actions: int = 400, **model_options):
        self.model_name = model
        self.max_actions = int(max_actions)
        self.model_options = model_options
        self._model: VLAModel | None = None
        self._error: str | None = None
        self._skills: tuple[object, list[Skill]] = (None, [])  # (task set, its catalogue): execute reads it every run

    def skills(self, taskset) -> list[Skill]:
        from cabto.policies.scripted import catalogue

        if self._skills[0] is not taskset:
            temp = HyperParameter("temperature", 0.0, 0.0, 1.0, "the model's sampling temperature")
            # objects, reach and needs as the scripted catalogue says
            self._skills = taskset, [replace(s, hyperparameters=(temp,), capabilities=s.capabilities | {"vla"})
                                     for s in catalogue(taskset)]
        return self._skills[1]

    def sample(self, skill: Skill, rng: random.Random, feedback=()) -> PolicyRef:
        temp = 0.0 if not feedback else round(min(1.0, 0.25 * len(feedback)), 2)
        return PolicyRef("vla", skill.name, (("model", self.model_name or ""), ("temperature", temp),
                                             ("seed", rng.randrange(2**31))))

    def available(self) -> bool:
        """Whether a model can be loaded (``False``: every execution would fail saying none is installed)."""
        try:
            self.model()
            return True
        except PolicyFailure:
            return False

    def model(self) -> VLAModel:
        if self._model is None:
            if self._error is None:
                try:
                    self._model = load_model(self.model_name, self.model_options)
                except NoModelInstalled as e:
                    self._error = e.message
            if self._model is None:
                raise PolicyFailure(self._error)
        return self._model

    def execute(self, sim, policy: PolicyRef, args: tuple[str, ...], max_steps: int) -> Iterator[int]:
        robot = sim.robot()
        if robot is None:
            raise PolicyFailure("the VLA policy type needs a simulator that offers the robot API")
        model = self.model()
        skill = next((s for s in self.skills(robot.taskset) if s.name == policy.skill), None)
        if skill is None:
            raise PolicyFailure(f"no skill {policy.skill!r} for this task set")
        binding = {"?" + p.name.lstrip("?"): a for p, a in zip(skill.parameters, args)}
        instruction = skill.intent
        for k in sorted(binding, key=len, reverse=True):
            instruction = instruction.replace(k, binding[k])
        arm = args[0] if args and args[0] in robot.arms else None
        params = dict(policy.params)
        model.reset(instruction, int(params.get("seed", 0)))
        yaw = 0.0
        with robot.budget(max_steps):
            for n in range(self.max_actions):
                chunk = model.act(self._observe(robot, arm, instruction, n))
                if chunk.done:
                    return
                for act in chunk.actions:
                    pos = robot.gripper_position(arm)
                    target = (pos[0] + _clip(act.dx), pos[1] + _clip(act.dy), pos[2] + _clip(act.dz))
                    yaw = act.yaw if math.isfinite(act.yaw) else yaw
                    yield from robot.move_line(arm, target, yaw)
                    if act.close and robot.holding(arm) is None and robot.gripper_open(arm):
                        name = robot.between_fingers(arm)
                        if name is None:  # nothing between the fingers: they just close
                            yield from robot.close_fingers(arm)
                        else:
                            yield from robot.close_gripper(arm, name)  # a missed grasp is the model's to notice
                    elif not act.close and (robot.holding(arm) is not None or not robot.gripper_open(arm)):
                        yield from robot.open_gripper(arm)
            raise PolicyFailure(f"the VLA model did not finish within {self.max_actions} chunks")

    def _observe(self, robot, arm, instruction, n) -> VLAObservation:
        objects = {o: robot.position(o) for o in robot.objects() if robot.has(o)}
        return VLAObservation(instruction, robot.image(), robot.gripper_position(arm), robot.gripper_open(arm),
                           robot.holding(arm), robot.joints(arm), objects, n)


def _clip(v: float, limit: float = 0.05) -> float:
    """At most 5 cm per action: a model's wild output cannot fling the arm."""
    return max(-limit, min(limit, float(v))) if math.isfinite(v) else 0.0
