"""The independent work of grounding, as small serializable units, and the world that runs them.

Two kinds of unit reach the simulator: a :class:`~cabto.plugins.Probe` (run one
skill once from a sampled start, for proposers that learn from interaction)
and a :class:`CheckUnit` (the consistency check of one action model with one
policy from several sampled starts). Each unit carries its own seed, so its
result depends only on the unit and the world, not on which process ran it or
what ran before: that is what makes runs reproducible and lets the journal
replay them.

A :class:`Worker` is one process's simulator and policy types, built once from
a :class:`WorkerSpec` and reused across units (``reset`` restores a saved state
instead of rebuilding the scene).
"""

from __future__ import annotations

import hashlib
import json
import random
import traceback
from dataclasses import dataclass, field
from typing import Any

from pydantic import ValidationError

from cabto.core.actions import ActionSchema
from cabto.core.atoms import format_atoms, parse_atom, parse_atoms
from cabto.core.system import PolicyRef
from cabto.errors import CabtoError
from cabto.plugins.interfaces import PolicyFailure, Probe, Transition, UnrealizableState
from cabto.plugins.contexts import ExecutionContext, model_dict
from cabto.sim.consistency import check_consistency

#: How often a probe redraws its start while a forbidden atom holds.
REDRAWS = 8


@dataclass(frozen=True)
class WorkerSpec:
    """Everything a worker process needs to build the same world as every other worker.

    It carries the task set's text, not only its path, so that workers on other
    machines (a Ray cluster) need no shared file system.
    """

    taskset: str  # the file it came from (for messages)
    simulator: str = "pybullet"
    simulator_options: tuple[tuple[str, Any], ...] = ()
    policy_options: tuple[tuple[str, tuple[tuple[str, Any], ...]], ...] = ()
    seed: int = 0
    disabled: tuple[str, ...] = ()
    entry_points: bool = True
    max_steps: int = 6000
    taskset_text: str = ""
    #: Plugins given as ``module:attribute`` (importable in every worker), registered beside the
    #: installed ones: plugins that are not installed as distributions (tests, notebooks).
    plugins: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not self.taskset_text:
            from cabto.io.files import read_text

            object.__setattr__(self, "taskset_text", read_text(self.taskset, "task set"))

    def digest(self) -> str:
        """A fingerprint of the world (task-set content included), for the journal's header."""
        text = self.taskset_text.encode()
        parts = [self.simulator, [list(o) for o in self.simulator_options], repr(self.policy_options),
                 self.seed, self.max_steps] + ([list(self.plugins)] if self.plugins else [])
        blob = json.dumps(parts, sort_keys=True, default=str).encode()
        return hashlib.sha256(text + b"\0" + blob).hexdigest()[:16]


def plugin_registry(disabled=(), entry_points: bool = True, plugins=()):
    """A registry of the installed plugins and of ``plugins`` (``module:attribute`` targets)."""
    from cabto.plugins.registry import PluginRegistry, load_target

    return PluginRegistry(disabled, entry_points=entry_points, plugins=[(t, load_target(t)) for t in plugins])


@dataclass(frozen=True)
class CheckUnit:
    """Check ``model`` realized by ``policy`` from ``n_starts`` starts drawn with ``seed``."""

    model: ActionSchema
    policy: PolicyRef
    n_starts: int = 5
    seed: int = 0
    images: bool = False  # before/after PNGs in the outcomes (for vision LMs)
    bindings: tuple[tuple[str, ...], ...] = ()  # the argument tuples to check, in order (empty: drawn)


def unit_key(unit: Probe | CheckUnit) -> str:
    """A canonical, content-derived key of a unit (the journal's and the cache's key)."""
    if isinstance(unit, Probe):
        body = {"kind": "probe", "type": unit.policy_type, "skill": unit.skill, "args": list(unit.args),
                "required": format_atoms(unit.required), "forbidden": format_atoms(unit.forbidden),
                "seed": unit.seed}
    else:
        body = {"kind": "check", "model": unit.model.to_dict(), "n": unit.n_starts, "seed": unit.seed,
                "policy": [unit.policy.type, unit.policy.skill, [list(p) for p in unit.policy.params]]}
        if unit.images:
            body["images"] = True
        if unit.bindings:
            body["bindings"] = [list(b) for b in unit.bindings]
    return hashlib.sha256(json.dumps(body, sort_keys=True, default=str).encode()).hexdigest()


@dataclass(frozen=True)
class UnitFailure:
    """A unit that could not be run. ``error`` is set when plugin code (a simulator, a policy type)
    raised: the exception as ``Type: message``; ``where`` is the innermost frame it came from
    (``file:line in function``). Otherwise a worker crashed or hung on every retry."""

    reason: str
    error: str | None = None
    where: str | None = None


def plugin_error(e: BaseException, doing: str) -> UnitFailure:
    """The :class:`UnitFailure` for an exception raised by plugin code while ``doing`` something.
    Built inside the worker, where the traceback still exists, so that every executor reports the
    same thing (a pickled exception loses its traceback on the way back)."""
    frames = traceback.extract_tb(e.__traceback__)
    where = f"{frames[-1].filename}:{frames[-1].lineno} in {frames[-1].name}" if frames else None
    error = f"{type(e).__name__}: {e}".strip()
    return UnitFailure(f"plugin code raised while {doing}: {error}", error, where)


def failed_result(unit: Probe | CheckUnit, failure: UnitFailure) -> Transition | ExecutionContext:
    """The result of a unit no worker could run: a probe without a start, a check without outcomes."""
    if isinstance(unit, Probe):
        return Transition(unit, None, None, f"not run: {failure.reason}")
    return ExecutionContext(action=unit.model.name, model=model_dict(unit.model),
                            policy={"type": unit.policy.type, "skill": unit.policy.skill,
                                    "params": dict(unit.policy.params)},
                            n_starts=unit.n_starts, failure=failure.reason, error=failure.error,
                            error_where=failure.where)


def result_to_json(result: Transition | ExecutionContext) -> dict:
    if isinstance(result, Transition):
        out = {"kind": "transition",
               "before": None if result.before is None else format_atoms(result.before),
               "after": None if result.after is None else format_atoms(result.after), "error": result.error}
        if result.unrealized:
            out["unrealized"] = [str(a) for a in result.unrealized]
        return out
    return {"kind": "execution", "context": result.model_dump(mode="json")}


def result_problem(data: Any) -> str | None:
    """What is wrong with ``data`` as a journaled result (``None``: nothing), checked when a journal is
    read, so that a damaged one is an error naming its line rather than a crash on replay."""
    if not isinstance(data, dict) or data.get("kind") not in ("transition", "execution"):
        return "the result's 'kind' must be 'transition' or 'execution'"
    if data["kind"] == "execution":
        try:
            ExecutionContext.model_validate(data.get("context"))
        except ValidationError as e:
            err = e.errors()[0]
            return f"context.{'.'.join(map(str, err['loc']))}: {err['msg']}"
        return None
    missing = [k for k in ("before", "after", "error") if k not in data]
    if missing:
        return f"a transition needs {', '.join(repr(k) for k in missing)}"
    for part in ("before", "after", "unrealized"):
        atoms = data.get(part)
        if atoms is None:
            continue
        if not isinstance(atoms, list):
            return f"'{part}' must be a list of atoms"
        try:
            parse_atoms(atoms)
        except CabtoError as e:
            return f"{part}: {e.message}"
    if not isinstance(data.get("error"), (str, type(None))):
        return "'error' must be a string or null"
    return None


def result_from_json(unit: Probe | CheckUnit, data: dict) -> Transition | ExecutionContext:
    if data["kind"] == "transition":
        return Transition(unit, None if data["before"] is None else parse_atoms(data["before"]),
                          None if data["after"] is None else parse_atoms(data["after"]), data["error"],
                          tuple(parse_atom(a) for a in data.get("unrealized", ())))
    return ExecutionContext.model_validate(data["context"])


@dataclass
class Worker:
    """One process's simulator and policy types (built lazily, reused across units)."""

    spec: WorkerSpec
    _policy_types: dict[str, Any] = field(default_factory=dict)
    _skills: dict[tuple[str, str], Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        from cabto.io.taskset import parse_taskset

        self.registry = plugin_registry(self.spec.disabled, self.spec.entry_points, self.spec.plugins)
        self.taskset = parse_taskset(self.spec.taskset_text, self.spec.taskset)
        self.sim = self.registry.create("simulator", self.spec.simulator, **dict(self.spec.simulator_options))
        self.sim.load(self.taskset, seed=self.spec.seed)

    def policy_type(self, name: str):
        if name not in self._policy_types:
            options = dict(dict(self.spec.policy_options).get(name, ()))
            pt = self.registry.create("policy", name, **options)
            self._policy_types[name] = pt
            for s in pt.skills(self.taskset):
                self._skills[(name, s.name)] = s
        return self._policy_types[name]

    def skill(self, policy_type: str, name: str):
        self.policy_type(policy_type)
        return self._skills.get((policy_type, name))

    def run(self, unit: Probe | CheckUnit) -> Transition | ExecutionContext:
        # A unit starts from a newly built scene, so that its result is a function of the unit
        # alone: not of which worker ran it, nor of what that worker ran before (see
        # PyBulletSimulator.fresh). Images need the robots' visual meshes, as do policies that
        # look (their requirements name "vision").
        kind = unit.policy_type if isinstance(unit, Probe) else unit.policy.type
        render = (isinstance(unit, CheckUnit) and unit.images) or "vision" in self.policy_type(kind).requires
        self.sim.fresh(render=render)
        if isinstance(unit, Probe):
            return self.probe(unit)
        return check_consistency(unit.model, self.policy_type(unit.policy.type), unit.policy, self.sim, self.taskset,
                     n_starts=unit.n_starts, seed=unit.seed, max_steps=self.spec.max_steps, images=unit.images,
                     bindings=[tuple(b) for b in unit.bindings] if unit.bindings else None)

    def run_guarded(self, unit: Probe | CheckUnit) -> Transition | ExecutionContext | UnitFailure:
        """:meth:`run`, with an exception raised by plugin code turned into a :class:`UnitFailure`
        (what every executor returns for it, so that the run reports it the same way)."""
        try:
            return self.run(unit)
        except Exception as e:  # plugin code (simulator, policy type) is not ours to trust
            return plugin_error(e, _doing(unit))

    def probe(self, probe: Probe) -> Transition:
        pt = self.policy_type(probe.policy_type)
        skill = self.skill(probe.policy_type, probe.skill)
        if skill is None:
            return Transition(probe, None, None, f"policy type {probe.policy_type!r} has no skill {probe.skill!r}")
        rng = random.Random(probe.seed)
        before = None
        try:
            for _ in range(REDRAWS):
                state = self.sim.sample_state(probe.required, rng)
                if not state & probe.forbidden:
                    self.sim.reset(state)
                    before = self.sim.observe()
                    break
        except UnrealizableState as e:
            return Transition(probe, None, None, f"no start: {e.reason}", tuple(e.atoms))
        except PolicyFailure as e:  # arranging a start can fail physically too
            return Transition(probe, None, None, f"no start: {e.reason}")
        if before is None:
            return Transition(probe, None, None, "no start: every sampled state held a forbidden atom",
                              tuple(sorted(probe.forbidden)))
        if not probe.required <= before or before & probe.forbidden:
            return Transition(probe, None, None, "no start: the sampled state could not be realized as asked",
                              tuple(sorted((probe.required - before) | (before & probe.forbidden))))
        error = None
        try:
            for _ in pt.execute(self.sim, pt.sample(skill, rng), probe.args, self.spec.max_steps):
                pass
        except PolicyFailure as e:
            error = e.reason
        return Transition(probe, before, self.sim.observe(), error)

    def close(self) -> None:
        self.sim.close()


def _doing(unit: Probe | CheckUnit) -> str:
    if isinstance(unit, Probe):
        return f"probing {unit.skill}({', '.join(unit.args)})"
    return f"checking {unit.model.name}"
