"""CABTO, Algorithm 2 of the paper: ground a complete and consistent BT system for a task set.

Phases, with the paper's names:

1. *High-level model proposal* (lines 3-12): the LM backend proposes action
   models (Eq. 2); BT Expansion plans every goal with them; the planning
   contexts of the goals that fail go back to the proposer (Eq. 3) until all
   goals are solvable, the proposer has nothing new (the model space it can
   reach is exhausted), or ``max_fc`` feedback cycles are spent.
2. *Low-level policy sampling* (lines 14-25): for every proposed model, up
   to ``n_max`` policies are sampled (Eq. 4; the LM backend first, the policy
   type's sampler otherwise), each checked in the simulator from ``n_starts``
   sampled starts that satisfy the model's preconditions; the execution
   contexts of failed attempts guide the next one. A model whose policy is
   consistent in at least ``min_rate`` of the starts becomes an action.
3. *Cross-level refinement* (lines 27-30): a model no policy satisfied goes
   back to the LM backend with its execution and planning contexts (Eq. 5);
   the refined model is sampled in turn (at most ``max_refinements`` times
   per model).
4. The explored models are pruned to the validated ones (line 32), and the
   loop repeats while some goal is unsolvable and progress is made. The
   condition set C is induced from the actions (line 34).

FC counts the proposal rounds that had planning-context feedback (the
paper's Table 1); refinement cycles are counted apart. Nothing here knows
which LM backend, policy types or simulator are installed: they come from the
plugin registry; their work runs as units through a
:class:`~cabto.grounding.runner.Runner` (journaled, possibly parallel).
"""

from __future__ import annotations

import itertools
import json
import random
import time
import zlib
from dataclasses import dataclass, field, replace
from typing import Any

from cabto.core.actions import ActionSchema
from cabto.core.system import BTSystem, GroundedAction, PolicyRef, policy_call
from cabto.errors import CabtoError
from cabto.grounding.runner import Runner
from cabto.grounding.work import CheckUnit
from cabto.planning.expansion import ExpansionResult, PlanningStatus, bt_expansion
from cabto.planning.instantiate import instantiate as ground_problem
from cabto.plugins.interfaces import (
    LMBackend,
    PolicyRequest,
    ProposalRequest,
    RefinementRequest,
    Skill,
)
from cabto.status import Progress, progress_logger



@dataclass(frozen=True)
class GroundingConfig:
    """The loop's settings (all of them go into the journal's fingerprint)."""

    seed: int = 0
    n_max: int = 3
    n_starts: int = 5
    min_rate: float = 0.8
    max_fc: int = 5
    max_refinements: int = 2
    max_expanded: int = 100_000
    plan_time: float = 60.0
    planner: str = "auto"  # "auto" (see cabto.planning.auto) or "bt-expansion" (the paper's, alone)

    def as_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass
class Attempt:
    """One policy checked for one model."""

    model: str
    attempt: int
    policy: PolicyRef
    rate: float
    consistent: bool
    context: Any  # ExecutionContext


@dataclass
class Refinement:
    """One cross-level refinement: the model before and after, what changed, and the evidence."""

    model: str
    before: dict
    after: dict
    why: str  # what changed, e.g. "pre +IsOpened(?c)"
    evidence: str = ""  # the execution context that prompted it


@dataclass
class GroundingResult:
    taskset: Any
    system: BTSystem
    plans: dict[str, ExpansionResult]
    fc: int = 0
    refinement_cycles: int = 0
    exhausted: bool = False
    proposals: list[dict] = field(default_factory=list)
    attempts: list[Attempt] = field(default_factory=list)
    refinements: list[Refinement] = field(default_factory=list)
    rejected: list[dict] = field(default_factory=list)
    phase_s: dict[str, float] = field(default_factory=dict)
    checks: dict[str, Any] = field(default_factory=dict)  # final ExecutionContext per action
    unrun: dict[str, str] = field(default_factory=dict)  # model -> why its check could not run

    @property
    def solved(self) -> list[str]:
        return [g for g, r in self.plans.items() if r.solved]

    @property
    def asr(self) -> float:
        return len(self.solved) / len(self.plans) if self.plans else 0.0

    @property
    def complete(self) -> bool:
        return bool(self.plans) and len(self.solved) == len(self.plans)


def model_key(m: ActionSchema) -> str:
    """A model's content (its name and description aside): what 'explored' means."""
    d = m.to_dict()
    d.pop("name")
    d.pop("description", None)
    return json.dumps(d, sort_keys=True)


def derive_seed(*parts: Any) -> int:
    return zlib.crc32("|".join(map(str, parts)).encode())


def skill_of(model: ActionSchema, skills: dict[str, tuple[str, Skill]]) -> tuple[str, Skill] | None:
    """The (policy type, skill) that realizes ``model``: named in its description as ``skill: NAME``
    (see :func:`cabto.core.system.policy_call`), or else the skill whose name is the longest prefix
    of the model's name (``PickFromPlace`` -> pick)."""
    name, _ = policy_call(model)
    if name in skills:
        return skills[name]
    flat = model.name.replace("_", "").lower()
    best = max((s for s in skills if flat.startswith(s.replace("_", "").lower())), key=len, default=None)
    return skills[best] if best else None


CONFIRM_STARTS = 3  # starts of a confirmation check (see Cabto._confirm)


def _missing_precondition(m: ActionSchema, ctx) -> list:
    """Atoms over the model's parameters that hold in every consistent start and in no inconsistent
    one, and that the model does not require: a precondition it lacks explains its failures (placing
    on a place that is not empty), so its check is not accepted, however high its rate."""
    from cabto.core.atoms import parse_atoms
    from cabto.lm.lifting import lift

    params = [p.name for p in m.parameters]
    good, bad = [], []
    for o in ctx.outcomes:
        (good if o.consistent else bad).append(set(lift(parse_atoms(o.start), dict(zip(o.args, params)))))
    if not good or not bad:
        return []
    common = set.intersection(*good) - set(m.pre)
    return sorted(a for a in common if not any(a in b for b in bad))


def _bearing_on(model: ActionSchema, outcomes, taskset) -> list:
    """The starts of a parent model's checks that are starts of ``model`` too (a refinement with the
    same parameters: its types fit the objects, its preconditions held): evidence the refined model
    inherits, so a split that keeps the parent's failures where they were is confirmed there."""
    from cabto.core.atoms import parse_atoms

    types = {o.name: o.type for o in taskset.objects}
    out = []
    for o in outcomes:
        if len(o.args) != len(model.parameters) or not all(
                taskset.types.is_subtype(types.get(x, ""), p.type) for x, p in zip(o.args, model.parameters)):
            continue
        if model.ground(list(o.args)).pre <= frozenset(parse_atoms(o.start)):
            out.append(o)
    return out


def _refusals(ctx) -> list[str]:
    """The failures of starts in which the policy refused before the robot moved (the arm cannot work
    at that table, there is no room there): no chance of physics, the robot cannot do what the model
    allows there, so ``min_rate`` does not excuse them."""
    return [o.error for o in ctx.outcomes if not o.consistent and o.error and o.steps == 0]


def _suspect_arguments(ctx) -> list[tuple[str, ...]]:
    """The argument tuples of the inconsistent starts whose failure one argument's object, or the
    objects of two arguments together, explain: every start with that object (pair) at that position
    (pair) failed, and some start with another object (pair) there succeeded; a pair must have failed
    at least twice. A pair: an arm at a table the other arm works at fails, while each arm and each
    table succeed elsewhere."""
    runs = ctx.outcomes
    out: list[tuple[str, ...]] = []
    width = len(runs[0].args) if runs else 0
    positions = [(i,) for i in range(width)] + list(itertools.combinations(range(width), 2))
    for pos in positions:
        by_obj: dict[tuple[str, ...], list[bool]] = {}
        for o in runs:
            by_obj.setdefault(tuple(o.args[i] for i in pos), []).append(o.consistent)
        if not any(any(oks) for oks in by_obj.values()):
            continue
        for obj, oks in sorted(by_obj.items()):
            if not any(oks) and len(oks) >= len(pos):  # a pair: failed at least twice (else any one
                for o in runs:                          # failure would be a pair no other start has)
                    if tuple(o.args[i] for i in pos) == obj and tuple(o.args) not in out:
                        out.append(tuple(o.args))
    return out


def plan_goals(taskset, schemas, config: GroundingConfig) -> dict[str, ExpansionResult]:
    """The completeness check: every goal planned with ``schemas`` by the configured planner (``auto``:
    BT Expansion, and at scale a classical plan regressed into a BT; ``bt-expansion``: it alone)."""
    from cabto.planning.auto import plan_auto

    domain = taskset.domain(schemas)
    out = {}
    for task in taskset.tasks():
        problem = ground_problem(domain, task, distinct=True)
        if config.planner == "bt-expansion":
            out[task.name] = bt_expansion(problem, max_expanded=config.max_expanded, time_limit=config.plan_time)
        else:
            out[task.name] = plan_auto(domain, task, problem=problem, max_expanded=config.max_expanded,
                                       time_limit=config.plan_time)
    return out


class Cabto:
    """One run of Algorithm 2 over one task set."""

    def __init__(self, taskset, *, lm, policy_types: dict[str, Any], runner: Runner,
                 config: GroundingConfig = GroundingConfig(), progress: Progress | None = None):
        self.ts = taskset
        self.lm = lm
        # Optional attributes of the LMBackend interface; a backend that provides the methods without
        # subclassing it gets the interface's defaults.
        self.wants_images = bool(getattr(lm, "wants_images", LMBackend.wants_images))
        self.complete_proposals = bool(getattr(lm, "complete_proposals", LMBackend.complete_proposals))
        self.policy_types = policy_types
        self.runner = runner
        self.cfg = config
        self.say = progress or progress_logger("cabto.grounding")
        self.skills: dict[str, tuple[str, Skill]] = {}
        for pt_name, pt in policy_types.items():
            for s in pt.skills(taskset):
                self.skills.setdefault(s.name, (pt_name, s))
        if not self.skills:
            raise CabtoError("no skills: no installed policy type offers a skill for this task set and simulator")
        self.timers: dict[str, float] = {"proposal": 0.0, "planning": 0.0, "sampling": 0.0, "refinement": 0.0}
        self._inherited: dict[str, list] = {}  # refined model key -> its parent's starts that bear on it

    def _timed(self, phase: str, fn, *a, **kw):
        t0 = time.perf_counter()
        try:
            return fn(*a, **kw)
        finally:
            self.timers[phase] += time.perf_counter() - t0

    # -- phase 1 ------------------------------------------------------------------------

    def _request(self, feedback=None, previous=()) -> ProposalRequest:
        return ProposalRequest(self.ts, tuple(s for _, s in self.skills.values()), feedback or {},
                               tuple(previous), self.runner.run,
                               {name: pt for name, (pt, _) in self.skills.items()})

    def _admit(self, models, pool: dict[str, ActionSchema], failed: dict[str, str], res: GroundingResult) -> bool:
        """Add proposed models to ``pool`` (replacing same-named ones, or all of them when the backend
        makes complete proposals); ``True`` if anything changed."""
        changed = False
        self.proposed = {m.name for m in models}
        if self.complete_proposals:
            names = {m.name for m in models}
            for n in [n for n in pool if n not in names]:
                del pool[n]
                changed = True
        # content -> its name, among the pooled models this proposal does not rename and those it adds
        named = {model_key(p): n for n, p in pool.items() if n not in self.proposed}
        for m in models:
            try:
                m.validate(self.ts.vocabulary)
            except CabtoError as e:
                res.rejected.append({"model": m.name, "why": e.message})
                continue
            if skill_of(m, self.skills) is None:
                res.rejected.append({"model": m.name, "why": "no skill of the installed policy types realizes it"})
                continue
            key = model_key(m)
            if key in failed:
                continue
            if named.get(key, m.name) != m.name:  # the same behaviour proposed twice: checked once
                why = {"model": m.name, "why": f"the same model as {named[key]}"}
                if why not in res.rejected:
                    res.rejected.append(why)
                changed |= pool.pop(m.name, None) is not None  # (pooled before under this name)
                continue
            named[key] = m.name
            if pool.get(m.name) != m:
                pool[m.name] = m
                changed = True
        return changed

    def _plan(self, pool) -> dict[str, ExpansionResult]:
        plans = self._timed("planning", plan_goals, self.ts, list(pool.values()), self.cfg)
        solved = sum(r.solved for r in plans.values())
        self.say("planning", f"{len(pool)} models: {solved}/{len(plans)} goals solvable "
                 + " ".join(f"{g}={'ok' if r.solved else r.status.value}" for g, r in plans.items()))
        return plans

    # -- phase 2 and 3 -------------------------------------------------------------------

    def _sample(self, models: list[ActionSchema], res: GroundingResult, actions: dict[str, GroundedAction],
                failed: dict[str, str], plans: dict[str, ExpansionResult]) -> None:
        """Low-level policy sampling for ``models``, batched across models (attempt n of every model runs
        together), with cross-level refinement of the models no policy satisfied."""
        queue = [(m, 0) for m in models]  # (model, refinements so far)
        history: dict[str, list] = {}
        while queue:
            units, meta = [], []
            for m, depth in queue:
                key = model_key(m)
                ctxs = history.setdefault(key, [])
                pt_name, skill = skill_of(m, self.skills)
                n = len(ctxs)
                policy = self.lm.sample_policy(PolicyRequest(self.ts, m, skill, pt_name, tuple(ctxs)))
                if policy is None:
                    rng = random.Random(derive_seed(self.cfg.seed, key, n))
                    policy = self.policy_types[pt_name].sample(skill, rng, tuple(ctxs))
                units.append(CheckUnit(m, policy, self.cfg.n_starts, derive_seed(self.cfg.seed, "check", key, n),
                                       self.wants_images))
                meta.append((m, depth, key, n, policy))
            results = self._timed("sampling", self.runner.run, units)
            systematic = self._confirm(meta, results, history)
            queue = []
            for (m, depth, key, n, policy), ctx in zip(meta, results):
                explained = _missing_precondition(m, ctx) if ctx.outcomes and ctx.rate < 1.0 else []
                refused = _refusals(ctx)
                ok = (bool(ctx.outcomes) and ctx.rate >= self.cfg.min_rate and key not in systematic and not explained
                      and not refused)
                if explained and ctx.rate >= self.cfg.min_rate:
                    self.say("sampling", f"{m.name}: its failures are the starts without "
                             f"{', '.join(map(str, explained))}: a missing precondition, not accepted")
                elif refused and ctx.rate >= self.cfg.min_rate:
                    self.say("sampling", f"{m.name}: the policy refused before moving in a start the model "
                             f"allows ({refused[0]}): not accepted")
                if key in systematic:
                    ctx = systematic[key]  # the check and its confirmation together, for the refinement
                res.attempts.append(Attempt(m.name, n + 1, policy, ctx.rate, ok, ctx))
                history[key].append(ctx)
                self.say("sampling", f"{m.name} attempt {n + 1}: " + (
                    f"could not run ({ctx.failure})" if ctx.failure else
                    f"consistent in {ctx.consistent_starts}/{len(ctx.outcomes)} starts" + ("" if ok else " - inconsistent")))
                if ctx.failure:  # a worker that kept crashing, or plugin code that raised: no retry helps
                    res.unrun[m.name] = ctx.failure
                if ok:
                    actions[m.name] = GroundedAction(m, policy, ctx.rate)
                    res.checks[m.name] = ctx
                elif n + 1 < self.cfg.n_max and ctx.outcomes and not ctx.failure:
                    queue.append((m, depth))
                else:
                    failed[key] = (f"the check could not run: {ctx.failure}" if ctx.failure else
                                   "no start satisfies its preconditions" if not ctx.outcomes else
                                   f"no policy consistent in {self.cfg.n_max} attempts")
                    if depth < self.cfg.max_refinements and ctx.outcomes:
                        for refined in self._refine(m, history[key], plans, res):
                            if model_key(refined) not in failed and model_key(refined) not in history:
                                self._inherited[model_key(refined)] = _bearing_on(
                                    refined, [o for c in history[key] for o in c.outcomes], self.ts)
                                self.origin[refined.name] = self.origin.get(m.name, m.name)
                                queue.append((refined, depth + 1))

    def _confirm(self, meta, results, history: dict[str, list]) -> dict[str, Any]:
        """Checks passed with failures concentrated on one argument's object (every start with it
        inconsistent, some start with another object consistent) are run again with those arguments:
        a failure that repeats (at most one of ``CONFIRM_STARTS`` consistent) is the action's, not
        chance (two arms cannot put the big box down on a table only one of them reaches), and the
        check is not accepted; the refinement then sees both. The starts of the model's earlier
        attempts count too: a check that passes because its five starts missed the table where every
        earlier attempt failed is confirmed there. Returns model key -> the merged context."""
        units, owners = [], []
        for (m, _depth, key, n, policy), ctx in zip(meta, results):
            if not ctx.outcomes or ctx.failure or ctx.rate < self.cfg.min_rate:
                continue
            earlier = [o for c in history.get(key, ()) for o in c.outcomes] + self._inherited.get(key, [])
            if ctx.rate >= 1.0 and all(o.consistent for o in earlier):
                continue
            suspects = _suspect_arguments(ctx.model_copy(update={"outcomes": earlier + ctx.outcomes}))
            if suspects:
                units.append(CheckUnit(m, policy, CONFIRM_STARTS, derive_seed(self.cfg.seed, "confirm", key, n),
                                       self.wants_images, tuple(suspects) * (4 * CONFIRM_STARTS)))
                owners.append((key, m, ctx))
        if not units:
            return {}
        out = {}
        for (key, m, ctx), again in zip(owners, self._timed("sampling", self.runner.run, units)):
            if again.outcomes and not again.failure and again.consistent_starts * CONFIRM_STARTS <= len(again.outcomes):
                self.say("sampling", f"{m.name}: the failures with {', '.join(map(str, sorted(set(again.outcomes[0].args))))} "
                         f"repeat ({again.consistent_starts}/{len(again.outcomes)} consistent): not accepted")
                out[key] = ctx.model_copy(update={"outcomes": ctx.outcomes + again.outcomes,
                                                  "consistent_starts": ctx.consistent_starts + again.consistent_starts})
        return out

    def _refine(self, m: ActionSchema, ctxs, plans, res: GroundingResult) -> list[ActionSchema]:
        pt_name, skill = skill_of(m, self.skills)
        relevant = {g: r.context for g, r in plans.items() if m.name in _actions_in(r)} or \
                   {g: r.context for g, r in plans.items()}
        req = RefinementRequest(self.ts, m, tuple(self.pool.values()), tuple(ctxs), relevant, skill, self.runner.run)
        reply = self._timed("refinement", self.lm.refine_model, req)
        res.refinement_cycles += 1
        if reply is None or (isinstance(reply, (list, tuple)) and not reply):
            self.say("refinement", f"{m.name}: no refinement found")
            return []
        # One corrected model keeps the name; several (specializations) keep theirs.
        several = isinstance(reply, (list, tuple))
        out = []
        for refined in (reply if several else [reply]):
            refined = replace(refined, name=refined.name if several else m.name,
                              description=refined.description or m.description)
            try:
                refined.validate(self.ts.vocabulary)
            except CabtoError as e:
                res.rejected.append({"model": m.name, "why": f"refinement: {e.message}"})
                continue
            why = _diff(m, refined) if refined.name == m.name else f"specialized as {refined.name}: {_diff(m, refined)}"
            res.refinements.append(Refinement(m.name, m.to_dict(), refined.to_dict(), why,
                                              ctxs[-1].to_text(max_starts=2) if ctxs else ""))
            self.say("refinement", f"{m.name}: {why}")
            out.append(refined)
        return out

    # -- the loop ------------------------------------------------------------------------

    def _feedback(self, failing: dict, failed: dict[str, str], res: GroundingResult) -> bool:
        """One feedback cycle (Eq. 3): the failing goals' planning contexts back to the proposer.
        ``False`` when nothing new came back (the reachable model space is exhausted)."""
        res.fc += 1
        self.say("proposal", f"feedback cycle {res.fc}: planning contexts of {', '.join(failing)}")
        new = self._timed("proposal", self.lm.propose_models, self._request(failing, self.pool.values()))
        if self._admit(new, self.pool, failed, res):
            return True
        res.exhausted = True
        self.say("proposal", "no new model: the reachable model space is exhausted")
        return False

    def validate(self, models: list[ActionSchema], others: tuple[ActionSchema, ...] = ()) -> GroundingResult:
        """Phases 2 and 3 alone (policy sampling with cross-level refinement) on ``models``, planned
        together with ``others``: what ``cabto bench`` uses to measure policy sampling and refinement."""
        res = GroundingResult(self.ts, BTSystem(), {})
        self.pool = {m.name: m for m in (*others, *models)}
        self.origin, self.proposed = {}, set(self.pool)
        actions: dict[str, GroundedAction] = {}
        plans = self._plan(self.pool)
        self._sample(list(models), res, actions, {}, plans)
        res.system = BTSystem(tuple(actions[n] for n in sorted(actions)))
        res.plans = plans
        return res

    def run(self) -> GroundingResult:
        t0 = time.perf_counter()
        res = GroundingResult(self.ts, BTSystem(), {})
        self.pool: dict[str, ActionSchema] = {}  # H_E
        self.origin: dict[str, str] = {}  # refined model -> the proposed model it came from
        self.proposed: set[str] = set()  # names in the latest proposal
        failed: dict[str, str] = {}  # explored and inconsistent: removed from H_U
        actions: dict[str, GroundedAction] = {}  # A
        self.say("proposal", f"proposing models from {len(self.skills)} skills")
        proposed = self._timed("proposal", self.lm.propose_models, self._request())
        self._admit(proposed, self.pool, failed, res)
        while True:
            while True:  # high-level model proposal
                plans = self._plan(self.pool)
                res.proposals.append({"models": len(self.pool), "solved": sum(r.solved for r in plans.values()),
                                      "feedback": res.fc})
                failing = _unsolvable(plans)
                if not failing or res.fc >= self.cfg.max_fc:
                    break
                if not self._feedback(failing, failed, res):
                    break
            if self.complete_proposals:  # actions whose model is no longer proposed go
                # (refined actions stay: their origin's name may change between proposals)
                actions = {n: a for n, a in actions.items() if n in self.proposed or n in self.origin}
            todo = [m for m in self.pool.values() if m.name not in actions or actions[m.name].model != m]
            todo = [m for m in todo if model_key(m) not in failed]
            before = set(actions)
            if todo:
                self._sample(todo, res, actions, failed, plans)
            self.pool = {n: a.model for n, a in actions.items()}  # prune H_E to the validated set
            plans = self._plan(self.pool)
            if all(r.solved for r in plans.values()) or res.exhausted or res.fc >= self.cfg.max_fc:
                break
            if set(actions) == before and not todo:
                break
            failing = _unsolvable(plans)
            if not failing or not self._feedback(failing, failed, res):
                break
        res.plans = plans
        # The models were checked with distinct objects for distinct parameters, and planned so:
        # say it in the models themselves, so that exported PDDL means the same to any planner.
        res.system = BTSystem(tuple(replace(actions[n], model=actions[n].model.with_distinct_parameters(self.ts.types))
                                    for n in sorted(actions)))
        res.phase_s = {k: round(v, 3) for k, v in self.timers.items()}
        res.phase_s["total"] = round(time.perf_counter() - t0, 3)
        return res


def _unsolvable(plans: dict[str, ExpansionResult]) -> dict:
    """The planning contexts of the goals proven unsolvable: what feedback asks the proposer to fix. A
    goal that only hit a planning limit is not among them (its atoms may all be supported: asking
    for models would be asking for what is there); the report says it reached the limit."""
    return {g: r.context for g, r in plans.items() if r.status is PlanningStatus.UNSOLVABLE}


def _actions_in(result: ExpansionResult) -> set[str]:
    from cabto.bt.nodes import Action, walk

    if result.tree is None:
        return set()
    return {n.action.schema for n in walk(result.tree) if isinstance(n, Action)}


def _diff(a: ActionSchema, b: ActionSchema) -> str:
    parts = []
    for label, x, y in (("pre", a.pre, b.pre), ("add", a.add, b.add), ("del", a.delete, b.delete)):
        plus, minus = sorted(y - x), sorted(x - y)
        if plus:
            parts.append(f"{label} +" + ", +".join(map(str, plus)))
        if minus:
            parts.append(f"{label} -" + ", -".join(map(str, minus)))
    return "; ".join(parts) or "unchanged"
