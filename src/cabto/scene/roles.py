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
    "gripping": "holding", "grips": "holding", "gripped": "holding", "grabbing": "holding", "inhand": "holding",
    "running": "switchedon", "started": "switchedon", "stopped": "switchedoff",
    # the support or container first: Supports(desk, book) (cabto.scene.orientation swaps them)
    "pulledout": "open", "slidout": "open", "pushedin": "closed", "slidin": "closed",
    "supports": "on", "bears": "on", "holdsup": "on", "contains": "in", "houses": "in", "encloses": "in",
})

# When the name says nothing, the predicate's meaning may: first match wins, so "holds nothing"
# is tested before "holds", and "nothing ... on" before "on".
_MEANING_RULES = [
    (0, r"\b(holds|holding|carries|grasps) nothing\b|\b(gripper|hand|arm)s? (is|are) (empty|free)\b", "handempty"),
    # said of one object: empty, a hand's when the object holds things (predicate_roles)
    (1, r"\b(holds|holding|carries|grasps) nothing\b|\b(gripper|hand|arm)s? (is|are) (empty|free)\b", "empty"),
    (1, r"\bnothing (lies|stands|rests|sits|is) (on|in)\b|\b(vacant|unoccupied)\b", "empty"),
    # a vessel's levels, before "holds": "holds no water" is a level, not a grasp
    (1, r"\bhalf[ -]full\b|\bhalf[ -]filled\b", "halffull"),
    # "holds no cream", "contains no sand": empty, whatever it would hold (a vessel's level or a
    # container's contents; the object's kind tells which)
    (1, r"\b(holds|contains|has) no [a-z]+\b|\bis (empty|dry)\b", "empty"),
    (1, r"\b(is )?full( of| to the brim)?\b|\bbrimming\b", "full"),
    # the support or container as the subject ("the bin contains the card", "holds it inside")
    (2, r"\b(contains|houses|encloses)\b|\bholds\b[a-z ]*\binside\b", "in"),
    (2, r"\b(supports|bears|holds up)\b", "on"),
    (None, r"\b(holds|holding|is holding|grasps|grips|gripping|grabs|clutches|carries)\b", "holding"),
    (2, r"\b(lies|stands|rests|sits|is placed|is) (on|upon|at|atop)\b", "on"),
    (2, r"\b(inside|lies in|is in|contained in)\b", "in"),
    # a device's state: "is off" and "not running" before "runs" ("the centrifuge runs")
    (1, r"\b(switched|turned|powered) off\b|\bis off\b|\b(stopped|not running|does not run)\b", "switchedoff"),
    (1, r"\b(switched|turned|powered) on\b|\bis on\b|\b(runs|running|is started|spins|spinning)\b", "switchedon"),
    (1, r"\b(is )?open(ed)?\b|\b(pulled|slid|drawn) out\b", "open"),
    (1, r"\b(is )?(closed|shut)\b|\b(pushed|slid) in\b", "closed"),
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
