"""The offline model proposer: the default LM backend, with no network and no language model.

It proposes action models by running the skills of the installed policy
types in the simulator and learning from what they do (:mod:`cabto.lm.sam`):

1. *Discover*: every skill, for every typing of its arguments, from random
   starts (then from starts borrowed from typings already understood).
2. *Target the goals*: for each goal atom the initial state lacks and no
   learned effect produces, try skills whose arguments include its objects
   from starts where it is false.
3. *Generalize* each learned model from starts that satisfy its
   preconditions with fresh arguments (unreliable groups are dropped), and
   *drop one* precondition at a time to see whether the skill still has the
   same effect without it.

With planning-context feedback it targets the unsupported atoms and retests
the preconditions that block them under delete relaxation (all preconditions
when no atom is unsupported: the goal's atoms are reachable, only not
together); with execution-context feedback it
refines a model (:func:`refine`). It never reads a reference domain.
"""

from __future__ import annotations

from dataclasses import replace

from cabto.core.actions import ActionSchema
from cabto.core.atoms import Atom, parse_atom, parse_atoms
from cabto.errors import CabtoError
from cabto.lm.lifting import atom_key, lift
from cabto.lm.sam import Learner
from cabto.plugins.interfaces import LMBackend, ProposalRequest, RefinementRequest
from cabto.core.system import policy_call


class OfflineBackend(LMBackend):
    """Learns models from simulator interaction; refines them from execution contexts."""

    complete_proposals = True  # each proposal is everything learned so far

    def __init__(self, seed: int = 0, per_typing: int = 6):
        self.seed = seed
        self.per_typing = per_typing
        self.learner: Learner | None = None
        self.rounds = 0

    def _learner(self, request: ProposalRequest) -> Learner:
        if self.learner is None or self.learner.ts != request.taskset:
            pairs = [(request.policy_types.get(s.name, ""), s) for s in request.skills]
            self.learner = Learner(request.taskset, [(pt, s) for pt, s in pairs if pt], seed=self.seed)
        return self.learner

    def propose_models(self, request: ProposalRequest) -> list[ActionSchema]:
        if request.explore is None:
            raise CabtoError("the offline proposer learns models by running skills in a simulator; "
                             "the grounding loop must offer it 'explore'")
        lr = self._learner(request)
        explore = request.explore
        self.rounds += 1
        if not request.feedback:
            lr.discover(explore, self.per_typing)
            lr.generalize(explore)
            lr.discover(explore, self.per_typing)
            ts = request.taskset
            wanted = {a for _, g in ts.goals for a in g if a not in ts.init}
            lr.targeted(explore, [a for a in wanted if not _produced(lr, a)])
            lr.generalize(explore)
            lr.drop_one(explore)
            # the typings still without a model, from the states the models learned since produce
            # (taking a book out of the fridge needs one put in first): the domain is for other goals too
            lr.discover(explore, self.per_typing)
            lr.generalize(explore)
            lr.drop_one(explore)  # what that found is tested like the rest (no precondition by chance)
            lr.generalize(explore)
        else:
            unsupported = {parse_atom(a) for ctx in request.feedback.values() for a in ctx.unsupported}
            lr.targeted(explore, unsupported)
            lr.discover(explore, 2 * self.per_typing)
            lr.generalize(explore)
            # retest the preconditions that stand between the initial state and what the planner
            # lacks; when it lacks no atom (each is reachable, only not together), any may be
            if unsupported:
                lr.drop_one(explore, pairs=lr.blocking(unsupported))
            else:
                lr.drop_one(explore, atoms=lambda q: True)
            lr.generalize(explore)
        return lr.models()

    def sample_policy(self, request):
        return None  # the policy type's own sampler, guided by the execution contexts

    def refine_model(self, request: RefinementRequest) -> ActionSchema | None:
        return refine(request.model, request.execution, request.taskset)

    def stats(self) -> dict:
        lr = self.learner
        if lr is None:
            return {}
        return {"probes": lr.probes, "informative": lr.informative, "groups": len(lr.groups), "rounds": self.rounds,
                "skills": lr.tally.as_dict()}


def _produced(lr: Learner, atom: Atom) -> bool:
    return any(a.predicate == atom.predicate for g in lr.groups.values() for a in g.add)


def refine(model: ActionSchema, contexts, taskset=None) -> ActionSchema | None:
    """Cross-level refinement from execution contexts (the paper's Eq. 5, without a VLM).
    Preconditions are judged on the runs of the policies that did about as well as the best.

    - Some starts consistent, others not: a precondition is missing. Add
      start atoms greedily, each the one that most raises the share of
      consistent starts among those that satisfy it (keeping at least half of
      the consistent ones), until at least 80% of the remaining starts are
      consistent (a few flaky runs may stay).
    - No start consistent, but the runs that finished agree on one effect:
      the effect is wrong (an unverified add, a stale or missing delete).
      Take the observed effect.
    - Neither, and a parameter's type spans several declared types that all
      failed somewhere (a model merged across the left and the right arm):
      one model per declared type, each checked and refined on its own
      (:func:`_split_types`; needs ``taskset``).
    - Neither, but one argument's objects split the starts into reliably
      consistent and mostly not: one specialization per reliable object,
      with the object as a constant (:func:`_specialize`).
    Returns ``None`` when nothing explains the failures (a flaky policy).
    """
    params = [p.name for p in model.parameters]
    good, bad, effects = [], [], []
    # Preconditions are judged on the runs of the policies that did about as well as the best: a
    # badly tuned policy fails everywhere and would hide where the preconditions are too weak.
    top_rate = max((c.rate for c in contexts), default=0.0)
    judged = [c for c in contexts if c.rate >= top_rate - 0.25]
    for ctx in contexts:
        for o in ctx.outcomes:
            binding = dict(zip(o.args, params))
            start, final = parse_atoms(o.start), parse_atoms(o.final)
            lifted_start = lift(start, binding)
            if any(ctx is c for c in judged):
                (good if o.consistent else bad).append(lifted_start)
            up, down = final - start, start - final
            if o.error is None and all(x in binding for a in up | down for x in a.args):
                effects.append((lift(up, binding), lift(down, binding)))
    fixed = _never_happens(model, contexts)
    if fixed is not None:
        return fixed
    if good and bad:
        # Tighten the preconditions to where the policy is reliable: add, one at a time, the start
        # atom that most raises the share of consistent starts among those that keep it (it may give
        # up a few lucky successes: a right arm that sometimes reaches the left table).
        cands = sorted(frozenset().union(*good) - model.pre)
        chosen: set[Atom] = set()
        g, b = list(good), list(bad)
        for _ in range(3):
            best, best_key = None, (len(g) / (len(g) + len(b)), len(g))
            for a in cands:
                g2 = [x for x in g if a in x]
                b2 = [x for x in b if a in x]
                if len(g2) * 2 < len(good) or a in chosen:
                    continue
                key = (len(g2) / (len(g2) + len(b2)), len(g2))
                if key > best_key:
                    best, best_key = a, key
            if best is None:
                break
            chosen.add(best)
            g, b = [x for x in g if best in x], [x for x in b if best in x]
            if len(g) >= 9 * len(b):
                break
        if chosen and len(g) >= 4 * len(b):
            return replace(model, pre=model.pre | chosen)
        # a consistent start of a weaker policy still shows the object can work (its failures say little)
        shown = [o for c in contexts if not any(c is j for j in judged) for o in c.outcomes if o.consistent]
        return (_split_types(model, judged, taskset) if taskset is not None else None) or \
            _specialize(model, judged, shown)
    if not good and effects:
        votes: dict[tuple, int] = {}
        for e in effects:
            votes[e] = votes.get(e, 0) + 1
        (add, delete), n = max(sorted(votes.items(), key=lambda kv: (atom_key(kv[0][0]), atom_key(kv[0][1]))),
                               key=lambda kv: kv[1])
        if n * 2 > len(effects) and (add, delete - add) != (model.add, model.delete - model.add):
            return replace(model, add=add, delete=delete - add)
    return None


def _never_happens(model: ActionSchema, contexts) -> ActionSchema | None:
    """An add effect that no finished run ever produced, or a delete that no finished run ever made,
    though some run missed it: an unverified add or a stale delete. Dropped. (The starts where the
    model looked consistent had the added atom true already, or the deleted one false, so they do
    not tell a missing precondition from a wrong effect; the runs that finished do.)"""
    made_add: dict[Atom, int] = {a: 0 for a in model.add}
    made_del: dict[Atom, int] = {a: 0 for a in model.delete - model.add}
    missed_add = {a: 0 for a in made_add}
    kept_del = {a: 0 for a in made_del}
    finished = 0
    for ctx in contexts:
        for o in ctx.outcomes:
            if o.error is not None or len(o.args) != len(model.parameters):
                continue
            finished += 1
            binding = {p.name: x for p, x in zip(model.parameters, o.args)}
            start, final = parse_atoms(o.start), parse_atoms(o.final)
            for a in made_add:
                g = a.substitute(binding)
                if g in final and g not in start:
                    made_add[a] += 1
                elif g not in final:
                    missed_add[a] += 1
                    if o.consistent:  # the outcome says otherwise: no evidence to act on
                        made_add[a] += 1
            for a in made_del:
                g = a.substitute(binding)
                if g in start and g not in final:
                    made_del[a] += 1
                elif g in final:
                    kept_del[a] += 1
                    if o.consistent:
                        made_del[a] += 1
    if finished < 2:
        return None
    drop_add = {a for a in made_add if made_add[a] == 0 and missed_add[a] > 0}
    drop_del = {a for a in made_del if made_del[a] == 0 and kept_del[a] > 0}
    if not drop_add and not drop_del:
        return None
    return replace(model, add=model.add - drop_add, delete=model.delete - drop_del)


def _split_types(model: ActionSchema, contexts, taskset) -> list[ActionSchema] | None:
    """A parameter typed with a common supertype of several declared types, each of which failed in
    some start and succeeded in another: one model per declared type. The failures depend on more than
    the type (an arm at another arm's table), so each part goes on to its own check and refinement."""
    runs = [o for ctx in contexts for o in ctx.outcomes]
    type_of = {o.name: o.type for o in taskset.objects}
    for i, p in enumerate(model.parameters):
        by_type: dict[str, list[bool]] = {}
        for o in runs:
            by_type.setdefault(type_of.get(o.args[i], p.type), []).append(o.consistent)
        if len(by_type) < 2 or any(t == p.type for t in by_type):
            continue
        if all(any(oks) and not all(oks) for oks in by_type.values()):
            return [replace(model, name=f"{model.name}_{t}",
                            parameters=tuple(replace(q, type=t) if q.name == p.name else q for q in model.parameters))
                    for t in sorted(by_type)]
    return None


def _specialize(model: ActionSchema, contexts, shown=()) -> list[ActionSchema] | None:
    """When no atom tells the consistent starts from the others but an argument does (two arms can
    put the big box down only where both reach, and no predicate says where that is), specialize
    the model to the objects with which that argument was consistent (at least 80% of at least two
    starts), given some object with which it mostly failed: one model per object, the object a
    constant. ``shown``: consistent starts of weaker policies, counted for their objects too."""
    runs = [o for ctx in contexts for o in ctx.outcomes] + list(shown)
    best = None
    for i, _p in enumerate(model.parameters):
        by_obj: dict[str, list[bool]] = {}
        for o in runs:
            by_obj.setdefault(o.args[i], []).append(o.consistent)
        rate = {x: sum(oks) / len(oks) for x, oks in by_obj.items()}
        good = sorted(x for x, oks in by_obj.items() if rate[x] >= 0.8 and len(oks) >= 2)
        bad = [x for x in by_obj if rate[x] < 0.5]
        if good and bad:
            score = (sum(len(by_obj[x]) for x in good), -len(good))
            if best is None or score > best[0]:
                best = (score, i, good)
    if best is None:
        return None
    _, i, good = best
    name = model.parameters[i].name
    skill, call = policy_call(model)
    out = []
    for obj in good:
        binding = {name: obj}
        sub = lambda atoms, binding=binding: frozenset(a.substitute(binding) for a in atoms)  # noqa: E731
        params = tuple(q for q in model.parameters if q.name != name)
        desc = f"skill: {skill}({', '.join(binding.get(a, a) for a in call)})" if skill else model.description
        out.append(replace(model, name=f"{model.name}_{obj}", parameters=params, pre=sub(model.pre),
                           add=sub(model.add), delete=sub(model.delete), neg_pre=sub(model.neg_pre),
                           description=desc))
    return out

