"""The scene of a task set, independent of any simulator: what each object is (its kind and
size) and what each predicate means physically (its role, and how atoms follow from the
physical facts). Simulators build their worlds from it; policy types build skill catalogues
from it."""

from cabto.scene.geometry import COLOURS, Geometry, declared_geometry
from cabto.scene.kinds import CHESTS, FIXTURES, MOVABLE, Kind, classify, declared_kinds, explain_kinds, plain_words
from cabto.scene.layout import arm_reach, arm_sides, fixture_arms, grounds, place_tables, scene_warnings, side_of, table_sides
from cabto.scene.reading import Confidence, ObjectReading, PredicateReading, Question, SceneReading, read
from cabto.scene.roles import ROLES, predicate_roles
from cabto.scene.semantics import Facts, Semantics
from cabto.scene.sizes import GRIPPER_OPENING, movable_size, movable_sizes, too_big_for_one_gripper

__all__ = ["CHESTS", "COLOURS", "FIXTURES", "Geometry", "declared_geometry", "GRIPPER_OPENING", "MOVABLE", "ROLES", "Facts",
           "arm_reach", "arm_sides", "fixture_arms", "grounds", "Kind", "Semantics", "classify", "declared_kinds", "explain_kinds",
           "movable_size", "movable_sizes", "place_tables", "predicate_roles", "scene_warnings", "side_of",
           "table_sides", "too_big_for_one_gripper", "plain_words", "Confidence", "ObjectReading", "PredicateReading",
           "Question", "SceneReading", "read"]
