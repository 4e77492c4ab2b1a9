"""Writing PDDL: core domains and tasks to unified-planning problems, and through its writer to text."""

from __future__ import annotations

from collections import OrderedDict
from pathlib import Path
from typing import TYPE_CHECKING, Any
from collections.abc import Iterable

from cabto.core import ROOT_TYPE, Atom, Domain, Task
from cabto.io.pddl.up_adapter import declare_user_type, drop_object_self_subtype, rename_header, up_env, writer

if TYPE_CHECKING:  # pragma: no cover
    import unified_planning.model as upm


def to_up_problem(domain: Domain, task: Task | None = None) -> upm.Problem:
    """Build a unified-planning Problem for ``domain`` (and ``task`` if given)."""
    env = up_env()
    from unified_planning.model import Fluent, InstantaneousAction, Object as UPObject, Problem
    from unified_planning.model.metrics import MinimizeActionCosts

    tm = env.type_manager
    em = env.expression_manager
    typed = bool(domain.types.names)
    # In a typed domain that also uses `object` as an argument type, `object`
    # must be a real UP type above the declared ones; in an untyped domain it
    # is UP's flat `object`; otherwise top-level types have no father.
    root_used = any(p.type == ROOT_TYPE for pr in domain.predicates for p in pr.params) or any(
        p.type == ROOT_TYPE for s in domain.schemas for p in s.parameters) or any(
        o.type == ROOT_TYPE for o in domain.constants + (task.objects if task else ()))
    root = tm.UserType(ROOT_TYPE) if (root_used or not typed) else None
    utypes: dict[str, Any] = {ROOT_TYPE: root}

    def param_type(name: str) -> upm.Type:
        if name not in utypes:
            parent = domain.types.parent(name)
            # (parent is None only for the root type, which utypes holds from the start)
            utypes[name] = tm.UserType(name, param_type(parent) if parent != ROOT_TYPE else root)  # type: ignore[arg-type]
        return utypes[name]

    pb = Problem(task.name if task else domain.name, env)
    for t in domain.types.names:
        declare_user_type(pb, param_type(t))
    fluents: dict[str, upm.Fluent] = {}
    for p in domain.predicates:
        f = Fluent(p.name, tm.BoolType(), OrderedDict((prm.name.lstrip("?"), param_type(prm.type)) for prm in p.params), env)
        fluents[p.name] = f
        pb.add_fluent(f, default_initial_value=False)
    objects: dict[str, Any] = {}
    for o in domain.constants + (task.objects if task else ()):
        if o.name in objects:  # a task object that is also a domain constant is declared once
            continue
        objects[o.name] = UPObject(o.name, param_type(o.type), env)
        pb.add_object(objects[o.name])

    costs: dict[upm.Action, upm.FNode] = {}
    for s in domain.schemas:
        act = InstantaneousAction(s.name, OrderedDict((p.name.lstrip("?"), param_type(p.type)) for p in s.parameters), env)
        params = {"?" + p.name: p for p in act.parameters}

        def fx(a: Atom, params: dict[str, upm.Parameter] = params) -> upm.FNode:
            return fluents[a.predicate](*[params[x] if x.startswith("?") else objects[x] for x in a.args])

        for a in sorted(s.pre):
            act.add_precondition(fx(a))
        for a in sorted(s.neg_pre):
            act.add_precondition(em.Not(fx(a)))
        for x, y in sorted(s.distinct):
            act.add_precondition(em.Not(em.Equals(params[x], params[y])))
        for a in sorted(s.add):
            act.add_effect(fx(a), True)
        for a in sorted(s.delete):
            act.add_effect(fx(a), False)
        pb.add_action(act)
        costs[act] = em.Int(int(s.cost)) if float(s.cost).is_integer() else em.Real(s.cost)
    if domain.uses_costs:
        pb.add_quality_metric(MinimizeActionCosts(costs, environment=env))
    if task is not None:
        def gx(a: Atom) -> upm.FNode:
            return fluents[a.predicate](*[objects[x] for x in a.args])

        for a in sorted(task.init):
            pb.set_initial_value(gx(a), True)
        for a in sorted(task.goal):
            pb.add_goal(gx(a))
    return pb


def domain_to_pddl(domain: Domain) -> str:
    """PDDL domain text for ``domain``."""
    pb = to_up_problem(domain)
    text = writer(pb, domain).get_domain()
    text = drop_object_self_subtype(text)
    text = _ordered_constants(text, [o.name for o in domain.constants])
    return rename_header(text, "domain", domain.name, domain.name)


def _ordered_constants(text: str, order: list[str]) -> str:
    """The ``(:constants ...)`` block with each type's names in ``order`` (the domain's). UP's writer
    keeps a domain's constants in a set, so their order followed the process's string hashing and
    two runs of one grounding wrote different bytes. Written by hand: the writer has no option."""
    rank = {n.lower(): i for i, n in enumerate(order)}
    lines = text.split("\n")
    inside = False
    for i, line in enumerate(lines):
        if line.strip().startswith("(:constants"):
            inside = True
            continue
        if inside:
            if line.strip() == ")":
                break
            names, sep, typ = line.partition(" - ")
            if sep:
                indent = names[:len(names) - len(names.lstrip())]
                ordered = sorted(names.split(), key=lambda n: (rank.get(n.lower(), len(rank)), n))
                lines[i] = f"{indent}{' '.join(ordered)}{sep}{typ}"
    return "\n".join(lines)


def task_to_pddl(domain: Domain, task: Task) -> str:
    """PDDL problem text for ``task`` over ``domain``."""
    pb = to_up_problem(domain, task)
    text = writer(pb, domain).get_problem()
    return rename_header(text, "problem", task.name, domain.name)


def write_pddl(domain: Domain, tasks: Iterable[Task], out: str | Path, notes: Iterable[str] = ()) -> list[Path]:
    """Write ``out/domain.pddl`` and ``out/problems/<task>.pddl`` atomically; ``notes`` head the
    domain as comments (``; ...``: what cabto added to the user's vocabulary)."""
    from cabto.io.files import write_atomic

    out = Path(out)
    head = "".join(f"; {n}\n" for n in notes)
    written = [write_atomic(out / "domain.pddl", head + domain_to_pddl(domain))]
    for t in tasks:
        written.append(write_atomic(out / "problems" / f"{t.name}.pddl", task_to_pddl(domain, t)))
    return written
