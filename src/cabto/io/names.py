"""One rule for the names a task set gives its objects, predicates, goals and itself: what every
output (PDDL, file names, BT.CPP XML) can write. Validation (:mod:`cabto.io.taskset`) and the PDDL
writer (:mod:`cabto.io.pddl.up_adapter`) both read it from here."""

from __future__ import annotations

from collections.abc import Iterable

from cabto.core.atoms import NAME_RE
from cabto.core.types import ROOT_TYPE

NAME_MAX = 100
NAME_RULE = (f"ASCII letters, digits, '_' or '-', starting with a letter, at most {NAME_MAX} characters; "
             "PDDL keywords are renamed on export (object -> object_)")

#: unified-planning's STRIPS keywords (its writer's ``GENERAL_PDDL_KEYWORDS``; a test checks that this
#: holds them all), written here so that validation need not import unified-planning.
STRIPS_KEYWORDS = frozenset({
    "action", "adl", "and", "conditional-effects", "constants", "contingent", "continuous-effects", "decrease",
    "define", "derived", "derived-predicates", "disjunctive-preconditions", "domain", "durative-actions", "effect",
    "either", "equality", "existential-preconditions", "exists", "fluents", "forall", "goal", "imply", "increase",
    "init", "maximize", "metric", "minimize", "negative-preconditions", "not", "number", "objects", "or",
    "parameters", "precondition", "predicates", "problem", "quantified-preconditions", "requirements",
    "scale-down", "scale-up", "strips", "time", "timed-initial-effects", "timed-initial-literals", "total-time",
    "types", "typing", "universal-preconditions", "when"})
#: Words the ``pddl`` package reserves beyond those (its ``ALL_SYMBOLS``; a test checks them too).
PDDL_PACKAGE_RESERVED = frozenset({"assign", "oneof", "total-cost"})
#: The names the PDDL writer renames (``and`` -> ``and_``); temporal words (``at``, ``over``) are not
#: among them: IPC domains use them as names.
KEYWORDS = STRIPS_KEYWORDS | PDDL_PACKAGE_RESERVED | {ROOT_TYPE}


def valid_name(name: str) -> bool:
    """Whether ``name`` may name an object, predicate, goal or task set (:data:`NAME_RULE`)."""
    return bool(NAME_RE.match(name)) and len(name) <= NAME_MAX


def pddl_name(name: str) -> str:
    """``name`` as a PDDL file writes it: a keyword gets a ``_``."""
    return name + "_" if name.lower() in KEYWORDS else name


def shown(name: str) -> str:
    """A name for a message (a long one cut)."""
    return repr(name) if len(name) <= 60 else repr(name[:40]) + f"... ({len(name)} characters)"


def twin(name: str, names: Iterable[str]) -> str | None:
    """The name among ``names`` that PDDL would write as ``name``: the same but for case, or a keyword
    and its renamed spelling (``or`` and ``or_``); None when there is none."""
    mine = {name.lower(), pddl_name(name).lower()}
    return next((x for x in names if x != name and {x.lower(), pddl_name(x).lower()} & mine), None)
