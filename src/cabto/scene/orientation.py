"""Predicates whose arguments come the other way round: ``Supports(desk, book)``, ``Contains(bin, card)``.

The scene code reads an "on" or an "in" atom as (what rests, where it rests): ``On(book, desk)``.
A task set may say it the other way round. The predicate's meaning tells which: the object it
mentions first is its subject ("the book lies on the desk": the book rests; "the desk supports the
book": the desk is the support). Without types in the meaning, a verb or a name of support
(``Supports``, ``Contains``) says the support comes first.

Simulators, the skill catalogue and the scene's inference work on the *canonical* task set, those
predicates' arguments swapped (:func:`canonical`); atoms go back to the task set's own order where
they leave (a simulator's observe, reset and sample_state; ``Skill.needs``), so the rest of cabto,
and every file it writes, sees the task set's own order.
"""

from __future__ import annotations

import re
import weakref
from dataclasses import replace
from typing import Iterable

from cabto.core.atoms import Atom
from cabto.core.tasks import TaskSet
from cabto.core.types import Predicate
from cabto.scene.roles import predicate_roles

#: Verbs whose subject is the support or the container ("the desk supports the book").
SUPPORT_VERBS = re.compile(r"\b(supports|bears|holds up|carries\b[a-z ]*\bon top|contains|houses|encloses)\b"
                           r"|\bholds\b[a-z ]*\binside\b|\bhas\b[a-z ]*\b(on it|on top|inside|in it)\b")
#: Names of such predicates (compared without case, "_" and an "Is").
SUPPORT_NAMES = frozenset({"supports", "contains", "houses", "encloses", "bears", "holdsup", "carriesontop"})

_CANONICAL: weakref.WeakSet[TaskSet] = weakref.WeakSet()  # task sets this module made: already canonical


def _first_mentioned(p: Predicate) -> int | None:
    """Which argument's type the meaning names first (None if it names not both, or they are alike)."""
    meaning = (p.meaning or "").lower()
    names = [q.type.lower().replace("_", " ") for q in p.params]
    if len(set(names)) < 2:
        return None
    at = []
    for n in names:
        m = re.search(rf"\b{re.escape(n)}(e?s)?\b", meaning)
        if m is None:
            return None
        at.append(m.start())
    return 0 if at[0] < at[1] else 1


def reversed_predicates(ts: TaskSet) -> frozenset[str]:
    """The "on" and "in" predicates of ``ts`` whose first argument is the support or container."""
    if ts in _CANONICAL:
        return frozenset()
    roles = predicate_roles(ts)
    out = set()
    for p in ts.predicates:
        if p.arity != 2 or roles.get(p.name) not in ("on", "in"):
            continue
        name = p.name.lower().replace("_", "").replace("-", "")
        verb = SUPPORT_VERBS.search((p.meaning or "").lower()) is not None
        first = _first_mentioned(p)
        if first is None:
            backwards = verb or name in SUPPORT_NAMES or name[2:] in SUPPORT_NAMES and name.startswith("is")
        else:
            backwards = (first == 1) != verb  # the resting thing is the second argument
        if backwards:
            out.add(p.name)
    return frozenset(out)


def flip(atoms: Iterable[Atom], reverse: frozenset[str]) -> frozenset[Atom]:
    """``atoms`` with the arguments of the predicates of ``reverse`` swapped (its own inverse)."""
    return frozenset(Atom(a.predicate, a.args[::-1]) if a.predicate in reverse and len(a.args) == 2 else a
                     for a in atoms)


def canonical(ts: TaskSet) -> TaskSet:
    """``ts`` with the arguments of its reversed predicates swapped (in the predicates, the initial
    state and the goals); ``ts`` itself when it has none."""
    rev = reversed_predicates(ts)
    if not rev:
        return ts
    out = replace(ts, predicates=tuple(replace(p, params=p.params[::-1]) if p.name in rev else p
                                       for p in ts.predicates),
                  init=flip(ts.init, rev), goals=tuple((n, flip(g, rev)) for n, g in ts.goals))
    _CANONICAL.add(out)
    return out
