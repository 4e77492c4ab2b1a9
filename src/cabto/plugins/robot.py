"""The motion-and-perception API a simulator offers policy types: the robot, as policies see it.

Policy types (scripted skills, keypoint programs, VLA models) reach the robot only through
:class:`Robot`; a simulator that returns one from ``Simulator.robot()`` (and lists the
``"robot"`` capability) runs every built-in policy type. Arms are named as the task set names
them; ``arm=None`` means the platform's only arm (a task set may leave a single arm unnamed).

Motions are generators: they yield the simulation steps each chunk took, return when done, and
raise :class:`~cabto.plugins.interfaces.PolicyFailure` when they cannot go on (out of reach, the
step budget spent). Perception raises :class:`ValueError` for a question that makes no sense
(an object the scene lacks, a part it does not have); a program sees that error.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from contextlib import AbstractContextManager
from collections.abc import Iterator, Mapping
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover - typing only
    from cabto.core.tasks import TaskSet

Point = tuple[float, float, float]


class Robot(ABC):
    """The robot of one loaded scene: what it perceives, how it moves, the motion programs it has."""

    # -- the scene --------------------------------------------------------------------

    @property
    @abstractmethod
    def taskset(self) -> TaskSet:
        """The task set whose scene is loaded."""

    @property
    @abstractmethod
    def arms(self) -> tuple[str, ...]:
        """The arms' names."""

    @abstractmethod
    def objects(self) -> list[str]:
        """Every object of the scene, sorted (arms, surfaces, places, movables, fixtures)."""

    @abstractmethod
    def has(self, name: str) -> bool:
        """Whether ``name`` is a body of the scene (a policy may only be asked about those)."""

    # -- perception -------------------------------------------------------------------

    @abstractmethod
    def position(self, name: str) -> Point:
        """The centre of ``name``'s body (m, world frame)."""

    @abstractmethod
    def keypoint(self, name: str, part: str = "center") -> Point:
        """A point of ``name``: ``center``, ``top``, ``bottom``, ``grasp`` (where a top-down grasp
        closes), ``drop`` (where something put into the container is let go), ``button``."""

    @abstractmethod
    def size(self, name: str) -> Point:
        """The extent of ``name``'s bounding box along x, y, z (m)."""

    @abstractmethod
    def yaw(self, name: str) -> float:
        """``name``'s rotation about the vertical (rad)."""

    @abstractmethod
    def free_spot(self, surface: str, name: str) -> Point:
        """Where ``name`` could be set down on ``surface`` (a place: its centre) at the surface's
        height; raises PolicyFailure when there is no room."""

    @abstractmethod
    def holding(self, arm: str | None = None) -> str | None:
        """What the arm holds."""

    @abstractmethod
    def gripper_position(self, arm: str | None = None) -> Point:
        """The grasp point between the fingers (m)."""

    @abstractmethod
    def gripper_open(self, arm: str | None = None) -> bool:
        """Whether the fingers are commanded open."""

    @abstractmethod
    def joints(self, arm: str | None = None) -> tuple[float, ...]:
        """The arm's joint positions (rad)."""

    @abstractmethod
    def between_fingers(self, arm: str | None = None) -> str | None:
        """The movable object between the open fingers, if any (what closing them would grasp)."""

    @abstractmethod
    def image(self) -> bytes:
        """A PNG of the scene from its fixed camera. Only a policy type that requires "vision"
        is given a scene built to be looked at (the built-in simulator leaves out visual shapes
        otherwise)."""

    # -- motion -----------------------------------------------------------------------

    @abstractmethod
    def go_to(self, arm: str | None, name: str) -> Iterator[int]:
        """On a mobile platform, drive to where ``name`` can be reached; elsewhere nothing."""

    @abstractmethod
    def move_to(self, arm: str | None, point: Point, yaw: float = 0.0, speed: float = 2.5) -> Iterator[int]:
        """Move the gripper, pointing down and turned by ``yaw``, to ``point`` (joint-space motion)."""

    @abstractmethod
    def move_line(self, arm: str | None, point: Point, yaw: float = 0.0) -> Iterator[int]:
        """Move the gripper, pointing down, along a straight line to ``point``."""

    @abstractmethod
    def open_gripper(self, arm: str | None = None) -> Iterator[int]:
        """Open the fingers, letting go of what they hold."""

    @abstractmethod
    def close_gripper(self, arm: str | None, name: str) -> Iterator[int]:
        """Close the fingers on ``name``; the generator returns whether it is now held."""

    @abstractmethod
    def close_fingers(self, arm: str | None = None) -> Iterator[int]:
        """Close the fingers on nothing (to press a button with them)."""

    @abstractmethod
    def home(self, arm: str | None = None) -> Iterator[int]:
        """Move the arm to its home pose."""

    @abstractmethod
    def wait(self, steps: int) -> Iterator[int]:
        """Let the world run for ``steps`` simulation steps."""

    # -- motion programs --------------------------------------------------------------

    @property
    @abstractmethod
    def programs(self) -> Mapping[str, tuple[int, int]]:
        """The simulator's motion programs (the scripted skills): name -> (arms it takes, objects it takes)."""

    @abstractmethod
    def run_program(self, name: str, arms: tuple[str | None, ...], objects: tuple[str, ...],
                    hyperparameters: Mapping[str, float]) -> Iterator[int]:
        """Run motion program ``name`` with ``arms`` (as many as it takes; ``(None,)`` for the
        only arm) on ``objects``."""

    # -- bookkeeping ------------------------------------------------------------------

    @abstractmethod
    def budget(self, max_steps: int) -> AbstractContextManager[None]:
        """Within the block, a motion that would take the world past ``max_steps`` steps raises
        PolicyFailure."""

    def recover(self) -> None:  # noqa: B027 (optional: the documented default does nothing)
        """Put the world back in the symbolic state it is observed in, settled (after a policy's
        worker was killed halfway through a motion). The default does nothing."""
