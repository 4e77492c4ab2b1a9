"""Grounding lifted schemas over a task's objects.

Type-respecting and pruned by delete-relaxed reachability: an action is kept
only if its preconditions can all become true when deletes are ignored.
Bindings are found by joining preconditions against the reachable facts
(a backtracking join), so untyped domains that encode types as static
predicates (IPC depot, logistics) do not enumerate every object tuple.
``benchmarks/bench_expansion.py`` compares this with unified-planning's grounder.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from collections.abc import Iterator

from cabto.core import ROOT_TYPE, ActionSchema, Atom, Domain, GroundAction, Object, Task



@dataclass(frozen=True)
class GroundProblem:
    """A task with its reachable ground actions, ready for planning."""

    task: Task
    actions: tuple[GroundAction, ...]
    reachable: frozenset[Atom]

    @cached_property
    def atoms(self) -> tuple[Atom, ...]:
        """Every atom that planning can meet: reachable facts and the goal, in a fixed order."""
        return tuple(sorted(self.reachable | self.task.goal | self.task.init))


def _objects_by_type(domain: Domain, objects: tuple[Object, ...]) -> dict[str, list[str]]:
    out: dict[str, list[str]] = {ROOT_TYPE: []}
    for t in domain.types.names:
        out[t] = []
    for o in sorted(objects, key=lambda o: o.name):
        for t in domain.types.ancestors(o.type):
            out.setdefault(t, []).append(o.name)
    return out


def _bindings(schema: ActionSchema, facts: dict[str, set[tuple[str, ...]]],
              objs: dict[str, list[str]], obj_type: dict[str, str], domain: Domain) -> Iterator[dict[str, str]]:
    ptype = {p.name: p.type for p in schema.parameters}
    pre = sorted(schema.pre, key=lambda a: (len(facts.get(a.predicate, ())), a))

    def fits(param: str, obj: str) -> bool:
        return domain.types.is_subtype(obj_type[obj], ptype[param])

    def rec(i: int, binding: dict[str, str]) -> Iterator[dict[str, str]]:
        if i == len(pre):
            free = [p.name for p in schema.parameters if p.name not in binding]
            yield from _free(free, 0, binding)
            return
        atom = pre[i]
        for args in facts.get(atom.predicate, ()):
            new = dict(binding)
            ok = True
            for x, v in zip(atom.args, args):
                if x.startswith("?"):
                    b = new.get(x)
                    if b is None:
                        if not fits(x, v):
                            ok = False
                            break
                        new[x] = v
                    elif b != v:
                        ok = False
                        break
                elif x != v:
                    ok = False
                    break
            if ok:
                yield from rec(i + 1, new)

    def _free(free: list[str], j: int, binding: dict[str, str]) -> Iterator[dict[str, str]]:
        if j == len(free):
            yield binding
            return
        for o in objs.get(ptype[free[j]], ()):
            b = dict(binding)
            b[free[j]] = o
            yield from _free(free, j + 1, b)

    yield from rec(0, {})


def instantiate(domain: Domain, task: Task, distinct: bool = False) -> GroundProblem:
    """All type-respecting ground actions whose preconditions are relaxed-reachable.

    ``distinct``: only bindings that give different parameters different objects. That is what the
    consistency check verifies (it never binds two parameters to one object), so the grounding loop,
    deployment and the bench plan with it: a two-arm action validated with two arms is never
    planned with one arm twice."""
    objects = tuple({o.name: o for o in domain.constants + task.objects}.values())
    objs = _objects_by_type(domain, objects)
    obj_type = {o.name: o.type for o in objects}
    reachable: set[Atom] = set(task.init)
    facts: dict[str, set[tuple[str, ...]]] = {}
    for a in reachable:
        facts.setdefault(a.predicate, set()).add(a.args)
    found: dict[tuple[str, tuple[str, ...]], GroundAction] = {}
    changed = True
    while changed:  # fixpoint of the delete relaxation
        changed = False
        for schema in domain.schemas:
            order = [p.name for p in schema.parameters]
            for b in list(_bindings(schema, facts, objs, obj_type, domain)):
                key = (schema.name, tuple(b[p] for p in order))
                if (distinct and len(set(key[1])) < len(key[1])) or not schema.binding_allowed(key[1]):
                    continue
                if key in found:
                    continue
                g = schema.ground(key[1])
                found[key] = g
                for atom in g.add:
                    if atom not in reachable:
                        reachable.add(atom)
                        facts.setdefault(atom.predicate, set()).add(atom.args)
                        changed = True
    actions = tuple(found[k] for k in sorted(found))
    return GroundProblem(task, actions, frozenset(reachable))


