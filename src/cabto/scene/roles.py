"""What a predicate means physically: its role ("on", "in", "holding", ...), from the task set's
reading (:mod:`cabto.scene.reading`: declarations, then words, then the structure of the atoms)."""

from __future__ import annotations

from cabto.core.tasks import TaskSet
from cabto.scene.english import ROLES
from cabto.scene.reading import read

__all__ = ["ROLES", "predicate_roles"]


def predicate_roles(ts: TaskSet) -> dict[str, str]:
    """Each predicate's observed role ("on", "in", "holding", ...), for those that have one; a
    negated predicate appears under its complement ("not open" is closed) where one exists."""
    return read(ts).roles
