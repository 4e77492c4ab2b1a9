"""A small reader of the English a task set's meanings, names and descriptions are written in.

A predicate's meaning is one short clause: "the gripper holds nothing", "casket open", "the
casket's hinged lid has been raised", "the shelf supports the jar", "the vial is held by the
claw", "the lamp is not switched on". This module reads such a clause into a :class:`Cue`: which
physical role it names (:data:`ROLES`), whether it says the opposite (negation: "not", "no",
"nothing", "without", "un-"), and, for a relation, whether its grammatical subject is what rests
or is held, or the support, container or holder. Which argument is the subject comes from where
each argument is mentioned (``mentions``), else from the order the arguments are written in.

It is not a parser. Nothing on the package registries reads a clause's roles and polarity and
stays light at start-up (spaCy and Stanza need models of hundreds of MB); lemminflect gives the
lemmas from tables in its wheel, and the few constructions a one-line meaning uses (a verb of
position with a preposition, a transitive verb active or passive, a state adjective, negation, a
quantifier "nothing"/"no X") are matched here against lemmas, with every word list in
:mod:`cabto.scene.lexicon`.
"""

from __future__ import annotations

from cabto.scene.english.clauses import read_clause
from cabto.scene.english.words import (COMPLEMENT, OTHER, ROLES, Clause, Cue, Token, lemmas, split_name, tokens,
                                       words)

__all__ = ["COMPLEMENT", "OTHER", "ROLES", "Clause", "Cue", "Token", "lemmas", "read_clause", "split_name", "tokens",
           "words"]
