"""What each object of a task set is physically (its kind), from the task set's reading.

A task set does not say that ``a`` is a cube or that ``place_a`` is a marked square; the kind is
read (:mod:`cabto.scene.reading`) from the roles the object plays in the initial state and goals
(what holds, what is held, what stands on what, what opens and is switched), then from its type,
name and description. The inference is general, not a table of the paper's task sets, so unseen
task sets get kinds too. Any simulator may build from it.
"""

from __future__ import annotations

import re

from cabto.core.tasks import TaskSet
from cabto.scene.kind import CHESTS, FIXTURES, MOVABLE, Kind
from cabto.scene.orientation import flip
from cabto.scene.reading import read

__all__ = ["CHESTS", "FIXTURES", "MOVABLE", "Kind", "classify", "declared_kinds", "explain_kinds", "plain_words"]

_WORD = re.compile(r"[a-z]+")


def plain_words(*texts: str) -> set[str]:
    """The lower-case words of ``texts`` (``big_box`` is two words)."""
    out: set[str] = set()
    for t in texts:
        out.update(_WORD.findall(t.lower().replace("_", " ")))
    return out


def declared_kinds(ts: TaskSet) -> dict[str, Kind]:
    """The kinds the task set declares (``kind:`` of an object, kept in ``scene: kinds:``)."""
    raw = ts.scene_dict().get("kinds") or {}
    return {str(n): Kind(k) for n, k in raw.items()}


def classify(ts: TaskSet) -> dict[str, Kind]:
    """Each object's physical kind (:attr:`SceneReading.kinds`)."""
    return read(ts).kinds


def explain_kinds(ts: TaskSet) -> dict[str, tuple[Kind, str]]:
    """Each object's kind and the evidence that decided it. A declared kind always wins; a
    declaration that an atom contradicts (a surface that is held) is an error naming both."""
    return {n: (o.kind, o.why) for n, o in read(ts).objects.items()}


#: What a declared kind cannot do: be held (``holding``), hold (``holder``), rest on or in something.
#: (A fixture may stand on a surface: the initial state's word for it is a scene constant.)
_CANNOT = {
    Kind.ARM: {"held"}, Kind.SURFACE: {"held"}, Kind.PLACE: {"held", "rests"},
    Kind.DOOR: {"held"}, Kind.DRAWER: {"held"}, Kind.APPLIANCE: {"held"}, Kind.SWITCH: {"held"},
    Kind.ITEM: {"holds"}, Kind.BOX: {"holds"}, Kind.VESSEL: {"holds"},
}


def check_declarations(ts: TaskSet, declared: dict[str, Kind], roles: dict[str, str],
                       support_first: frozenset[str]) -> None:
    """Raise an :class:`~cabto.errors.InputError` naming the object and the atom where a declared
    kind does what it cannot (a surface that is held, a place that rests on something)."""
    from cabto.errors import InputError

    if not declared:
        return
    names = {o.name for o in ts.objects}
    for n in declared:
        if n not in names:
            raise InputError(f"scene kinds: {n!r} is not an object of the task set", field=f"scene.kinds.{n}")
    atoms = set(ts.init).union(*(g for _, g in ts.goals))
    for own in sorted(atoms):
        a = next(iter(flip({own}, support_first)))  # the thing (the arm) first
        role = roles.get(a.predicate)
        uses: list[tuple[str, str]] = []
        if role == "holding" and a.args:
            uses.append((a.args[-1], "held"))
            if len(a.args) == 2:
                uses.append((a.args[0], "holds"))
        elif role in ("on", "in") and len(a.args) == 2:
            uses.append((a.args[0], "rests"))
        for name, use in uses:
            k = declared.get(name)
            if k is not None and use in _CANNOT.get(k, set()):
                verb = {"held": "is held", "holds": "holds something", "rests": "rests on or in something"}[use]
                raise InputError(f"object {name!r} is declared a {k.value}, but {own} says it {verb}",
                                 field=f"objects.{name}.kind")

