"""What one goal's run on the robot recorded (``run.json`` holds one per goal)."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class Disturbance:
    tick: int
    kind: str  # "undo" or "move"
    what: str
    recovered: bool = False


@dataclass
class GoalRun:
    """What happened when one goal's BT ran on the robot."""

    goal: str
    success: bool
    reason: str = ""
    ticks: int = 0
    sim_seconds: float = 0.0
    wall_s: float = 0.0
    actions: list[str] = field(default_factory=list)  # completed, in order
    preempted: list[str] = field(default_factory=list)
    failures: list[str] = field(default_factory=list)
    replans: int = 0
    excluded: list[str] = field(default_factory=list)  # ground actions given up on (they kept failing)
    disturbances: list[Disturbance] = field(default_factory=list)
    final_state: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)  # what deployment did differently from what was asked
    deviations: list[str] = field(default_factory=list)  # completed actions whose outcome differed from the model
    images: dict[str, bytes] = field(default_factory=dict, repr=False)  # name -> PNG

    @property
    def recoveries(self) -> int:
        return sum(d.recovered for d in self.disturbances)

    def to_dict(self, image_paths: dict[str, str] | None = None) -> dict:
        return {"goal": self.goal, "success": self.success, "reason": self.reason, "ticks": self.ticks,
                "sim_seconds": round(self.sim_seconds, 3), "wall_s": round(self.wall_s, 3),
                "actions": self.actions, "preempted": self.preempted, "failures": self.failures,
                "replans": self.replans, "excluded": self.excluded, "recoveries": self.recoveries,
                "disturbances": [d.__dict__ for d in self.disturbances], "final_state": self.final_state,
                "notes": self.notes, "deviations": self.deviations, "images": image_paths or {}}
