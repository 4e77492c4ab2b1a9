"""Learning action models from observed skill executions (SAM-style).

A transition of skill σ on arguments b is *informative* when the policy
finished without error, something changed, and every atom that changed
mentions only objects of b (the model is over the action's arguments; a
change elsewhere — a neighbour knocked over, an object taken from somewhere
other than the named place — is not explained by b). Its lifted form
replaces the objects of b by the skill's parameters.

Informative transitions are grouped by (skill, argument types, lifted
effect). For each group the preconditions are the lifted atoms common to all
its starts (Stern & Juba's SAM: safe — every precondition held in every
observed success), and the effect is the group's lifted change. One skill may
give several models: one per effect (pouring from a full or a half-full
bottle) and one per argument typing whose effect differs (picking from a
place frees it, picking from the table does not).

Groups are then merged across typings when their models are identical and no
other model of the skill covers the merged types with comparable
preconditions, and named after the skill. Nothing here knows a task set: it
sees predicates, objects, types, the skill catalogue and what the simulator reports.
"""

from __future__ import annotations

import itertools
import random
from collections import Counter
from dataclasses import dataclass, field
from collections.abc import Callable, Iterable, Sequence

from cabto.core.actions import ActionSchema
from cabto.core.atoms import Atom
from cabto.core.types import Parameter
from cabto.errors import CabtoError
from cabto.lm.bindings import spread_bindings
from cabto.lm.lifting import atom_key, bind_atoms, camel, lift, most_related
from cabto.lm.tally import SkillTally
from cabto.plugins.interfaces import Probe, Skill, Transition

Explore = Callable[[Sequence[Probe]], list[Transition]]

#: Informative transitions without an atom that it takes to drop it from the preconditions.
SLACK = 2
#: Argument tuples a typing offers probes at most (the first ones in a fixed order).
MAX_BINDINGS = 400


def _order(g: Group) -> tuple:
    return (g.skill, g.typing, atom_key(g.add), atom_key(g.delete))


@dataclass
class Group:
    """The informative transitions of one skill, typing and lifted effect."""

    policy_type: str
    skill: str
    typing: tuple[str, ...]
    add: frozenset[Atom]
    delete: frozenset[Atom]
    counts: dict = field(default_factory=dict)  # lifted start atom -> transitions whose start had it
    support: int = 0
    aimed: int = 0  # generalization probes aimed at this group
    hits: int = 0  # ... that reproduced its effect
    tested: dict = field(default_factory=dict)  # precondition atom -> times its necessity was probed

    def add_start(self, start: frozenset[Atom]) -> None:
        self.support += 1
        for a in start:
            self.counts[a] = self.counts.get(a, 0) + 1

    @property
    def pre(self) -> frozenset[Atom]:
        """The start atoms that at most ``SLACK - 1`` informative transitions lacked. SAM's
        intersection is ``SLACK == 1``; in physics one lucky success without an atom (a cup poured
        into from the edge of the other table) does not make it unnecessary, so it takes two."""
        return frozenset(a for a, c in self.counts.items() if self.support - c < SLACK)

    @property
    def key(self) -> tuple:
        return (self.skill, self.typing, self.add, self.delete)

    @property
    def reliable(self) -> bool:
        return self.aimed == 0 or self.hits * 3 >= self.aimed


class Learner:
    """Collects transitions and induces lifted action models from them."""

    def __init__(self, taskset, skills: Sequence[tuple[str, Skill]], seed: int = 0):
        self.ts = taskset
        self.skills = {s.name: (pt, s) for pt, s in skills}
        self.rng = random.Random(seed)
        self._seed = seed * 1_000_003
        self.type_of = {o.name: o.type for o in taskset.objects}
        self.groups: dict[tuple, Group] = {}
        self.changed_predicates: set[str] = set()
        self.seen: set[Atom] = set(taskset.init)  # atoms observed true in some state
        self._typings: dict[str, list[tuple[str, ...]]] = {}
        self._bindings: dict[tuple, list[tuple[str, ...]]] = {}
        self.probes = 0
        self.informative = 0
        self.uninformative = 0
        self.tally = SkillTally()  # what each skill's probes did (why a skill has no model, said)
        # Skill.reach: arm -> the surfaces it works at, per skill; and the predicate that says where
        # an arm stands (On(arm, table) in the initial state), which also says where things stand
        self._reach = {s.name: {arm: frozenset(ss) for arm, ss in getattr(s, "reach", ())} for _, s in skills}
        spans = {(arm, x) for r in self._reach.values() for arm, ss in r.items() for x in ss}
        stands = Counter(a.predicate for a in taskset.init if len(a.args) == 2 and tuple(a.args) in spans)
        self._stands_on = stands.most_common(1)[0][0] if stands else None
        self._located = {a.args[0]: a.args[1] for a in sorted(taskset.init)
                         if a.predicate == self._stands_on and len(a.args) == 2}
        self._needs = {s.name: tuple(getattr(s, "needs", ())) for _, s in skills}  # Skill.needs

    # -- the catalogue ---------------------------------------------------------------

    def params(self, skill: str) -> tuple[str, ...]:
        return tuple("?" + p.name.lstrip("?") for p in self.skills[skill][1].parameters)

    def typings(self, skill: str) -> list[tuple[str, ...]]:
        """Tuples of declared object types the skill's parameters can take (distinct objects)."""
        if skill in self._typings:
            return self._typings[skill]
        cols = []
        sk = self.skills[skill][1]
        allowed = getattr(sk, "objects", ())  # (a duck-typed plugin skill may lack it)
        for i, p in enumerate(sk.parameters):
            # the types of the objects the parameter can take, less those the scene rules out for it
            # (Skill.objects: a table is never picked up, an arm never poured from)
            cols.append(sorted({o.type for o in self.ts.objects if self.ts.types.is_subtype(o.type, p.type)
                                and (i >= len(allowed) or not allowed[i]
                                     or any(self.type_of.get(x) == o.type for x in allowed[i]))}))
        out = []
        for combo in itertools.product(*cols):
            if self.bindings(combo, limit=1):
                out.append(combo)
        self._typings[skill] = out
        return out

    def bindings(self, typing: tuple[str, ...], limit: int = MAX_BINDINGS,
                 containing: Iterable[str] = ()) -> list[tuple[str, ...]]:
        """Up to ``limit`` tuples of distinct objects of ``typing`` (that include ``containing``), in a
        fixed order. Where there are more, a sample spread over all of them (:func:`spread_bindings`),
        not the first ones: the first 400 triples of 18 untyped objects all start with one of two
        objects, and a pick whose first argument must be a ball was never tried on one. Cached: every
        probe draws its arguments from these lists."""
        key = (typing, min(limit, MAX_BINDINGS), tuple(sorted(set(containing))))
        if key not in self._bindings:
            pools = [sorted(o for o, t in self.type_of.items() if t == ty) for ty in typing]
            self._bindings[key] = spread_bindings(pools, key[1], set(containing), repr(key))
        return self._bindings[key]

    # -- observing ------------------------------------------------------------------

    def _probe(self, skill: str, args, required=frozenset(), forbidden=frozenset()) -> Probe:
        self._seed += 1
        required = frozenset(required) | self._within_reach(skill, args, required, forbidden)
        return Probe(self.skills[skill][0], skill, tuple(args), required, frozenset(forbidden), self._seed)

    def _needed(self, skill: str, args) -> frozenset[Atom]:
        """What the skill refuses without (Skill.needs) on ``args``, less what is ill-typed there."""
        return (r := bind_atoms(self._needs.get(skill, ()), self.params(skill), args)) - {
            a for a, _ in self.ts.vocabulary.invalid_atoms(r)}

    def _arm_span(self, skill: str, args) -> frozenset[str] | None:
        """The surfaces every arm among ``args`` works at (Skill.reach); None when no arm is limited."""
        reach = self._reach.get(skill) or {}
        spans = [reach[a] for a in args if a in reach]
        return frozenset.intersection(*spans) if spans else None

    def _within_reach(self, skill: str, args, required, forbidden) -> frozenset[Atom]:
        """Where the start puts the probe's objects that nothing else places: on a surface the acting
        arms work at (where the object stood initially, if that is one). A probe of an arm on what
        stands at another arm's table only shows the policy refusing."""
        span = self._arm_span(skill, args)
        if not span or self._stands_on is None:
            return frozenset()
        named = {x for a in set(required) | set(forbidden) for x in a.args}
        out = set()
        for x in args:
            where = self._located.get(x)
            if x in named or where is None or x in self._reach.get(skill, {}) or x in span:
                continue
            there = where if where in span else self._surface_in(span, where)
            if there is not None:
                out.add(Atom(self._stands_on, (x, there)))
        return frozenset(out)

    def _surface_in(self, span: frozenset[str], instead_of: str) -> str | None:
        """A random surface of ``span`` of the type of ``instead_of`` (None if there is none)."""
        choices = sorted(s for s in span if self.ts.types.is_subtype(self.type_of.get(s, ""),
                                                                    self.type_of.get(instead_of, "")))
        return self.rng.choice(choices) if choices else None

    def _relocated(self, skill: str, args, state: frozenset[Atom]) -> frozenset[Atom]:
        """``state`` (a plausible whole state) with the probe's objects that stand at another arm's
        table moved to one the acting arms work at."""
        span = self._arm_span(skill, args)
        if not span or self._stands_on is None or not args:
            return state
        moved = set(state)
        for a in state:
            x = a.args[0] if a.predicate == self._stands_on and len(a.args) == 2 else None
            if x not in args or x in self._reach.get(skill, {}) or a.args[1] in span:
                continue
            there = self._surface_in(span, a.args[1])
            if there is not None:
                moved.discard(a)
                moved.add(Atom(self._stands_on, (x, there)))
        return frozenset(moved)

    def _reachable_args(self, skill: str, pool: list[tuple[str, ...]]) -> list[tuple[str, ...]]:
        """The bindings whose surfaces the acting arms work at (all of them if none is)."""
        reach = self._reach.get(skill)
        if not reach:
            return pool
        every = frozenset().union(*reach.values())
        ok = [b for b in pool if (span := self._arm_span(skill, b)) is None
              or all(x in span for x in b if x in every)]
        return ok or pool

    def lifted(self, t: Transition) -> tuple[frozenset, frozenset, frozenset] | None:
        """(pre-state, add, delete) of an informative transition, lifted; ``None`` otherwise."""
        if not t.succeeded or t.before is None or t.after is None:
            return None
        args = t.probe.args
        up, down = t.after - t.before, t.before - t.after
        if any(x not in args for a in up | down for x in a.args):
            return None
        binding = dict(zip(args, self.params(t.probe.skill)))
        return lift(t.before, binding), lift(up, binding), lift(down, binding)

    def observe(self, transitions: Iterable[Transition], aimed: dict[int, tuple] | None = None) -> None:
        for t in transitions:
            self.probes += 1
            self.tally.record(t.probe.skill, t.before, t.after)
            if t.before is not None and t.after is not None:
                self.changed_predicates.update(a.predicate for a in t.before ^ t.after)
                self.seen |= t.before | t.after
            got = self.lifted(t)
            target = (aimed or {}).get(t.probe.seed)
            if target in self.groups and not self._can_show(self.groups[target], t):
                target = None  # its effect held already (a lid asked to open that was open): no test of it
            if got is None:
                self.uninformative += t.before is not None
                if target in self.groups and t.before is not None:  # a probe that found no start
                    self.groups[target].aimed += 1                   # says nothing of the group
                continue
            self.informative += 1
            (pre, add, delete), typing = got, tuple(self.type_of[a] for a in t.probe.args)
            key = (t.probe.skill, typing, add, delete)
            g = self.groups.get(key)
            if g is None:
                g = self.groups[key] = Group(t.probe.policy_type, t.probe.skill, typing, add, delete)
            g.add_start(pre)
            if target in self.groups:
                self.groups[target].aimed += 1
                self.groups[target].hits += target == key

    def _can_show(self, g: Group, t: Transition) -> bool:
        """Whether a run from ``t``'s start could show group ``g``'s effect: none of its adds held
        there already and all of its deletes did. A STRIPS start cannot ask that an atom be false,
        so a start drawn for "open the lid" may find it open; that it then stays open says nothing
        of whether the skill opens lids."""
        if t.before is None:
            return True
        params, args = self.params(t.probe.skill), t.probe.args
        return not bind_atoms(g.add, params, args) & t.before and bind_atoms(g.delete, params, args) <= t.before

    def run(self, explore: Explore, probes: list[Probe], aimed: dict[int, tuple] | None = None) -> int:
        if probes:
            self.observe(explore(probes), aimed)
        return len(probes)

    # -- exploration strategies -------------------------------------------------------

    def _static_ok(self, atoms: Iterable[Atom]) -> bool:
        """Atoms of predicates never seen to change must hold initially, or have been seen in a start
        the simulator arranged (an empty bottle, drawn for a pick before any pour was learned):
        others cannot be arranged."""
        return all(a in self.seen for a in atoms if a.predicate not in self.changed_predicates)

    def _args(self, skill: str, typing, pre=frozenset(), containing: Iterable[str] = ()) -> tuple[str, ...] | None:
        """Random arguments of ``typing`` under which the static atoms of ``pre`` hold, preferring
        arguments under which every atom of ``pre`` has been seen true in some state."""
        pool = self._reachable_args(skill, self.bindings(typing, containing=containing))
        ps = self.params(skill)
        ok = [b for b in pool if self._static_ok(bind_atoms(pre, ps, b))]
        seen = [b for b in ok if bind_atoms(pre, ps, b) <= self.seen]
        return self.rng.choice(seen or ok) if ok else None

    def _requirements(self, skill: str, args) -> list[frozenset[Atom]]:
        """Starts worth trying ``skill`` on ``args`` from, borrowed from what is known: the
        preconditions of the skill's groups for other typings, and the states that other skills'
        groups produce on overlapping objects (holding something is what a pick leaves behind)."""
        out = []
        ps = self.params(skill)
        for g in sorted(self.groups.values(), key=_order):
            if not g.reliable:
                continue
            closest = []
            if g.skill == skill:
                cands = [bind_atoms(g.pre, ps, args)]
            else:
                gps = self.params(g.skill)
                pool = [b for b in self.bindings(g.typing) if set(b) & set(args)]
                self.rng.shuffle(pool)
                post = (g.pre - g.delete) | g.add
                cands = [bind_atoms(post, gps, b) for b in pool[:3]]
                closest = self._closest_posts(g, args)
            for req in cands + closest:
                if req not in out and (req <= self.seen or req in closest) and self._static_ok(req) \
                        and not self.ts.vocabulary.invalid_atoms(req):
                    out.append(req)
        return out

    def _closest_posts(self, g, args, n: int = 3) -> list[frozenset[Atom]]:
        """What group ``g`` makes of a seen state under the bindings that share the most objects with
        ``args`` (up to ``n``, all sharing as many as the first plausible one), completed with the
        initial atoms of the objects of ``args`` the binding leaves out: the very item a pick left
        held and the other arm's hand empty as it began, for a handover. Among a dozen items the
        random bindings above rarely hold the item a probe names; and what a reliable group makes
        of a state seen before is plausible, though never seen itself."""
        gps = self.params(g.skill)
        post = (g.pre - g.delete) | g.add
        pool = sorted({b for x in set(args) for b in self.bindings(g.typing, containing=(x,))},
                      key=lambda b: (-len(set(b) & set(args)), b))
        out, most = [], None
        for b in pool:
            k = len(set(b) & set(args))
            if most is not None and k < most:
                break
            if bind_atoms(g.pre, gps, b) <= self.seen:
                out.append(bind_atoms(post, gps, b) | self._as_initially(args, b))
                most = k
                if len(out) == n:
                    break
        return out

    def _as_initially(self, args, borrowed) -> frozenset[Atom]:
        """The initial-state atoms among ``args`` about the objects a borrowed binding leaves out: the
        arm a pick did not use has its hand empty, as at the start (a handover needs both)."""
        others = set(args) - set(borrowed)
        return frozenset(a for a in self.ts.init if a.args and set(a.args) <= set(args) and set(a.args) & others)

    def walk_states(self, n: int, max_len: int = 3) -> list[frozenset[Atom]]:
        """``n`` states reached from the initial state by short random walks with the models learned so
        far: where the task set's objects plausibly are (the initial state is realizable by definition)."""
        from cabto.planning.instantiate import instantiate as ground_problem

        actions = []
        models = self.models()
        if models:
            try:
                actions = list(ground_problem(self.ts.domain(models), self.ts.tasks()[0], distinct=True).actions)
            except CabtoError:
                actions = []
        out = []
        for _ in range(n):
            state = self.ts.init
            for _ in range(self.rng.randint(0, max_len)):
                ok = [a for a in actions if a.applicable(state)]
                if not ok:
                    break
                state = self.rng.choice(ok).apply(state)
            out.append(state)
        return out

    def _changed_for(self, walks: list[frozenset[Atom]], args) -> list[frozenset[Atom]]:
        """The walk states in which something about ``args`` differs from the initial state, if any:
        a skill that does nothing from the initial state (closing what is closed) may from there."""
        objs = set(args or ())
        moved = [w for w in walks if any(objs & set(a.args) for a in w ^ self.ts.init)]
        return moved or walks

    def discover(self, explore: Explore, per_typing: int = 6) -> int:
        """Every skill typing that has no group yet, from four kinds of start in turn: the initial
        state or one a short walk with the learned models reaches from it, random, the preconditions
        of the skill's groups for other typings, and states other skills produce."""
        probes = []
        walks = self.walk_states(8)
        for skill in sorted(self.skills):
            for typing in self.typings(skill):
                if any(g.skill == skill and g.typing == typing for g in self.groups.values()):
                    continue
                same = [g for g in sorted(self.groups.values(), key=_order)
                        if g.skill == skill and g.reliable]
                for i in range(per_typing):
                    req: frozenset[Atom] = frozenset()
                    if i % 4 == 0:
                        args = self._args(skill, typing)
                        req = self._relocated(skill, args, self.rng.choice(self._changed_for(walks, args)))
                    elif i % 4 == 1 and same:
                        g = self.rng.choice(same)
                        args = self._args(skill, typing, g.pre)
                        if args is None:
                            continue
                        # what of them applies here (Stopped(?c) of a cold store is no state to arrange)
                        req = bind_atoms(g.pre, self.params(skill), args)
                        req -= {a for a, _ in self.ts.vocabulary.invalid_atoms(req)}
                    else:  # random (what the skill needs, if it says), or borrowed (with that, if any)
                        args = self._args(skill, typing)
                        need = self._needed(skill, args)
                        borrowed = most_related(args, self._requirements(skill, args)) if i % 4 == 3 else []
                        borrowed = [r for r in borrowed if need <= r] or borrowed
                        req = self.rng.choice(borrowed) if borrowed else need
                    probes.append(self._probe(skill, args, req))
        return self.run(explore, probes)

    def generalize(self, explore: Explore, target_support: int = 3, per_group: int = 3) -> int:
        """More starts satisfying a group's preconditions, with fresh arguments of its typing."""
        probes, aimed = [], {}
        for g in sorted(self.groups.values(), key=_order):
            if g.support >= target_support and g.aimed:
                continue
            for _ in range(per_group):
                args = self._args(g.skill, g.typing, g.pre)
                if args is None:
                    break
                pr = self._probe(g.skill, args, bind_atoms(g.pre, self.params(g.skill), args))
                aimed[pr.seed] = g.key
                probes.append(pr)
        return self.run(explore, probes, aimed)

    def blocking(self, wanted: Iterable[Atom]) -> set[tuple[tuple, Atom]]:
        """The (group, lifted precondition) pairs that stand between the initial state and ``wanted``
        under delete relaxation: walking back from each wanted atom through the groups that add it,
        the preconditions that cannot become true. A spurious precondition (a bottle that must be
        empty to be picked up) shows up here, as do the real ones on the way."""
        ground_actions = []  # (group, [(lifted, ground) precondition], ground adds)
        for g in sorted(self.groups.values(), key=_order):
            if not g.reliable:
                continue
            ps = self.params(g.skill)
            for b in self.bindings(g.typing):
                m = dict(zip(ps, b))
                ground_actions.append((g, [(q, q.substitute(m)) for q in sorted(g.pre)], bind_atoms(g.add, ps, b)))
        reach = set(self.ts.init)
        grew = True
        while grew:
            grew = False
            for _, pre, add in ground_actions:
                if all(q in reach for _, q in pre) and not add <= reach:
                    reach |= add
                    grew = True
        out: set[tuple[tuple, Atom]] = set()
        todo, seen = [a for a in wanted if a not in reach], set()
        while todo:
            u = todo.pop()
            if u in seen:
                continue
            seen.add(u)
            for g, pre, add in ground_actions:
                if u in add:
                    for lifted, q in pre:
                        if q not in reach:
                            out.add((g.key, lifted))
                            todo.append(q)
        return out

    def drop_one(self, explore: Explore, atoms: Callable[[Atom], bool] | None = None,
                 pairs: set[tuple[tuple, Atom]] = frozenset()) -> int:
        """For each precondition that could change, try the skill from a start where it does not hold:
        if the effect is the same, it stops being a precondition. An atom already tested is tested
        again only when ``atoms`` says so or ``pairs`` names it for its group."""
        probes = []
        for g in sorted(self.groups.values(), key=_order):
            if not g.reliable:
                continue
            pre = g.pre
            for q in sorted(pre):
                again = (atoms is not None and atoms(q)) or (g.key, q) in pairs
                if q in g.tested and not again:
                    continue
                g.tested[q] = g.tested.get(q, 0) + 1
                ps = self.params(g.skill)
                # an atom of a predicate never seen to change can be made false only where it is
                # false initially (a bottle drawn empty once, for a pick that needs no empty bottle)
                static = q.predicate not in self.changed_predicates
                for _ in range(SLACK + 1):  # one more than it takes: a run that spills has another effect
                    args = self._args(g.skill, g.typing, pre)
                    if args is not None and not (static and bind_atoms({q}, ps, args) <= self.ts.init):
                        probes.append(self._probe(g.skill, args, bind_atoms(pre - {q}, ps, args), bind_atoms({q}, ps, args)))
        return self.run(explore, probes)

    def targeted(self, explore: Explore, wanted: Iterable[Atom], per_atom: int = 4) -> int:
        """Look for skills that make ``wanted`` (ground atoms the planner lacks) true: starts where the
        atom is false, arguments that include its objects."""
        probes = []
        for u in sorted(set(wanted)):
            for skill in sorted(self.skills):
                for typing in self.typings(skill):
                    if not self.bindings(typing, limit=1, containing=u.args):
                        continue
                    for i in range(per_atom):
                        args = self._args(skill, typing, containing=u.args)
                        borrowed = [r - {u} for r in self._requirements(skill, args)] if i % 3 else []
                        req = self.rng.choice(borrowed) if borrowed else self._needed(skill, args) - {u}
                        probes.append(self._probe(skill, args, req, {u}))
        return self.run(explore, probes)

    # -- models -----------------------------------------------------------------------

    def _schema(self, name: str, g_skill: str, types: tuple[str, ...], pre, add, delete) -> ActionSchema:
        pt = self.skills[g_skill][0]
        params = tuple(Parameter(p, t) for p, t in zip(self.params(g_skill), types))
        return ActionSchema(name, params, frozenset(pre), frozenset(add), frozenset(delete - add),
                            description=f"skill: {g_skill} [policy type {pt}]")

    def _lca(self, types: Iterable[str]) -> str:
        common = None
        for t in types:
            anc = self.ts.types.ancestors(t)
            common = list(anc) if common is None else [a for a in common if a in anc]
        return common[0]

    def _valid(self, s: ActionSchema) -> bool:
        try:
            s.validate(self.ts.vocabulary)
        except CabtoError:
            return False
        return True

    def models(self) -> list[ActionSchema]:
        """The learned models: reliable groups, merged across typings where that is safe, named."""
        out: list[ActionSchema] = []
        for skill in sorted(self.skills):
            groups = [g for g in self.groups.values() if g.skill == skill and g.reliable]
            structs: dict[tuple, list[tuple[str, ...]]] = {}
            for g in groups:
                structs.setdefault((g.pre, g.add, g.delete), []).append(g.typing)
            chosen: list[tuple[tuple, tuple[str, ...]]] = []
            for struct, typings in sorted(structs.items(), key=lambda kv: tuple(map(atom_key, kv[0]))):
                merged = tuple(self._lca(col) for col in zip(*typings))
                covered = [(s, t) for s, ts in structs.items() if s != struct for t in ts
                           if all(self.ts.types.is_subtype(a, b) for a, b in zip(t, merged))]
                clash = any(s[0] <= struct[0] or struct[0] <= s[0] for s, _ in covered)
                if len(typings) > 1 and not clash and self._valid(self._schema("M", skill, merged, *struct)):
                    chosen.append((struct, merged))
                else:
                    chosen += [(struct, t) for t in sorted(typings)]
            out += self._name(skill, self._undominated(chosen))
        return out

    def _undominated(self, chosen: list[tuple[tuple, tuple[str, ...]]]) -> list[tuple[tuple, tuple[str, ...]]]:
        """Drop a model when another with the same effect covers its types and needs less."""
        keep = []
        for i, ((pre, add, delete), types) in enumerate(chosen):
            dominated = any(j != i and (a2, d2) == (add, delete) and p2 <= pre and (p2 != pre or t2 != types)
                            and all(self.ts.types.is_subtype(a, b) for a, b in zip(types, t2))
                            for j, ((p2, a2, d2), t2) in enumerate(chosen))
            if not dominated:
                keep.append(chosen[i])
        return keep

    def _name(self, skill: str, chosen: list[tuple[tuple, tuple[str, ...]]]) -> list[ActionSchema]:
        base = camel(skill)
        if len(chosen) == 1:
            return [self._schema(base, skill, chosen[0][1], *chosen[0][0])]
        declared = tuple(p.type for p in self.skills[skill][1].parameters)
        varying = [i for i in range(len(declared)) if len({t[i] for _, t in chosen}) > 1]
        names = [base + "".join("_" + t[i] for i in varying) for _, t in chosen]
        for n in set(names):
            idx = [i for i, m in enumerate(names) if m == n]
            if len(idx) < 2:
                continue
            for i in idx:  # tell them apart by a precondition predicate only this one has
                mine = {a.predicate for a in chosen[i][0][0]}
                others = set().union(*({a.predicate for a in chosen[j][0][0]} for j in idx if j != i))
                only = sorted(mine - others)
                names[i] = f"{n}_{only[0]}" if only else n
            for k, i in enumerate(idx):
                if names.count(names[i]) > 1:
                    names[i] = f"{names[i]}_{k + 1}"
        return [self._schema(n, skill, t, *s) for n, (s, t) in zip(names, chosen)]
