"""Task-set files: the built-ins, the round trip, the JSON Schema, located errors."""

import json

import pytest

from cabto.core import Platform, parse_atom
from cabto.errors import InputError
from cabto.io.taskset import (
    builtin_taskset_dir, builtin_taskset_names, dump_taskset, load_taskset, parse_taskset,
    taskset_json_schema,
)

PAPER = {"cover", "blocks", "storage", "handover", "pour", "tidy_home", "cook_meal"}


def test_the_seven_paper_task_sets_are_built_in():
    assert set(builtin_taskset_names()) == PAPER


@pytest.mark.parametrize("name", sorted(PAPER))
def test_builtin_task_set_validates_and_round_trips(name):
    ts = load_taskset(builtin_taskset_dir() / f"{name}.yaml")
    assert ts.name == name
    assert len(ts.goals) == 3 and ts.goal_names == ("easy", "medium", "hard")
    assert all(o.description for o in ts.objects), "every object needs a description for LM prompts"
    assert all(p.meaning for p in ts.predicates), "every predicate needs a meaning"
    again = parse_taskset(dump_taskset(ts))
    assert again == ts
    assert [o.description for o in again.objects] == [o.description for o in ts.objects]
    assert again.scene_dict() == ts.scene_dict()


def test_platforms_match_the_paper():
    plat = {n: load_taskset(builtin_taskset_dir() / f"{n}.yaml").platform for n in PAPER}
    assert {n for n, p in plat.items() if p is Platform.SINGLE_ARM} == {"cover", "blocks"}
    assert {n for n, p in plat.items() if p is Platform.DUAL_ARM} == {"storage", "handover", "pour"}
    assert {n for n, p in plat.items() if p is Platform.MOBILE} == {"tidy_home", "cook_meal"}


def test_paper_facts_are_kept():
    ts = load_taskset(builtin_taskset_dir() / "pour.yaml")
    assert parse_atom("CanGrasp(left_franka, left_milk)") in ts.init
    assert ts.goal("hard") >= {parse_atom("IsHandEmpty(left_franka)"), parse_atom("On(right_milk, right_table)")}
    cm = load_taskset(builtin_taskset_dir() / "cook_meal.yaml")
    assert len(cm.goal("hard")) == 5


def test_json_schema_describes_the_format():
    schema = taskset_json_schema()
    json.dumps(schema)
    assert set(schema["required"]) >= {"name", "platform", "objects", "predicates", "init", "goals"}
    assert "description" in schema["properties"]["objects"]


MINI = """version: 1
name: mini
platform: single-arm
types: {item: object}
objects:
  a: item
predicates:
  IsHeld: {args: [item], meaning: held}
init: []
goals:
  g: ["IsHeld(a)"]
"""


def test_short_object_form_and_boolean_looking_names():
    ts = parse_taskset(MINI.replace("IsHeld", "On"))  # YAML 1.1 would read `On:` as true
    assert ts.predicates[0].name == "On"
    assert ts.objects[0].type == "item"


def test_errors_carry_file_line_and_field():
    text = MINI.replace('g: ["IsHeld(a)"]', 'g: ["IsHeld(b)"]')
    with pytest.raises(InputError) as e:
        parse_taskset(text, "mini.yaml")
    assert e.value.file == "mini.yaml" and e.value.line == 11 and e.value.field == "goals.g[0]"
    assert "unknown object 'b'" in e.value.format()
