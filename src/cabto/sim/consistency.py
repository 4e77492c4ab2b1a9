"""The consistency check (the paper's execution context, Eq. 4), for any simulator.

An action a = ⟨h, π⟩ is consistent when running π from any state that
satisfies h's preconditions ends in exactly s ∪ add \\ del. ``check_consistency`` samples
``n_starts`` bindings of h's parameters and starts that satisfy its grounded
preconditions, resets the simulator to each, runs the policy, observes, and
compares. The result lists, per start, the adds that did not happen, the
deletes that did not happen, the changes the model does not mention, and the
policy's error — what a model refiner or policy sampler needs to hear.

The policy's arguments are the model's parameters in order, unless the model's
description gives the call (``skill: NAME(?x, table)``: parameters and
constants, see :func:`cabto.core.system.policy_call`).
"""

from __future__ import annotations

import base64
import random
import time

from cabto.core.actions import ActionSchema
from cabto.core.system import PolicyRef, policy_args
from cabto.plugins.contexts import ExecutionContext, StartOutcome, atom_names, model_dict
from cabto.plugins.interfaces import PolicyFailure, PolicyType, Simulator, UnrealizableState
from cabto.scene.orientation import reversed_predicates
from cabto.scene.roles import predicate_roles


def sample_bindings(model: ActionSchema, taskset, rng: random.Random):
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


def check_consistency(model: ActionSchema, policy_type: PolicyType, policy: PolicyRef, sim: Simulator, taskset, *,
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
    roles, reverse = predicate_roles(taskset), reversed_predicates(taskset)
    gen = iter(bindings) if bindings is not None else sample_bindings(model, taskset, rng)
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
        ctx.outcomes.append(_run(model, g, args, policy_type, policy, sim, start, observable, max_steps, images,
                                 roles, reverse))
    ctx.consistent_starts = sum(o.consistent for o in ctx.outcomes)
    ctx.unrealizable = sorted(set(ctx.unrealizable))
    ctx.time_s = round(time.perf_counter() - t0, 4)
    return ctx


def unverified_effects(model: ActionSchema, observable: frozenset[str]) -> list[str]:
    """The model's effects on predicates the simulator cannot observe: a check says nothing of them."""
    return ([f"add {a}" for a in sorted(model.add) if a.predicate not in observable]
            + [f"del {a}" for a in sorted(model.delete - model.add) if a.predicate not in observable])


def placed(state, roles: dict[str, str], reverse: frozenset[str] = frozenset()) -> set[str]:
    """The objects ``state`` puts somewhere: on or in something, or held. ``reverse``: the relations
    that name the support or the thing held first (``Supports(desk, book)``, ``HeldBy(vial, claw)``)."""
    out = set()
    for a in state:
        role = roles.get(a.predicate)
        if role in ("on", "in") and len(a.args) == 2:
            out.add(a.args[1] if a.predicate in reverse else a.args[0])
        elif role == "holding" and a.args:
            out.add(a.args[0] if a.predicate in reverse and len(a.args) == 2 else a.args[-1])
    return out


def _run(model, g, args, policy_type, policy, sim, start, observable, max_steps, images,
         roles: dict[str, str] | None = None, reverse: frozenset[str] | None = None) -> StartOutcome:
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
    # An object that was on, in or held before and is observed nowhere after has left the modelled world
    # (an item dropped against a closed door, knocked off the table): inconsistent, whatever the model
    # says, for no model over these predicates can describe where it went. Said only of a run the
    # model would otherwise explain (one it does not is inconsistent already, and keeps its account).
    rev = reverse or frozenset()
    lost = sorted(placed(start, roles, rev) - placed(final, roles, rev)) if roles else []
    if lost and error is None and not missing and not remaining and not unexpected:
        error = f"{', '.join(lost)} ended on, in and held by nothing (it left the modelled world)"
    return StartOutcome(
        args=list(args), start=atom_names(start), final=atom_names(final), missing_adds=atom_names(missing),
        remaining_deletes=atom_names(remaining), unexpected=unexpected, error=error, steps=sim.steps - steps0,
        consistent=error is None and not missing and not remaining and not unexpected,
        before_png=before_png, after_png=base64.b64encode(sim.render()).decode() if images else None)

