"""Reading a task set: what each object is and what each predicate means, in one typed value.

Everything physical cabto does rests on this step. :func:`read` computes a :class:`SceneReading`
once per task set; scene building, observation, the skill catalogue, proposers and reports use it
(through :mod:`cabto.scene.roles`, :mod:`cabto.scene.kinds` and :mod:`cabto.scene.orientation`,
which read it). Each decision carries its evidence and a :class:`Confidence`; what the reader is
unsure of is a :class:`Question` naming the line of YAML that settles it.

The reading is a named, ordered list of rules (:data:`PREDICATE_RULES`, :data:`KIND_RULES`), each
tested on its own. Structure comes before words, because it holds in any language and naming:

1. *Declarations win*: a predicate's ``role:`` and an object's ``kind:`` (the words are read for
   a declared role too, only to tell which argument is which where the declaration says not).
2. *Words propose*: each predicate's meaning, else its name read as words
   (:func:`cabto.scene.english.read_clause`: role, negation, which argument is the subject).
3. *Structure decides*: who holds things (the holders are the arms, and on the dual-arm platform
   there are two); which argument of a placing relation is *functional* (a thing rests on one
   support in every state the task set states, while a table bears many things: so the
   functional argument is what rests, whatever the words say); complementary pairs (two
   one-argument predicates never said together of one object, one trading places with the other
   between the initial state and a goal: the partner of "open" is "closed"); what the goals move.
   A relation the words cannot read but the structure can (the goals move things along it, one
   support each) is read as standing on, or lying in where its supports open and close.
4. *Kinds from roles*: an object that is held or moved is movable (a vessel where a fill level is
   said of it, a box where things are in it); one that opens and closes with things inside is a
   chest (a drawer where its words say so, an appliance where it is also switched); one switched
   only is a switch; one things stand on is a surface, or a place where an "empty" predicate is
   said of it or it takes one thing in every state beside others of its type.

Unknowns are loud: a goal predicate the reader cannot give a role, or an object something acts on
whose kind rests on nothing, is a blocking :class:`Question`, raised by :meth:`SceneReading.check`
before anything is built.
"""

from __future__ import annotations

from types import MappingProxyType

from cabto.core.tasks import TaskSet
from cabto.scene.reading.declarations import declared_roles, parse_role
from cabto.scene.reading.evidence import Evidence
from cabto.scene.reading.kinds import KIND_RULES, rule_arm_count, rule_kinds
from cabto.scene.reading.model import (ARITY_ROLES, PARTS, Confidence, ObjectReading, PredicateReading, Question,
                                      SceneReading)
from cabto.scene.reading.predicates import PREDICATE_RULES
from cabto.scene.reading.questions import rule_questions

__all__ = ["ARITY_ROLES", "KIND_RULES", "PARTS", "PREDICATE_RULES", "Confidence", "ObjectReading", "PredicateReading",
           "Question", "SceneReading", "attach", "declared_roles", "parse_role", "read", "read_fresh"]


def read(ts: TaskSet) -> SceneReading:
    """The reading of ``ts``, computed once per task set object and kept on it (a worker process
    reads its own from the task-set file it loads)."""
    got = ts.__dict__.get("_scene_reading")
    if got is not None:
        return got
    reading = read_fresh(ts)
    object.__setattr__(ts, "_scene_reading", reading)
    return reading


def read_fresh(ts: TaskSet) -> SceneReading:
    """The reading of ``ts``, computed now (not kept): items a second reader decided say so."""
    from cabto.scene.reading.second import relabel

    return relabel(ts, _read(ts))


def attach(ts: TaskSet, reading: SceneReading) -> TaskSet:
    """Give ``ts`` its reading (the canonical task set gets the reading of the one it came from)."""
    object.__setattr__(ts, "_scene_reading", reading)
    return ts


def _read(ts: TaskSet) -> SceneReading:
    from cabto.scene.kinds import check_declarations, declared_kinds  # beside the kinds (which import this)

    w = Evidence(ts, declared_kinds(ts), declared_roles(ts))
    for rule in PREDICATE_RULES:
        rule(w)
    rule_kinds(w)
    rule_arm_count(w)
    check_declarations(ts, w.declared_kinds, {n: r for n, p in w.preds.items() if (r := p.effective)},
                       frozenset(n for n, p in w.preds.items() if p.support_first and p.role in PARTS))
    rule_questions(w)
    preds = {p.name: w.preds.get(p.name) or PredicateReading(p.name, None) for p in ts.predicates}
    return SceneReading(ts.name, MappingProxyType(dict(w.kinds)), MappingProxyType(preds), tuple(w.questions))
