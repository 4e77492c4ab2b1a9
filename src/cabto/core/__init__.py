"""The formal model of the paper: immutable, hashable value objects.

``core`` imports nothing else of cabto (the error types aside).
"""

from cabto.core.actions import ActionSchema, GroundAction
from cabto.core.atoms import Atom, format_atoms, parse_atom, parse_atoms
from cabto.core.system import BTSystem, GroundedAction, PolicyRef
from cabto.core.tasks import Domain, Platform, Task, TaskSet
from cabto.core.types import ROOT_TYPE, Object, Parameter, Predicate, TypeHierarchy, make_predicate
from cabto.core.vocabulary import Vocabulary

State = frozenset[Atom]

__all__ = [
    "ROOT_TYPE", "ActionSchema", "Atom", "BTSystem", "Domain", "GroundAction", "GroundedAction",
    "Object", "Parameter", "Platform", "PolicyRef", "Predicate", "State", "Task", "TaskSet",
    "TypeHierarchy", "Vocabulary", "format_atoms", "make_predicate", "parse_atom", "parse_atoms",
]
