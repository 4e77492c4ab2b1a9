"""What a predicate means physically: its role ("on", "in", "holding", ...), by name or meaning.

A predicate is recognized by its name (case and underscores ignored, an ``Is`` prefix optional,
common synonyms such as ``At`` or ``GripperFree``), else by keywords of its one-line meaning.
"""

from __future__ import annotations

import re

from cabto.core.tasks import TaskSet
from cabto.core.types import Predicate

ROLES = {
    "on": "on", "ontop": "on",
    "in": "in", "inside": "in",
    "holding": "holding", "holds": "holding", "grasping": "holding",
    "handempty": "handempty", "handisempty": "handempty", "gripperempty": "handempty", "armempty": "handempty",
    "clear": "clear",
    "empty": "empty",
    "full": "full",
    "open": "open", "opened": "open",
    "closed": "closed", "shut": "closed",
    "switchedon": "switchedon", "turnedon": "switchedon", "poweredon": "switchedon",
    "switchedoff": "switchedoff", "turnedoff": "switchedoff", "poweredoff": "switchedoff",
    "halffull": "halffull", "half": "halffull",
}


# Synonyms seen in task sets written by others (names compared without case, "_" and an "Is").
ROLES.update({
    "at": "on", "atop": "on", "standson": "on", "lieson": "on", "restson": "on",
    "within": "in", "containedin": "in",
    "grasped": "holding", "held": "holding", "carrying": "holding", "carries": "holding",
    "gripperfree": "handempty", "handfree": "handempty", "armfree": "handempty", "freehand": "handempty",
    "vacant": "empty", "unoccupied": "empty", "free": "empty",
    "brimming": "full", "filled": "full", "halffilled": "halffull",
})

# When the name says nothing, the predicate's meaning may: first match wins, so "holds nothing"
# is tested before "holds", and "nothing ... on" before "on".
_MEANING_RULES = [
    (0, r"\b(holds|holding|carries|grasps) nothing\b|\b(gripper|hand|arm)s? (is|are) (empty|free)\b", "handempty"),
    (1, r"\bnothing (lies|stands|rests|sits|is) (on|in)\b|\b(vacant|unoccupied)\b", "empty"),
    # a vessel's levels, before "holds": "holds no water" is a level, not a grasp
    (1, r"\bhalf[ -]full\b|\bhalf[ -]filled\b", "halffull"),
    # "holds no cream", "contains no sand": empty, whatever it would hold (a vessel's level or a
    # container's contents; the object's kind tells which)
    (1, r"\b(holds|contains|has) no [a-z]+\b|\bis (empty|dry)\b", "empty"),
    (1, r"\b(is )?full( of| to the brim)?\b|\bbrimming\b", "full"),
    (None, r"\b(holds|holding|is holding|grasps|carries)\b", "holding"),
    (2, r"\b(lies|stands|rests|sits|is placed|is) (on|upon|at|atop)\b", "on"),
    (2, r"\b(inside|lies in|is in|contained in)\b", "in"),
    (1, r"\bswitched on|turned on|powered on\b", "switchedon"),
    (1, r"\bswitched off|turned off|powered off\b", "switchedoff"),
    (1, r"\b(is )?open(ed)?\b", "open"),
    (1, r"\b(is )?(closed|shut)\b", "closed"),
]


_MEANING_RULES = [(arity, re.compile(pattern), role) for arity, pattern, role in _MEANING_RULES]


def role_of(pred: Predicate) -> str | None:
    """The physical role of a predicate, from its name, else from its one-line meaning."""
    n = pred.name.lower().replace("_", "").replace("-", "")
    if n.startswith("is") and n[2:] in ROLES:
        n = n[2:]
    if n in ROLES:
        return ROLES[n]
    meaning = (pred.meaning or "").lower()
    for arity, pattern, role in _MEANING_RULES:
        if (arity is None or pred.arity == arity) and pattern.search(meaning):
            return role
    return None


def predicate_roles(ts: TaskSet) -> dict[str, str]:
    """Each recognized predicate's physical role ("on", "in", "holding", ...), by name or meaning. An
    "empty" one without arguments, or about the holder of a two-argument holding predicate
    (``Free(manipulator)`` beside ``Grips(manipulator, thing)``), is the hand being empty."""
    out = {p.name: r for p in ts.predicates if (r := role_of(p)) is not None}
    holders = {p.params[0].type for p in ts.predicates if out.get(p.name) == "holding" and p.arity == 2}
    for p in ts.predicates:
        if out.get(p.name) == "empty" and (p.arity == 0 or p.arity == 1 and p.params[0].type in holders):
            out[p.name] = "handempty"  # ``Free()``: nothing but the hand can be empty without an argument
    return out


def arm_reach(ts: TaskSet, kinds: dict) -> dict[str, frozenset[str]]:
    """Each arm's surfaces: the ``scene: reach`` hint, else the surfaces ``On(arm, s)`` of the initial
    state names (the paper's convention: a robot stands at the table it works at) and those no arm
    stands at (a table between the arms is shared; another arm's table is not), else every surface.
    ``kinds``: object -> kind (its value or the :class:`~cabto.scene.kinds.Kind`)."""
    roles = predicate_roles(ts)
    kind = {n: getattr(k, "value", k) for n, k in kinds.items()}
    surfaces = frozenset(n for n, k in kind.items() if k == "surface")
    hints = ts.scene_dict().get("reach", {}) or {}
    arms = sorted(n for n, k in kind.items() if k == "arm")
    stands = {arm: frozenset(a.args[1] for a in ts.init if roles.get(a.predicate) == "on" and a.args[:1] == (arm,))
              for arm in arms}
    claimed = frozenset().union(*stands.values()) if stands else frozenset()
    # a surface standing on a claimed table (a board on it) belongs to that table's arm
    support = {a.args[0]: a.args[1] for a in ts.init if roles.get(a.predicate) == "on" and len(a.args) == 2
               and a.args[0] in surfaces and a.args[1] in surfaces}
    shared = frozenset(s for s in surfaces - claimed if support.get(s) not in claimed)
    out = {}
    for arm in arms:
        own = stands[arm] | {s for s in surfaces if support.get(s) in stands[arm]}
        out[arm] = frozenset(hints[arm]) if hints.get(arm) else (frozenset(own) | shared) if own else surfaces
    return out

