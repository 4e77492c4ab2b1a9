"""The consistency check (the paper's execution context, Eq. 4), for any simulator.

An action a = ⟨h, π⟩ is consistent when running π from any state that
satisfies h's preconditions ends in exactly s ∪ add \\ del. ``check`` samples
``n_starts`` bindings of h's parameters and starts that satisfy its grounded
preconditions, resets the simulator to each, runs the policy, observes, and
compares. The result lists, per start, the adds that did not happen, the
deletes that did not happen, the changes the model does not mention, and the
policy's error — what a model refiner or policy sampler needs to hear.

The policy's arguments are the model's parameters in order, unless the model's
description gives the call (``skill: NAME(?x, table)``: parameters and
constants, see :func:`policy_call`).
"""

from __future__ import annotations

import base64
import random
import re
import time

from pydantic import BaseModel, Field

from cabto.core.actions import ActionSchema
from cabto.core.system import PolicyRef
from cabto.plugins.interfaces import PolicyFailure, PolicyType, Simulator, UnrealizableState


def _names(atoms) -> list[str]:
    return [str(a) for a in sorted(atoms)]


class StartOutcome(BaseModel):
    """One run of the policy from one sampled start."""

    args: list[str]
    start: list[str] = Field(description="the observed state before the policy ran")
    final: list[str] = Field(description="the observed state after it")
    missing_adds: list[str] = Field(default_factory=list, description="add effects that did not come true")
    remaining_deletes: list[str] = Field(default_factory=list, description="delete effects still true")
    unexpected: list[str] = Field(default_factory=list,
                                  description="changes the model does not mention (+atom appeared, -atom vanished)")
    error: str | None = Field(None, description="why the policy stopped, if it failed")
    steps: int = 0
    consistent: bool = False
    before_png: str | None = Field(None, description="base64 PNG before the run (when images were asked for)")
    after_png: str | None = None


class ExecutionContext(BaseModel):
    """The outcome of checking one action (model + policy) from several starts."""

    action: str
    model: dict
    policy: dict
    n_starts: int
    consistent_starts: int = 0
    unrealizable: list[str] = Field(default_factory=list,
                                    description="bindings whose preconditions no sampled state could satisfy")
    outcomes: list[StartOutcome] = Field(default_factory=list)
    time_s: float = 0.0
    failure: str | None = Field(None, description="why the check itself could not run (a worker that "
                                                  "crashed or hung on every retry, or plugin code that raised)")
    error: str | None = Field(None, description="the exception plugin code raised, as 'Type: message'")
    error_where: str | None = Field(None, description="where it was raised: 'file:line in function'")
    unverified: list[str] = Field(default_factory=list,
                                  description="effects of the model the simulator cannot observe ('add P(?x)', "
                                              "'del P(?x)'): no start can confirm or refute them")

    @property
    def rate(self) -> float:
        runs = len(self.outcomes)
        return self.consistent_starts / runs if runs else 0.0

    @property
    def consistent(self) -> bool:
        return bool(self.outcomes) and self.consistent_starts == len(self.outcomes)

    def to_text(self, max_starts: int = 3) -> str:
        """A compact rendering for LM prompts."""
        lines = [f"action {self.action}: consistent in {self.consistent_starts}/{len(self.outcomes)} starts"]
        for o in [o for o in self.outcomes if not o.consistent][:max_starts]:
            lines.append(f"- {self.action}({', '.join(o.args)}):")
            if o.error:
                lines.append(f"  error: {o.error}")
            if o.missing_adds:
                lines.append(f"  expected but not observed: {', '.join(o.missing_adds)}")
            if o.remaining_deletes:
                lines.append(f"  should have become false but still hold: {', '.join(o.remaining_deletes)}")
            if o.unexpected:
                lines.append(f"  changed without the model saying so: {', '.join(o.unexpected)}")
        if self.failure:
            lines.append(f"the check could not run: {self.failure}")
        if self.unverified:
            lines.append(f"not observable, so not verified: {', '.join(self.unverified)}")
        if self.unrealizable:
            lines.append(f"no start satisfies the preconditions for: {'; '.join(self.unrealizable[:3])}")
        return "\n".join(lines)


def model_dict(model: ActionSchema) -> dict:
    return {"name": model.name, "parameters": [str(p) for p in model.parameters],
            "pre": _names(model.pre), "add": _names(model.add), "del": _names(model.delete),
            "neg_pre": _names(model.neg_pre)}


def _bindings(model: ActionSchema, taskset, rng: random.Random):
    objs = {}
    for prm in model.parameters:
        objs[prm.name] = sorted(o.name for o in taskset.objects if taskset.types.is_subtype(o.type, prm.type))
    while True:
        chosen: list[str] = []
        for prm in model.parameters:
            cands = [o for o in objs[prm.name] if o not in chosen]
            if not cands:
                return
            chosen.append(rng.choice(cands))
        yield tuple(chosen)


def check(model: ActionSchema, policy_type: PolicyType, policy: PolicyRef, sim: Simulator, taskset, *,
          n_starts: int = 5, seed: int = 0, max_steps: int = 6000, images: bool = False,
          bindings: list[tuple[str, ...]] | None = None, tries: int = 12) -> ExecutionContext:
    """Check ``model`` + ``policy`` in ``sim`` (already loaded with ``taskset``) from ``n_starts`` starts."""
    t0 = time.perf_counter()
    rng = random.Random(seed)
    observable = sim.observable_predicates()
    ctx = ExecutionContext(action=model.name, model=model_dict(model),
                           policy={"type": policy.type, "skill": policy.skill, "params": dict(policy.params)},
                           n_starts=n_starts)
    ctx.unverified = unverified_effects(model, observable)
    gen = iter(bindings) if bindings is not None else _bindings(model, taskset, rng)
    for _ in range(n_starts):
        start = args = None
        for _try in range(tries):
            args = next(gen, None)
            if args is None:
                break
            g = model.ground(list(args))
            try:
                state = sim.sample_state(g.pre, rng)
                if g.neg_pre & state:
                    raise UnrealizableState("a negative precondition holds", sorted(g.neg_pre & state))
                sim.reset(state)
                start = sim.observe()
                break
            except (UnrealizableState, PolicyFailure):  # arranging a start can fail physically too
                ctx.unrealizable.append(f"{g.name}")
        if start is None or args is None:
            continue
        ctx.outcomes.append(_run(model, g, args, policy_type, policy, sim, start, observable, max_steps, images))
    ctx.consistent_starts = sum(o.consistent for o in ctx.outcomes)
    ctx.unrealizable = sorted(set(ctx.unrealizable))
    ctx.time_s = round(time.perf_counter() - t0, 4)
    return ctx


def unverified_effects(model: ActionSchema, observable: frozenset[str]) -> list[str]:
    """The model's effects on predicates the simulator cannot observe: a check says nothing of them."""
    return ([f"add {a}" for a in sorted(model.add) if a.predicate not in observable]
            + [f"del {a}" for a in sorted(model.delete - model.add) if a.predicate not in observable])


_CALL_RE = re.compile(r"skill:\s*([A-Za-z][\w\-]*)\s*(?:\(([^)]*)\))?")


def policy_call(model: ActionSchema) -> tuple[str | None, tuple[str, ...]]:
    """The skill that realizes ``model`` and the arguments its policy takes, from the model's
    description ``skill: NAME`` or ``skill: NAME(?x, table, ?y)`` (parameters and constants); without
    an argument list the policy takes the model's parameters in order."""
    m = _CALL_RE.search(model.description or "")
    params = tuple(p.name for p in model.parameters)
    if not m:
        return None, params
    if m.group(2) is None:
        return m.group(1), params
    return m.group(1), tuple(a.strip() for a in m.group(2).split(",") if a.strip())


def policy_args(model: ActionSchema, args) -> tuple[str, ...]:
    """The policy's arguments for the model's parameters bound to ``args``."""
    binding = {p.name: a for p, a in zip(model.parameters, args)}
    return tuple(binding.get(a, a) for a in policy_call(model)[1])


def _run(model, g, args, policy_type, policy, sim, start, observable, max_steps, images) -> StartOutcome:
    before_png = base64.b64encode(sim.render()).decode() if images else None
    steps0 = sim.steps
    error = None
    try:
        for _ in policy_type.execute(sim, policy, policy_args(model, args), max_steps):
            pass
    except PolicyFailure as e:
        error = e.reason
    final = sim.observe()
    add = {a for a in g.add if a.predicate in observable}
    delete = {a for a in g.delete - g.add if a.predicate in observable}
    missing = add - final
    remaining = delete & final
    changed_up = final - start - add
    changed_down = (start - final) - delete
    unexpected = [f"+{a}" for a in sorted(changed_up)] + [f"-{a}" for a in sorted(changed_down)]
    return StartOutcome(
        args=list(args), start=_names(start), final=_names(final), missing_adds=_names(missing),
        remaining_deletes=_names(remaining), unexpected=unexpected, error=error, steps=sim.steps - steps0,
        consistent=error is None and not missing and not remaining and not unexpected,
        before_png=before_png, after_png=base64.b64encode(sim.render()).decode() if images else None)

