"""cabto's learner as an action-model learner: IPC domains with opaque names, learned through the
symbolic world, compared with the true domain.

The field of action-model learning measures a learner on the standard planning domains: the true
domain generates the observations, the learned domain is compared with it. Here the true domain is
the example plugin's symbolic world (each skill is one of its actions, executing it applies the
action's PDDL semantics) and cabto's normal grounding loop (the offline proposer's sampling and
refinement) learns the models. :func:`opaque_world` renames the domain's predicates, actions, types,
objects and parameters to opaque tokens (``p3``, ``a1``, ``t2``, ``o12``, ``x1``), so no word can help;
the initial states and goals of a few of its problems (objects kept apart) form the task set, the
others are held out for planning. :func:`learn` runs the loop and records every execution;
:func:`same_up_to_renaming` says whether a learned domain is the true one.
"""

from __future__ import annotations

import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from collections.abc import Iterable, Sequence

from cabto.core import Atom, Domain, Task
from cabto.core.actions import ActionSchema
from cabto.core.tasks import TaskSet
from cabto.core.types import ROOT_TYPE, Object, Parameter, Predicate, TypeHierarchy


@dataclass(frozen=True)
class Renaming:
    """Old name -> opaque token, one map per kind of name."""

    predicates: dict[str, str]
    actions: dict[str, str]
    types: dict[str, str]

    def atom(self, a: Atom, objects: dict[str, str]) -> Atom:
        return Atom(self.predicates[a.predicate], tuple(objects.get(x, x) for x in a.args))


@dataclass(frozen=True)
class OpaqueWorld:
    """A planning domain and problems with every name replaced by a token."""

    name: str  # the source's name (for reports only: nothing below it carries a word)
    domain: Domain  # the true domain, renamed
    taskset: TaskSet  # the training problems' objects, initial states (side by side) and goals
    heldout: tuple[Task, ...]  # the other problems, renamed, to plan with a learned domain
    renaming: Renaming

    def write(self, folder: str | Path) -> tuple[Path, Path]:
        """The task-set file and the true domain's PDDL file, written to ``folder``."""
        from cabto.io.pddl import domain_to_pddl
        from cabto.io.taskset import save_taskset

        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        ts = save_taskset(self.taskset, folder / f"{self.taskset.name}.yaml")
        dom = folder / "world.pddl"
        dom.write_text(domain_to_pddl(self.domain))
        return ts, dom


def _problem_size(path: Path) -> tuple[int, str]:
    return (len(path.read_text()), path.name)


def problem_files(folder: str | Path) -> list[Path]:
    """The problem files of an IPC folder, smallest first."""
    return sorted((p for p in Path(folder).glob("*.pddl") if p.name != "domain.pddl"), key=_problem_size)


def opaque_world(folder: str | Path, train: int = 2, heldout: int = 3) -> OpaqueWorld:
    """The IPC domain in ``folder`` (``domain.pddl`` and problems) with opaque names: its ``train``
    smallest problems side by side form the task set (each problem's objects its own; one goal per
    problem), the next ``heldout`` ones are held out."""
    from cabto.io.pddl import load_pddl

    folder = Path(folder)
    files = problem_files(folder)
    if len(files) < train:
        raise ValueError(f"{folder}: {len(files)} problems, {train} needed to train")
    model = load_pddl(folder / "domain.pddl", files[:train + heldout])
    d = model.domain
    ren = Renaming({p.name: f"p{i + 1}" for i, p in enumerate(d.predicates)},
                   {s.name: f"a{i + 1}" for i, s in enumerate(d.schemas)},
                   {**{t: f"t{i + 1}" for i, (t, _) in enumerate(d.types.parents)}, ROOT_TYPE: ROOT_TYPE})
    consts = {o.name: f"c{i + 1}" for i, o in enumerate(d.constants)}
    declared = tuple((ren.types[t], ren.types[p]) for t, p in d.types.parents)
    if not declared:  # untyped: one type for everything, the same world (and files every reader takes)
        ren.types[ROOT_TYPE] = "t0"
        declared = (("t0", ROOT_TYPE),)
    types = TypeHierarchy(declared)
    preds = tuple(Predicate(ren.predicates[p.name], tuple(Parameter(f"?y{j + 1}", ren.types[q.type])
                                                          for j, q in enumerate(p.params)))
                  for p in d.predicates)
    schemas = []
    for s in d.schemas:
        pm = {p.name: f"?x{j + 1}" for j, p in enumerate(s.parameters)}
        names = {**consts, **pm}

        def atoms(xs: Iterable[Atom], names: dict[str, str] = names) -> frozenset[Atom]:
            return frozenset(ren.atom(a, names) for a in xs)

        schemas.append(ActionSchema(ren.actions[s.name], tuple(Parameter(pm[p.name], ren.types[p.type])
                                                               for p in s.parameters),
                                    atoms(s.pre), atoms(s.add), atoms(s.delete - s.add), atoms(s.neg_pre), s.cost,
                                    distinct=frozenset((pm[a], pm[b]) for a, b in s.distinct)))
    constants = tuple(Object(consts[o.name], ren.types[o.type]) for o in d.constants)
    domain = Domain("opaque", types, preds, tuple(schemas), constants)  # no word of the source, its name included
    tasks, count = [], len(constants)
    for i, t in enumerate(model.tasks):
        objs = {}
        for o in t.objects:
            count += 1
            objs[o.name] = f"o{count}"
        objs.update(consts)
        tasks.append(Task(f"prob{i + 1}", tuple(Object(objs[o.name], ren.types[o.type]) for o in t.objects),
                          frozenset(ren.atom(a, objs) for a in t.init), frozenset(ren.atom(a, objs) for a in t.goal)))
    training = tasks[:train]
    ts = TaskSet(domain.name, types, preds, constants + tuple(o for t in training for o in t.objects),
                 frozenset().union(*(t.init for t in training)),
                 tuple((f"g{i + 1}", t.goal) for i, t in enumerate(training))).validate()
    held = tuple(Task(t.name, constants + t.objects, t.init, t.goal) for t in tasks[train:])
    return OpaqueWorld(folder.name, domain, ts, held, ren)


# -- learning ---------------------------------------------------------------------------------------


@dataclass
class Learned:
    """What cabto's loop learned on an opaque world, and what it cost."""

    schemas: tuple[ActionSchema, ...]  # one per skill (the best-supported model where it has several)
    models: tuple[ActionSchema, ...]  # every model the loop ended with
    executions: int  # skill executions in the world (probes and consistency checks)
    traces: list[list[tuple[frozenset[Atom], tuple[str, tuple[str, ...]], frozenset[Atom] | None]]] = field(
        default_factory=list)  # every executed probe: (state, (skill, args), next state or None if refused)
    seconds: float = 0.0
    complete: bool = False


def learn(world: OpaqueWorld, seed: int = 0, per_typing: int = 6, **config) -> Learned:
    """Run cabto's grounding loop (the offline proposer: discovery, generalization, precondition
    tests, planning-context feedback and refinement) in the symbolic world of ``world``."""
    from cabto.grounding.executor import InProcessExecutor
    from cabto.grounding.loop import Cabto, GroundingConfig
    from cabto.grounding.runner import Runner
    from cabto.grounding.work import WorkerSpec
    from cabto.lm.offline import OfflineBackend
    from cabto.plugins import PluginRegistry
    from cabto.plugins.interfaces import Transition

    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="cabto-aml-") as tmp:
        ts_path, dom_path = world.write(tmp)
        reg = PluginRegistry()
        options = (("domain", str(dom_path)),)
        spec = WorkerSpec(str(ts_path), "symbolic", options, (("domain-action", options),), seed)
        traces: list = []
        with InProcessExecutor(spec) as ex:
            runner = Runner(ex, say=lambda kind, msg: None)
            plain_run = runner.run

            def recording_run(units):
                out = plain_run(units)
                for r in out:
                    if isinstance(r, Transition) and r.before is not None:
                        after = r.after if r.error is None else None
                        traces.append([(r.before, (r.probe.skill, r.probe.args), after)])
                return out

            runner.run = recording_run  # type: ignore[method-assign]
            lm = OfflineBackend(seed=seed, per_typing=per_typing)
            res = Cabto(world.taskset, lm=lm, runner=runner, config=GroundingConfig(seed=seed, **config),
                        policy_types={"domain-action": reg.create("policy", "domain-action", domain=str(dom_path))}).run()
            models = tuple(a.model for a in res.system.actions)
            skill_of = {a.model.name: a.policy.skill for a in res.system.actions}
    return Learned(one_per_skill(models, skill_of, world.domain), models, runner.sim_runs, traces,
                   time.perf_counter() - t0, res.complete)


def one_per_skill(models: Sequence[ActionSchema], skill_of: dict[str, str], truth: Domain) -> tuple[ActionSchema, ...]:
    """One model per skill, named after the skill: where the loop kept several (one per typing or
    effect), the most general one (types highest, fewest preconditions); a scorer matches operators by
    name, as a planning engineer would read the domain."""
    by_skill: dict[str, list[ActionSchema]] = {}
    for m in models:
        by_skill.setdefault(skill_of.get(m.name, m.name), []).append(m)
    depth = {t: len(truth.types.ancestors(t)) for t, _ in truth.types.parents}
    out = []
    for skill in sorted(by_skill):
        best = min(by_skill[skill], key=lambda m: (sum(depth.get(p.type, 0) for p in m.parameters), len(m.pre),
                                                    m.name))
        out.append(ActionSchema(skill, best.parameters, best.pre, best.add, best.delete, best.neg_pre, best.cost,
                                distinct=best.distinct))
    return tuple(out)


# -- comparing --------------------------------------------------------------------------------------


def _canonical(s: ActionSchema) -> tuple:
    pos = {p.name: f"#{i}" for i, p in enumerate(s.parameters)}

    def atoms(xs: Iterable[Atom]) -> tuple[str, ...]:
        return tuple(sorted(str(Atom(a.predicate, tuple(pos.get(x, x) for x in a.args))) for a in xs))

    return (tuple(p.type for p in s.parameters), atoms(s.pre), atoms(s.add), atoms(s.delete - s.add),
            atoms(s.neg_pre))


def model_differences(learned: Iterable[ActionSchema], truth: Domain) -> list[str]:
    """What keeps ``learned`` (models named after the true actions) from being the true domain up to
    the renaming of parameters; empty when it is the true domain."""
    got = {s.name: s for s in learned}
    out = []
    for s in truth.schemas:
        m = got.pop(s.name, None)
        if m is None:
            out.append(f"{s.name}: not learned")
            continue
        a, b = _canonical(m), _canonical(s)
        for part, x, y in zip(("types", "pre", "add", "delete", "neg_pre"), a, b):
            if x != y:
                out.append(f"{s.name} {part}: learned {', '.join(x) or '-'}; true {', '.join(y) or '-'}")
    out += [f"{n}: learned, not in the domain" for n in sorted(got)]
    return out


def same_up_to_renaming(learned: Iterable[ActionSchema], truth: Domain) -> bool:
    return not model_differences(learned, truth)


def solved_share(learned: Sequence[ActionSchema], world: OpaqueWorld, timeout: float = 60.0) -> tuple[int, int]:
    """(held-out problems solved, held-out problems): Fast Downward plans with the learned domain,
    and the plan must run in the true domain and reach the goal there."""
    from cabto.planning.compile import solve_classical
    from cabto.planning.guided import valid_plan

    if not world.heldout:
        return 0, 0
    ts = world.taskset
    dom = Domain(world.domain.name, ts.types, ts.predicates, tuple(learned), world.domain.constants)
    truth = world.domain.schema_map
    ok = 0
    for task in world.heldout:
        try:
            res = solve_classical(dom, task, timeout=timeout)
        except Exception:  # a learned domain the planner cannot take counts as unsolved
            continue
        if res.solved:
            plan = [truth[a.schema].ground(list(a.args)) for a in res.plan if a.schema in truth]
            ok += len(plan) == len(res.plan) and valid_plan(plan, task.init, task.goal)
    return ok, len(world.heldout)
