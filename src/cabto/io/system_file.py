"""The ``system.json`` file: a grounded BT system Φ = ⟨C, A⟩, written by ``cabto ground`` and read by
``cabto run`` (and by anyone deploying the system elsewhere).

One place for both directions: :func:`system_to_json` writes it, :func:`load_system` reads it back,
validating it with pydantic so that every mistake in a hand-edited or truncated file is one error
naming the field (``actions[2].model.pre[0]: ...``).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from cabto.core.actions import ActionSchema
from cabto.core.system import BTSystem, GroundedAction, PolicyRef
from cabto.core.tasks import TaskSet
from cabto.errors import CabtoError, InputError


class ModelEntry(BaseModel):
    """An action model, as :meth:`ActionSchema.to_dict` writes it."""

    model_config = ConfigDict(extra="forbid", populate_by_name=True)
    name: str
    parameters: list[tuple[str, str]] = Field(default_factory=list)
    pre: list[str] = Field(default_factory=list)
    add: list[str] = Field(default_factory=list)
    delete: list[str] = Field(default_factory=list, alias="del")
    neg_pre: list[str] = Field(default_factory=list)
    cost: float = 1.0
    description: str = ""
    distinct: list[tuple[str, str]] = Field(default_factory=list)


class PolicyEntry(BaseModel):
    model_config = ConfigDict(extra="forbid")
    type: str
    skill: str
    params: dict[str, Any] = Field(default_factory=dict)


class ActionEntry(BaseModel):
    model_config = ConfigDict(extra="forbid")
    model: ModelEntry
    policy: PolicyEntry
    consistency: float | None = None


class SystemFile(BaseModel):
    """The whole file. ``conditions`` and ``condition_atoms`` are derived from the actions (C is
    induced by A); they are written for readers and ignored on reading."""

    model_config = ConfigDict(extra="forbid")
    taskset: str = ""
    conditions: list[str] = Field(default_factory=list)
    condition_atoms: list[str] = Field(default_factory=list)
    actions: list[ActionEntry]


def system_to_json(taskset_name: str, system: BTSystem) -> str:
    """The text of ``system.json`` for ``system``, grounded for task set ``taskset_name``."""
    data = {
        "taskset": taskset_name,
        "conditions": sorted(system.conditions),
        "condition_atoms": sorted(str(a) for a in system.condition_atoms),
        "actions": [{"model": a.model.to_dict(),
                     "policy": {"type": a.policy.type, "skill": a.policy.skill, "params": dict(a.policy.params)},
                     "consistency": a.consistency} for a in system.actions],
    }
    return json.dumps(data, indent=2) + "\n"


def _where(loc: tuple[int | str, ...]) -> str:
    out = ""
    for p in loc:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def load_system(path: str | Path, taskset: TaskSet | None = None) -> tuple[str, BTSystem]:
    """A ``system.json``: its task-set name and the BT system. With ``taskset``, every model is checked
    against the task set's vocabulary and the file must have been grounded for it."""
    from cabto.io.files import read_text

    file = str(path)
    text = read_text(path, "system file")
    try:
        data = json.loads(text)
    except json.JSONDecodeError as e:
        raise InputError(f"not JSON: {e.msg}", file=file, line=e.lineno) from None
    if not isinstance(data, dict):
        raise InputError(f"expected a system.json written by cabto ground (an object with 'actions'), "
                         f"got {type(data).__name__}", file=file)
    try:
        spec = SystemFile.model_validate(data)
    except ValidationError as e:
        err = e.errors()[0]
        msg = "required field is missing" if err["type"] == "missing" else (
            "unknown field" if err["type"] == "extra_forbidden" else err["msg"])
        raise InputError(msg, file=file, field=_where(tuple(err["loc"])) or None) from None
    if taskset is not None and spec.taskset and spec.taskset != taskset.name:
        raise InputError(f"the system was grounded for task set {spec.taskset!r}, not {taskset.name!r}",
                         file=file, field="taskset")
    actions: list[GroundedAction]
    names: set[str]
    actions, names = [], set()
    for i, a in enumerate(spec.actions):
        where = f"actions[{i}].model"
        try:
            model = ActionSchema.from_dict(a.model.model_dump(by_alias=True))
            if taskset is not None:
                model.validate(taskset.vocabulary)
        except CabtoError as e:
            raise InputError(e.message, file=file, field=where) from None
        if model.name in names:
            raise InputError(f"action {model.name!r} is defined twice", file=file, field=f"{where}.name")
        names.add(model.name)
        policy = PolicyRef(a.policy.type, a.policy.skill, tuple(a.policy.params.items()))
        actions.append(GroundedAction(model, policy, a.consistency))
    return spec.taskset, BTSystem(tuple(actions))
