"""Algorithm 1 of the paper: naive BT grounding by exhaustive search (the baseline).

For every skill and every typing of its arguments, the valid condition nodes
C_P are the lifted atoms over its parameters; every model
h = (pre, add, del) with pre, add, del ⊆ C_P that passes the
domain-independent validity test (add ∩ del = ∅, and it changes something)
is checked for consistency with the skill's policy, and each consistent one
becomes an action. With n atoms there are 2^n · 3^n = 6^n valid models per
typing (pre any subset; each atom in add, in del, or neither), so the search is
exponential; ``max_models`` caps it and the result says honestly whether it
was exhausted or cut off. Consistency is checked exactly as in CABTO
(several sampled starts, the same rate threshold).
"""

from __future__ import annotations

import itertools
import random
import time
from dataclasses import dataclass, field

from cabto.core.actions import ActionSchema
from cabto.core.atoms import Atom
from cabto.core.system import BTSystem, GroundedAction
from cabto.core.types import Parameter
from cabto.grounding.loop import GroundingConfig, derive_seed, model_key, plan_goals
from cabto.grounding.runner import Runner
from cabto.grounding.work import CheckUnit
from cabto.lm.lifting import camel
from cabto.lm.sam import Learner


@dataclass
class NaiveResult:
    system: BTSystem
    space: int  # valid models in the whole space (the sum of 6^n)
    checked: int
    consistent: int
    exhausted: bool  # False when max_models cut the search off
    solved: list[str] = field(default_factory=list)
    goals: int = 0
    time_s: float = 0.0

    @property
    def complete(self) -> bool:
        return self.solved and len(self.solved) == self.goals


def condition_atoms(ts, params: tuple[Parameter, ...]) -> list[Atom]:
    """C_P for one skill typing: every predicate over distinct parameters whose types it accepts."""
    out = []
    for pred in ts.predicates:
        for combo in itertools.permutations(params, pred.arity):
            if all(ts.types.is_subtype(p.type, t) for p, t in zip(combo, pred.types)):
                out.append(Atom(pred.name, tuple(p.name for p in combo)))
    return sorted(out)


def _models(name: str, params, atoms: list[Atom]):
    n = len(atoms)
    for pre_bits in range(2 ** n):
        pre = frozenset(a for i, a in enumerate(atoms) if pre_bits >> i & 1)
        for effect in itertools.product((0, 1, 2), repeat=n):  # 0 untouched, 1 add, 2 del
            if not any(effect):
                continue
            add = frozenset(a for a, e in zip(atoms, effect) if e == 1)
            delete = frozenset(a for a, e in zip(atoms, effect) if e == 2)
            yield ActionSchema(name, params, pre, add, delete)


def naive_grounding(taskset, *, policy_types: dict, runner: Runner, config: GroundingConfig = GroundingConfig(),
                    max_models: int = 5000, batch: int = 256) -> NaiveResult:
    t0 = time.perf_counter()
    skills = [(pt_name, s) for pt_name, pt in policy_types.items() for s in pt.skills(taskset)]
    learner = Learner(taskset, skills)
    jobs = []
    space = 0
    for pt_name, skill in skills:
        for typing in learner.typings(skill.name):
            params = tuple(Parameter(p, t) for p, t in zip(learner.params(skill.name), typing))
            atoms = condition_atoms(taskset, params)
            space += space_size(len(atoms))
            name = camel(skill.name) + "".join("_" + t for t in typing)
            jobs.append((pt_name, skill, _models(name, params, atoms)))
    actions: dict[str, GroundedAction] = {}
    checked = consistent = 0
    streams = itertools.chain.from_iterable(((pt, s, m) for m in gen) for pt, s, gen in jobs)
    while checked < max_models:
        chunk = list(itertools.islice(streams, min(batch, max_models - checked)))
        if not chunk:
            break
        units = []
        for pt_name, skill, m in chunk:
            policy = policy_types[pt_name].sample(skill, random.Random(derive_seed(config.seed, model_key(m))))
            units.append(CheckUnit(m, policy, config.n_starts, derive_seed(config.seed, "check", model_key(m))))
        for (pt_name, skill, m), u, ctx in zip(chunk, units, runner.run(units)):
            checked += 1
            if ctx.outcomes and ctx.rate >= config.min_rate:
                consistent += 1
                named = ActionSchema(f"{m.name}_{consistent}", m.parameters, m.pre, m.add, m.delete,
                                     description=f"skill: {skill.name} [policy type {pt_name}]")
                actions[named.name] = GroundedAction(named, u.policy, ctx.rate)
    exhausted = next(streams, None) is None
    system = BTSystem(tuple(actions[n] for n in sorted(actions)))
    plans = plan_goals(taskset, system.schemas, config) if actions else {}
    return NaiveResult(system, space, checked, consistent, exhausted, [g for g, r in plans.items() if r.solved],
                       len(taskset.goals), round(time.perf_counter() - t0, 3))


def space_size(n_atoms: int) -> int:
    """Valid models over n condition atoms: 6^n minus the 2^n that change nothing."""
    return 6 ** n_atoms - 2 ** n_atoms
