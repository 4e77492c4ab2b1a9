"""Binding a PDDL domain to a task set's vocabulary, and task sets made from PDDL problems."""

from __future__ import annotations

from dataclasses import replace

from cabto.core import ROOT_TYPE, ActionSchema, Atom, Domain, Parameter, Predicate, TaskSet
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
                      file: str | None = None, robot_state: bool = True) -> TaskSet:
    """A task set from a domain and its problems, which must share objects and init; named after
    the (first) problem. Predicates without a meaning get one generated from their names (the scene
    hint ``generated_meanings`` lists them); where no predicate says what a hand holds, cabto's own
    are added (:func:`cabto.scene.robot_state.with_robot_state`) unless ``robot_state`` is False."""
    from cabto.core import Platform
    from cabto.scene.robot_state import SPLIT, negations_as_goals, atoms_of_each_arm, with_empty_hands_stated, with_robot_state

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
    # one problem: named after it; several: after their domain
    default = _name_of(first.name, d.name) if len(model.tasks) == 1 else d.name
    ts = types_from_use(TaskSet(
        name or default, d.types, d.predicates, d.constants + first.objects, first.init,
        tuple((t.name, t.goal) for t in model.tasks), Platform(platform),
        f"Imported from PDDL domain {d.name!r}, problem{'s' if len(model.tasks) > 1 else ''} "
        f"{', '.join(repr(t.name) for t in model.tasks)}.",
    ).validate(), model.negative_goals)
    generated = [p.name for p in ts.predicates if not p.meaning]
    if generated:
        scene = {**ts.scene_dict(), "generated_meanings": generated}
        ts = replace(ts, predicates=tuple(replace(p, meaning=_generated_meaning(p)) if not p.meaning else p
                                          for p in ts.predicates), scene=scene)
    untyped = {(p.name, i) for p in d.predicates for i, q in enumerate(p.params) if q.type == ROOT_TYPE}
    if untyped:
        ts = movable_class(ts, untyped, model.negative_goals)
        ts = replace(ts, predicates=tuple(replace(p, meaning=_generated_meaning(p)) if p.name in generated else p
                                          for p in ts.predicates))
    ts = with_empty_hands_stated(with_robot_state(ts) if robot_state else ts)
    split = ts.scene_dict().get(SPLIT) or {}  # a robot made two arms: its negative goals too
    negatives = {g: atoms_of_each_arm(atoms, split) for g, atoms in model.negative_goals.items()}
    ts = synonyms_stated(unobserved_restatements(ts, negatives))
    return negations_as_goals(ts, negatives)


#: The scene hint that lists the predicates an import leaves unobserved (role: none).
RESTATEMENTS = "unobserved_restatements"


def unobserved_restatements(ts: TaskSet, negatives: dict[str, frozenset[Atom]] | None = None) -> TaskSet:
    """``ts`` with each predicate that no atom uses (of the initial state, the goals, or the
    negative goals ``negatives``) and that restates one an atom uses declared
    ``role: none`` (the scene hint ``unobserved_restatements`` maps each to the one it restates).

    A domain written for another system often declares a relation and its converse or its negation
    (``ontop`` and ``under``, ``open`` and ``closed``) while its problems state only one of them.
    Observed, the unused one holds wherever the used one says (``under(table, notebook)`` of every
    book on a table), yet the initial state never lists it: the models learned would need atoms no
    state the planner reaches contains, and nothing is grounded. A predicate is a restatement where
    the reader gives it the role, or the complement of the role, that a used predicate of the same
    arity has; one with a role of its own (``holding`` unused because the hands start empty, ``open``
    unused because everything starts closed) is kept, as are the predicates with a declared role.
    A relation whose every atom relates an arm (``nextto(agent, table)``, where an arm stands) is
    read as "on" but says nothing of where things rest, so it makes nothing a restatement.
    """
    from cabto.scene.english import COMPLEMENT
    from cabto.scene.kind import Kind
    from cabto.scene.reading import read

    atoms = set(ts.init).union(*(g for _, g in ts.goals), *(negatives or {}).values())
    declared = set(ts.scene_dict().get("roles") or {})
    r0 = read(ts)
    reading, kinds = r0.predicates, r0.kinds
    arity = {p.name: p.arity for p in ts.predicates}
    taken: dict[tuple[str | None, int], str] = {}  # (role, arity) -> the first used predicate of it
    for a in sorted(atoms):
        r = reading.get(a.predicate)
        if r is None or not r.role or (r.role in ("on", "in") and any(kinds.get(x) == Kind.ARM for x in a.args)):
            continue
        taken.setdefault((r.role, arity[a.predicate]), a.predicate)
    used = {a.predicate for a in atoms}
    restated = {}
    for p in ts.predicates:
        r = reading.get(p.name)
        if p.name in used or p.name in declared or r is None or not r.role:
            continue
        same = taken.get((r.role, p.arity)) or taken.get((COMPLEMENT.get(r.role), p.arity))
        if same:
            restated[p.name] = same
    if not restated:
        return ts
    scene = ts.scene_dict()
    scene["roles"] = {**(scene.get("roles") or {}), **{n: "none" for n in restated}}
    scene[RESTATEMENTS] = restated
    return replace(ts, scene=scene).validate()


def _generated_meaning(p: Predicate) -> str:
    """A meaning made of a predicate's name and argument types ("ontop (object, object)"), for a
    file that gives none; read like any other by the scene reader (cabto scene marks it generated)."""
    from cabto.scene.english import split_name

    args = f" ({', '.join(p.types)})" if p.types else ""
    return f"{split_name(p.name)}{args}"


def _name_of(problem: str, domain: str) -> str:
    """A task-set name from a problem's name (a valid name: letters, digits, '_' and '-')."""
    import re

    cleaned = re.sub(r"[^A-Za-z0-9_-]", "_", problem).strip("_-")
    return cleaned if cleaned and cleaned[0].isalpha() else domain


def types_from_use(ts: TaskSet, negatives: dict[str, frozenset[Atom]] | None = None) -> TaskSet:
    """``ts`` with each untyped predicate argument typed by the objects the atoms put there.

    A problem written for another system often declares its predicates untyped (``(ontop ?o1
    ?o2)``) although its objects are typed (``book_n_02_1 - book_n_02``). Untyped, every object may
    stand in every place: exploration stacks books on books and lays them on the floor, and a
    floor predicate is observed of every support. Each untyped argument gets the type of the
    objects the initial state and the goals put there: that type itself where they are all of one,
    else a new type declared their parent (``ontop_2`` over the table and the shelf types) where
    each of them is still a direct subtype of ``object`` and no other inferred type claims it,
    else ``object``. Predicates no atom uses stay as they are. The inferred types are ordinary
    types of the task set: the exported domain declares them.
    """
    from cabto.core import TypeHierarchy

    types_of = {o.name: o.type for o in ts.objects}
    atoms = set(ts.init).union(*(g for _, g in ts.goals), *(negatives or {}).values())
    parents = dict(ts.types.parents)
    claimed: dict[str, str] = {}
    new_preds = []
    changed = False
    for p in ts.predicates:
        params = list(p.params)
        for i, q in enumerate(params):
            if q.type != ROOT_TYPE:
                continue
            seen = sorted({types_of[a.args[i]] for a in atoms if a.predicate == p.name and len(a.args) == p.arity
                           and a.args[i] in types_of})
            if not seen or ROOT_TYPE in seen:
                continue
            if len(seen) == 1:
                params[i] = replace(q, type=seen[0])
                changed = True
                continue
            parent = f"{p.name}_{i + 1}"
            while parent in parents or parent == ROOT_TYPE:
                parent += "_"
            if all(parents.get(t, ROOT_TYPE) == ROOT_TYPE and t not in claimed for t in seen):
                parents[parent] = ROOT_TYPE
                for t in seen:
                    parents[t] = parent
                    claimed[t] = parent
                params[i] = replace(q, type=parent)
                changed = True
            elif len({claimed.get(t) for t in seen}) == 1 and claimed.get(seen[0]):
                params[i] = replace(q, type=claimed[seen[0]])  # the same group another argument made
                changed = True
        new_preds.append(replace(p, params=tuple(params)))
    if not changed:
        return ts
    order = [t for t, _ in ts.types.parents]
    hierarchy = TypeHierarchy(tuple((t, parents[t]) for t in [*[t for t in parents if t not in order], *order]))
    scene = ts.scene_dict()
    inferred = sorted(t for t in parents if t not in order)
    if inferred:
        scene["inferred_types"] = inferred
    return replace(ts, types=hierarchy, predicates=tuple(new_preds), scene=scene).validate()


def movable_class(ts: TaskSet, untyped: set[tuple[str, int]],
                  negatives: dict[str, frozenset[Atom]] | None = None) -> TaskSet:
    """``ts`` with the types of the things the robot moves gathered under one new parent type,
    ``movable``, where they are two or more types directly under ``object``.

    Typed by dictionary senses (``teddy_n_01``, ``sock_n_01``) and with untyped predicates, a
    problem has no type for what can be picked up: a learned pick of the teddy and the sock is lifted
    to ``object``, which the crib and the floor are too, and its check then tries to pick up the
    crib. The scene's reading says which objects move (items, boxes, vessels); a top-level type all
    of whose objects move goes under ``movable`` (where one type covers them all already, that type
    plays its part), and an argument the file left untyped (``untyped``:
    predicate, position) that the atoms fill only with movable things is typed ``movable``, however
    few they are: ``(inside ?o1 ?o2)`` said of one spoon means any movable thing, not spoons alone.
    The exported domain declares it."""
    from cabto.core import TypeHierarchy
    from cabto.scene.kind import MOVABLE
    from cabto.scene.reading import read

    reading = read(ts)
    kinds = reading.kinds
    parents = dict(ts.types.parents)
    objs = {o.name: o.type for o in ts.objects}
    atoms = set(ts.init).union(*(g for _, g in ts.goals), *(negatives or {}).values())
    # what opens, closes or switches is a fixture, even where only a negative goal says it (the
    # reading has not seen that goal yet: "not open(cabinet)" is added as a goal later)
    lids = {x for a in atoms if (r := reading.predicates.get(a.predicate)) is not None
            and r.role in ("open", "closed", "switchedon", "switchedoff") for x in a.args}
    groups = [t for t, parent in parents.items() if parent == ROOT_TYPE
              and (members := [n for n, ty in objs.items() if ts.types.is_subtype(ty, t)])
              and all(kinds.get(n) in MOVABLE and n not in lids for n in members)]
    if not groups:
        return ts
    if len(groups) == 1:  # one type covers what moves already (an inferred ontop_1, say): that one
        name, hierarchy = groups[0], ts.types
    else:
        name = "movable"
        while name in parents or name == ROOT_TYPE:
            name += "_"
        hierarchy = TypeHierarchy(((name, ROOT_TYPE), *((t, name if t in groups else parent)
                                                        for t, parent in ts.types.parents)))
    preds = []
    for p in ts.predicates:
        params = list(p.params)
        for i, q in enumerate(params):
            seen = {objs[a.args[i]] for a in atoms if a.predicate == p.name and len(a.args) == p.arity
                    and a.args[i] in objs}
            if (p.name, i) in untyped and seen and all(hierarchy.is_subtype(t, name) for t in seen):
                params[i] = replace(q, type=name)
        preds.append(replace(p, params=tuple(params)))
    scene = ts.scene_dict()
    if len(groups) > 1:
        scene["inferred_types"] = sorted([*scene.get("inferred_types", []), name])
    return replace(ts, types=hierarchy, predicates=tuple(preds), scene=scene).validate()


#: The scene hint that maps each predicate whose atoms an import stated to those they came from.
SYNONYMS = "stated_synonyms"


def synonyms_stated(ts: TaskSet) -> TaskSet:
    """``ts`` with the initial state's atoms of a place relation (``ontop``, ``inside``) restated in
    every predicate read as the same relation that only the goals use, where it fits them (the
    scene hint :data:`SYNONYMS` maps each such predicate to those its atoms came from).

    A problem may place things with one predicate and ask with another of the same meaning
    (``ontop`` in the initial state, ``laid_on`` in the goal). Observed, both hold wherever a thing
    rests on a table; the initial state said only the first, so a pick learned with both as
    preconditions applied in no state the planner reached."""
    from cabto.scene.kind import Kind
    from cabto.scene.reading import read

    r0 = read(ts)
    reading, kinds = r0.predicates, r0.kinds
    preds = {p.name: p for p in ts.predicates}
    same: dict[str, list[str]] = {}
    for p in ts.predicates:
        r = reading.get(p.name)
        if r is not None and r.role in ("on", "in") and not r.negated and p.arity == 2:
            same.setdefault(r.role, []).append(p.name)
    asked = {a.predicate for _, g in ts.goals for a in g} - {a.predicate for a in ts.init}
    added: set[Atom] = set()
    sources: dict[str, set[str]] = {}
    for a in sorted(ts.init):
        r = reading.get(a.predicate)
        if r is None or r.negated or r.role not in same or any(kinds.get(x) == Kind.ARM for x in a.args):
            continue
        flipped = reading[a.predicate].support_first
        for q in same[r.role]:
            if q == a.predicate or q not in asked:
                continue
            args = a.args[::-1] if flipped != reading[q].support_first else a.args
            b = Atom(q, args)
            if b not in ts.init and all(ts.types.is_subtype(t, prm.type) for t, prm in
                                        zip((next(o.type for o in ts.objects if o.name == x) for x in args), preds[q].params)):
                added.add(b)
                sources.setdefault(q, set()).add(a.predicate)
    if not added:
        return ts
    scene = {**ts.scene_dict(), SYNONYMS: {q: sorted(ps) for q, ps in sorted(sources.items())}}
    return replace(ts, init=ts.init | frozenset(added), scene=scene).validate()
