"""Binding a PDDL domain to a task set's vocabulary, and task sets made from PDDL problems."""

from __future__ import annotations

from cabto.core import ROOT_TYPE, ActionSchema, Atom, Domain, Parameter, TaskSet
from cabto.errors import CabtoError, InputError, ModelError
from cabto.io.pddl.reading import PDDLModel


def bind_to_taskset(domain: Domain, ts: TaskSet, file: str | None = None) -> Domain:
    """Rename a parsed domain's names to the task set's spelling and check it fits.

    PDDL names are case-insensitive (UP's reader lower-cases them), task-set
    names keep their case; predicates, types and constants are matched ignoring
    case. A predicate the task set does not declare, or declares with other
    argument types, is an error naming it.
    """
    types = {t.lower(): t for t in ts.types.names}
    types[ROOT_TYPE] = ROOT_TYPE
    preds = {p.name.lower(): p for p in ts.predicates}
    objs = {o.name.lower(): o for o in ts.objects}

    def ty(name: str, where: str) -> str:
        try:
            return types[name.lower()]
        except KeyError:
            raise ModelError(f"{where}: type {name!r} is not a type of task set {ts.name!r}", file=file) from None

    for t in domain.types.names:
        ty(t, "domain types")
    for p in domain.predicates:
        tp = preds.get(p.name.lower())
        if tp is None:
            raise ModelError(f"predicate {p.name!r} is not in the vocabulary of task set {ts.name!r}", file=file)
        mine = tuple(ty(t, f"predicate {p.name!r}") for t in p.types)
        if mine != tp.types:
            raise ModelError(
                f"predicate {p.name!r} has argument types ({', '.join(mine)}) in the domain "
                f"but ({', '.join(tp.types)}) in task set {ts.name!r}", file=file)

    def atom(a: Atom, where: str) -> Atom:
        args = []
        for x in a.args:
            if x.startswith("?"):
                args.append(x)
            elif x.lower() in objs:
                args.append(objs[x.lower()].name)
            else:
                raise ModelError(f"{where}: constant {x!r} is not an object of task set {ts.name!r}", file=file)
        return Atom(preds[a.predicate.lower()].name, tuple(args))

    schemas = []
    for s in domain.schemas:
        w = f"action {s.name!r}"
        schemas.append(ActionSchema(
            s.name,
            tuple(Parameter(p.name, ty(p.type, w)) for p in s.parameters),
            frozenset(atom(a, w) for a in s.pre),
            frozenset(atom(a, w) for a in s.add),
            frozenset(atom(a, w) for a in s.delete),
            frozenset(atom(a, w) for a in s.neg_pre),
            s.cost,
            s.description,
            s.distinct,
        ))
    bound = ts.domain(schemas, name=domain.name)
    try:
        return bound.validate()
    except CabtoError as e:
        raise e.located(file=file) from None


def taskset_from_pddl(model: PDDLModel, name: str | None = None, platform: str = "single-arm",
                      file: str | None = None) -> TaskSet:
    """A task set from a domain and its problems, which must share objects and init."""
    from cabto.core import Platform

    if not model.tasks:
        raise InputError("at least one problem file is needed to make a task set", file=file)
    first = model.tasks[0]
    for t in model.tasks[1:]:
        if set(t.objects) != set(first.objects):
            raise InputError(
                f"problems {first.name!r} and {t.name!r} have different objects; "
                "the goals of a task set share one set of objects and one initial state", file=file)
        if t.init != first.init:
            raise InputError(
                f"problems {first.name!r} and {t.name!r} have different initial states; "
                "the goals of a task set share one initial state", file=file)
    names = [t.name for t in model.tasks]
    if len(set(names)) != len(names):
        raise InputError("two problems have the same name; goal names must be distinct", file=file)
    d = model.domain
    ts = TaskSet(
        name or d.name, d.types, d.predicates, d.constants + first.objects, first.init,
        tuple((t.name, t.goal) for t in model.tasks), Platform(platform),
        f"Imported from PDDL domain {d.name!r}.",
    )
    return ts.validate()
