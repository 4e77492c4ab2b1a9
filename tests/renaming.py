"""Task sets with every identifier replaced by an opaque token, for the tests that check that names
carry nothing the reader relies on.

:func:`rename` gives a copy of a task set whose objects, types, predicates and goals are called
``o1``, ``t1``, ``P1``, ``g1``..., keeping every meaning and description word for word (and the
scene hints, keyed by the new names); :func:`declared` gives a copy without meanings whose every
predicate declares its ``role:`` and every object its ``kind:``, as a reading found them.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from cabto.core.atoms import Atom
from cabto.core.tasks import TaskSet
from cabto.core.types import ROOT_TYPE, Object, Parameter, Predicate, TypeHierarchy


class Renaming:
    """old name -> new name, for objects, types, predicates and goals (each kind apart)."""

    def __init__(self, ts: TaskSet):
        self.objects = {o.name: f"o{i + 1}" for i, o in enumerate(ts.objects)}
        self.types = {t: f"t{i + 1}" for i, (t, _) in enumerate(ts.types.parents)}
        self.types[ROOT_TYPE] = ROOT_TYPE
        self.predicates = {p.name: f"P{i + 1}" for i, p in enumerate(ts.predicates)}
        self.goals = {g: f"g{i + 1}" for i, g in enumerate(ts.goal_names)}

    def atom(self, a: Atom) -> Atom:
        return Atom(self.predicates[a.predicate], tuple(self.objects.get(x, x) for x in a.args))

    def atoms(self, atoms) -> frozenset[Atom]:
        return frozenset(self.atom(a) for a in atoms)

    def scene(self, value: Any) -> Any:
        """Scene hints with object and predicate names (as keys or values) renamed."""
        names = {**self.objects, **self.predicates}
        if isinstance(value, dict):
            return {names.get(k, k): self.scene(v) for k, v in value.items()}
        if isinstance(value, (list, tuple)):
            return [self.scene(v) for v in value]
        if isinstance(value, str):
            return names.get(value, value)
        return value


def rename(ts: TaskSet) -> tuple[TaskSet, Renaming]:
    """``ts`` with opaque names for every identifier, meanings and descriptions kept."""
    m = Renaming(ts)
    types = TypeHierarchy(tuple((m.types[t], m.types[p]) for t, p in ts.types.parents))
    preds = tuple(Predicate(m.predicates[p.name], tuple(Parameter(q.name, m.types[q.type]) for q in p.params), p.meaning)
                  for p in ts.predicates)
    objects = tuple(Object(m.objects[o.name], m.types[o.type], o.description) for o in ts.objects)
    goals = tuple((m.goals[n], m.atoms(g)) for n, g in ts.goals)
    out = TaskSet(f"{ts.name}_renamed", types, preds, objects, m.atoms(ts.init), goals, ts.platform, ts.description,
                  m.scene(ts.scene_dict()))
    return out, m


def declared(ts: TaskSet) -> TaskSet:
    """``ts`` without meanings, every role and kind declared as :func:`cabto.scene.read` reads them."""
    from cabto.scene import read

    r = read(ts)
    arity = {p.name: p.arity for p in ts.predicates}
    scene = ts.scene_dict()
    scene["kinds"] = {n: o.kind.value for n, o in r.objects.items()}
    roles = {}
    for n, p in r.predicates.items():
        line = p.yaml_line(arity[n])[len("role: "):]
        if line.startswith("{"):
            role, parts = line.strip("{}").split(": ")
            line = {role: [x.strip() for x in parts.strip("[]").split(",")]}
        roles[n] = line
    scene["roles"] = roles
    return replace(ts, predicates=tuple(replace(p, meaning="") for p in ts.predicates), scene=scene)
