"""Relations whose arguments come the other way round: ``Supports(desk, book)``, ``Contains(bin,
card)``, ``HeldBy(vial, claw)``.

The scene code reads an "on" or an "in" atom as (what rests, where it rests): ``On(book, desk)``,
and a "holding" one as (arm, thing). A task set may say it the other way round; the reading
(:mod:`cabto.scene.reading`) tells which from the meaning's words (the subject of "the desk
supports the book" is the support), from the atoms (a thing rests on one support in every state,
a support bears many) and from declared kinds and roles.

Simulators, the skill catalogue and the scene's inference work on the *canonical* task set, those
relations' arguments swapped (:func:`canonical`); atoms go back to the task set's own order where
they leave (a simulator's observe, reset and sample_state; ``Skill.needs``), so the rest of cabto,
and every file it writes, sees the task set's own order.
"""

from __future__ import annotations

from dataclasses import replace
from collections.abc import Iterable

from cabto.core.atoms import Atom
from cabto.core.tasks import TaskSet
from cabto.scene.reading import attach, read


def reversed_predicates(ts: TaskSet) -> frozenset[str]:
    """The relations of ``ts`` whose arguments come the other way round (none in a canonical one)."""
    return read(ts).support_first


def flip(atoms: Iterable[Atom], reverse: frozenset[str]) -> frozenset[Atom]:
    """``atoms`` with the arguments of the predicates of ``reverse`` swapped (its own inverse)."""
    return frozenset(Atom(a.predicate, a.args[::-1]) if a.predicate in reverse and len(a.args) == 2 else a
                     for a in atoms)


def canonical(ts: TaskSet) -> TaskSet:
    """``ts`` with the arguments of its reversed relations swapped (in the predicates, their declared
    roles, the initial state and the goals); ``ts`` itself when it has none. The result carries the
    reading of ``ts`` turned round (and read again it gives the same: a copy of it is canonical too)."""
    reading = read(ts)
    rev = reading.support_first
    if not rev:
        return ts
    cached = ts.__dict__.get("_canonical")
    if cached is not None:
        return cached
    scene = ts.scene_dict()
    for n, value in (scene.get("roles") or {}).items():  # {on: [support, thing]} -> {on: [thing, support]}
        if n in rev and isinstance(value, dict):
            scene["roles"][n] = {k: list(v)[::-1] for k, v in value.items()}
    out = replace(ts, predicates=tuple(replace(p, params=p.params[::-1]) if p.name in rev else p
                                       for p in ts.predicates),
                  init=flip(ts.init, rev), goals=tuple((n, flip(g, rev)) for n, g in ts.goals), scene=scene)
    attach(out, reading.canonical())
    object.__setattr__(ts, "_canonical", out)
    return out
