"""Furniture standing on a floor, as problems written for other systems say it (``onfloor(cabinet,
floor)``, ``onfloor(agent, floor)``): the floor is the ground, what stands on it is laid out where
tables are, lids a state leaves out are shut, a chest like an opened one opens too, a chest is built
for what a goal adds to it, and the learner does not count against a model the starts that already
had its effect (issue 38)."""

from __future__ import annotations

import random
import textwrap
from dataclasses import replace

import pytest

from cabto.core.atoms import parse_atom, parse_atoms
from cabto.io.taskset import load_taskset, resolve_taskset_path
from cabto.scene import Kind, classify, grounds
from renaming import rename

#: A mobile robot in a workroom: a bench and a rack stand on the floor, a locker (opened) and a
#: second one of its type (shut: nothing says it is open), a crate on the floor that no goal moves.
WORKROOM = """\
version: 1
name: workroom
platform: mobile
types:
  thing: object
  robot: thing
  ground: thing
  bench: thing
  rack: thing
  locker: thing
  crate: thing
  tool: thing
objects:
  bot: {type: robot}
  ground_1: {type: ground}
  bench_1: {type: bench}
  rack_1: {type: rack}
  locker_1: {type: locker}
  locker_2: {type: locker}
  crate_1: {type: crate}
  awl: {type: tool}
  file: {type: tool}
  clamp: {type: tool}
  level: {type: tool}
predicates:
  Holding: {args: [robot, thing], role: holding}
  HandFree: {args: [robot], role: handempty}
  OnGround: {args: [thing, ground], role: on}
  Atop: {args: [tool, thing], role: on}
  Within: {args: [tool, thing], role: in}
  Ajar: {args: [locker], role: open}
  Beside: {args: [thing, thing], role: beside}
init: ["HandFree(bot)", "OnGround(bot, ground_1)", "OnGround(bench_1, ground_1)", "OnGround(rack_1, ground_1)",
       "OnGround(locker_1, ground_1)", "OnGround(locker_2, ground_1)", "OnGround(crate_1, ground_1)",
       "Ajar(locker_1)", "Beside(locker_1, bench_1)", "Beside(crate_1, rack_1)", "Atop(awl, bench_1)", "Atop(file, bench_1)",
       "Within(clamp, locker_1)", "OnGround(level, ground_1)"]
goals:
  stow: ["Within(awl, locker_1)", "Within(file, locker_1)", "Within(level, locker_1)", "Atop(clamp, rack_1)"]
  crate: ["Within(awl, crate_1)"]
"""


@pytest.fixture(scope="module")
def workroom(tmp_path_factory):
    path = tmp_path_factory.mktemp("workroom") / "workroom.yaml"
    path.write_text(WORKROOM)
    return load_taskset(path)


def test_a_floor_bearing_furniture_is_the_ground_and_a_board_on_a_table_is_not(workroom, tmp_path):
    assert grounds(workroom, classify(workroom)) == {"ground_1"}
    renamed, m = rename(workroom)  # by structure: opaque names give the same ground
    assert grounds(renamed, classify(renamed)) == {m.objects["ground_1"]}
    storage = load_taskset(resolve_taskset_path("storage"))  # a board on the centre table
    assert grounds(storage, classify(storage)) == frozenset()
    boards = textwrap.dedent("""\
        version: 1
        name: boards
        platform: single-arm
        types: {board: object, table: object, piece: object}
        objects: {top: {type: table}, left_board: {type: board}, right_board: {type: board}, pawn: {type: piece}}
        predicates:
          On: {args: [object, object], role: on}
          Holding: {args: [piece], role: holding}
        init: ["On(left_board, top)", "On(right_board, top)", "On(pawn, left_board)"]
        goals: {move: ["On(pawn, right_board)"]}
        """)
    path = tmp_path / "boards.yaml"
    path.write_text(boards)
    two = load_taskset(path)  # a table bearing two boards and nothing else: boards still
    assert grounds(two, classify(two)) == frozenset()


def test_a_chest_of_the_type_of_an_opened_one_is_a_chest_even_if_nothing_says_it_opens(workroom):
    kinds = classify(workroom)
    assert kinds["locker_1"] == kinds["locker_2"] == Kind.DOOR
    assert kinds["crate_1"] == Kind.BOX  # a container of another type, that nothing opens
    renamed, m = rename(workroom)
    assert classify(renamed)[m.objects["locker_2"]] == Kind.DOOR


def test_a_chest_is_built_for_what_it_holds_and_what_a_goal_adds_to_it(workroom):
    from cabto.sim.pybullet.scene import build_spec

    more = replace(workroom, goals=(
        ("all", parse_atoms(["Within(awl, locker_1)", "Within(file, locker_1)", "Within(level, locker_1)"])),))
    assert build_spec(more).room["locker_1"] == 4  # the clamp, still there, and three more
    fewer = replace(workroom, goals=(("out", parse_atoms(["Atop(clamp, rack_1)", "Within(awl, locker_1)",
                                                          "Within(file, locker_1)", "Within(level, locker_1)"])),))
    assert build_spec(fewer).room["locker_1"] == 3  # the clamp goes out as three go in


def test_furniture_on_the_ground_stands_at_stations_and_is_observed_where_the_file_says(workroom):
    from cabto.sim.pybullet.sim import PyBulletSimulator

    sim = PyBulletSimulator()
    try:
        sim.load(workroom, seed=0)
        spec = sim.spec
        for n in ("bench_1", "rack_1"):  # tables of their own, not boards on the floor's patch
            assert spec.objects[n].support is None and spec.objects[n].stands_on == "ground_1"
            assert n in spec.stands and spec.objects[n].half[0] >= 0.15
        seen = sim.observe()
        assert parse_atoms(["OnGround(bench_1, ground_1)", "OnGround(rack_1, ground_1)", "OnGround(locker_2, ground_1)",
                            "Beside(locker_1, bench_1)", "Beside(bench_1, locker_1)", "Beside(crate_1, rack_1)"]) <= seen
        # what moves is beside only what it stands next to: the level on the floor is not beside the
        # bench and the locker standing there
        assert not parse_atoms(["Beside(level, bench_1)", "Beside(level, locker_1)", "Beside(awl, bench_1)"]) & seen
        assert workroom.init <= seen
        # A state that leaves Ajar(locker_1) out has it shut (only "open" is a predicate here); the
        # initial state said it was open, which no longer decides.
        state = sim.sample_state(parse_atoms(["Atop(awl, bench_1)"]), random.Random(0))
        shut = frozenset(a for a in state if a != parse_atom("Ajar(locker_1)") and a.args[-1:] != ("locker_1",)
                         or a.predicate == "OnGround" or a.predicate == "Beside")
        sim.reset(shut)
        after = sim.observe()
        assert parse_atom("Ajar(locker_1)") not in after and sim.door_state("locker_1") == "closed"
    finally:
        sim.close()


def test_an_aimed_probe_whose_start_had_the_effect_already_says_nothing_of_the_model(workroom):
    """Opening a locker that was open changes nothing: a STRIPS start cannot ask that it be shut, so
    such a run does not count against the model "open adds Ajar" (it did, and no locker's opening
    was ever learned when the initial state had them open)."""
    from cabto.lm.sam import Learner
    from cabto.plugins import Probe, Transition
    from cabto.policies.scripted import catalogue

    lr = Learner(workroom, [("scripted", s) for s in catalogue(workroom)])
    shut = workroom.init - {parse_atom("Ajar(locker_1)")}
    opened = shut | {parse_atom("Ajar(locker_1)")}
    lr.observe([Transition(Probe("scripted", "open", ("bot", "locker_1"), seed=1), shut, opened)])
    (key, group), = [(k, g) for k, g in lr.groups.items() if k[0] == "open"]
    aimed = {2: key, 3: key}
    lr.observe([Transition(Probe("scripted", "open", ("bot", "locker_1"), seed=2), opened, opened),  # open already
                Transition(Probe("scripted", "open", ("bot", "locker_1"), seed=3), shut, opened)], aimed)
    assert (group.aimed, group.hits) == (1, 1) and group.reliable
    lr.observe([Transition(Probe("scripted", "open", ("bot", "locker_1"), seed=4), shut, shut)], {4: key})
    assert (group.aimed, group.hits) == (2, 1)  # shut, and it stayed shut: that one counts


IMPORTED = {
    "domain": """\
        (define (domain studio)
          (:requirements :strips :typing)
          (:types easel_n_01 stool_n_01 brush_n_01 jar_n_02 rag_n_03 agent_n_01 floor_n_01)
          (:predicates (resting ?a ?b) (within ?a ?b) (grounded ?a ?b)))""",
    "problem": """\
        (define (problem studio_tidy)
          (:domain studio)
          (:objects easel_n_01_1 - easel_n_01 stool_n_01_1 - stool_n_01 brush_n_01_1 brush_n_01_2 - brush_n_01
                    jar_n_02_1 - jar_n_02 rag_n_03_1 - rag_n_03 agent_n_01_1 - agent_n_01 floor_n_01_1 - floor_n_01)
          (:init (grounded agent_n_01_1 floor_n_01_1) (grounded easel_n_01_1 floor_n_01_1)
                 (grounded stool_n_01_1 floor_n_01_1) (resting brush_n_01_1 easel_n_01_1)
                 (resting jar_n_02_1 stool_n_01_1) (grounded rag_n_03_1 floor_n_01_1) (grounded brush_n_01_2 floor_n_01_1))
          (:goal (and (within brush_n_01_1 jar_n_02_1) (within rag_n_03_1 jar_n_02_1))))""",
}


def test_untyped_arguments_that_only_movable_things_fill_are_typed_movable(tmp_path):
    """Typed by dictionary senses, the things the robot moves share no type: a learned pick was
    lifted to ``object`` and tried on the easel. They go under an added ``movable``, and an untyped
    argument only movable things fill (a brush and a rag ``within`` the jar) takes any of them."""
    from cabto.io.pddl import load_pddl, taskset_from_pddl

    for part, text in IMPORTED.items():
        (tmp_path / f"{part}.pddl").write_text(textwrap.dedent(text))
    ts = taskset_from_pddl(load_pddl(tmp_path / "domain.pddl", [tmp_path / "problem.pddl"]), platform="mobile")
    parents = dict(ts.types.parents)
    moving = ("brush_n_01", "jar_n_02", "rag_n_03")
    assert all(ts.types.is_subtype(t, "movable") for t in moving) and "rag_n_03" in {t for t, p in parents.items()
                                                                                     if p == "movable"}
    assert parents["movable"] == "object" and "movable" in ts.scene_dict()["inferred_types"]
    types = {p.name: p.types for p in ts.predicates}
    assert types["within"][0] == "movable"  # said of a brush and a rag, meant of anything that moves
    assert types["grounded"][0] == "object"  # the robot and the furniture stand there too
    assert not ts.types.is_subtype("easel_n_01", "movable") and not ts.types.is_subtype("agent_n_01", "movable")


TWO_HANDS = {
    "domain": """\
        (define (domain loft)
          (:requirements :strips :typing)
          (:types droid_n_01 deck_n_01 trestle_n_01 crate_n_02 spool_n_01 peg_n_03)
          (:predicates (atop ?a ?b) (inside ?a ?b) (on_ground ?a ?b) (beside ?a ?b)))""",
    "problem": """\
        (define (problem loft_sort)
          (:domain loft)
          (:objects droid_n_01_1 - droid_n_01 deck_n_01_1 - deck_n_01 trestle_n_01_1 trestle_n_01_2 - trestle_n_01
                    crate_n_02_1 - crate_n_02 spool_n_01_1 spool_n_01_2 - spool_n_01 peg_n_03_1 - peg_n_03)
          (:init (on_ground droid_n_01_1 deck_n_01_1) (on_ground trestle_n_01_1 deck_n_01_1) (on_ground trestle_n_01_2 deck_n_01_1)
                 (on_ground crate_n_02_1 deck_n_01_1) (beside trestle_n_01_1 trestle_n_01_2)
                 (atop spool_n_01_1 trestle_n_01_1) (atop spool_n_01_2 trestle_n_01_1) (atop peg_n_03_1 trestle_n_01_2))
          (:goal (and (atop spool_n_01_1 trestle_n_01_2) (inside peg_n_03_1 crate_n_02_1))))""",
}


def test_one_robot_object_on_the_dual_arm_platform_is_two_arms_and_the_tables_stand_in_a_row(tmp_path):
    """Household suites name one robot; the dual-arm platform has two arms, and a hand predicate
    must say which holds what. The import makes the robot's two arms of its type, says of each what
    the problem says of the robot, and the two tables between them (no arm stands at either, no word
    says a side) stand in a row across the front, the floor's patch clear of them."""
    from cabto.grounding.outputs import vocabulary_notes
    from cabto.io.pddl import load_pddl, taskset_from_pddl
    from cabto.sim.pybullet.scene import build_spec

    for part, text in TWO_HANDS.items():
        (tmp_path / f"{part}.pddl").write_text(textwrap.dedent(text))
    ts = taskset_from_pddl(load_pddl(tmp_path / "domain.pddl", [tmp_path / "problem.pddl"]), platform="dual-arm")
    names = {o.name: o.type for o in ts.objects}
    left, right = "droid_n_01_1_left", "droid_n_01_1_right"
    assert "droid_n_01_1" not in names and names[left] == names[right] == "droid_n_01"
    assert {parse_atom(f"on_ground({a}, deck_n_01_1)") for a in (left, right)} <= ts.init
    assert parse_atom("beside(trestle_n_01_1, trestle_n_01_2)") in ts.init
    assert {parse_atom(f"handempty({a})") for a in (left, right)} <= ts.init
    assert classify(ts)[left] == classify(ts)[right] == Kind.ARM
    assert any(left in n and "droid_n_01_1" in n for n in vocabulary_notes(ts))
    spec = build_spec(ts)
    assert spec.arms[left][1] > 0 > spec.arms[right][1]
    one, two, deck = (spec.objects[n] for n in ("trestle_n_01_1", "trestle_n_01_2", "deck_n_01_1"))
    assert one.xy[0] == two.xy[0] and one.xy[1] * two.xy[1] < 0  # a row across the front
    for a in (one, two):
        for b in (t for t in (one, two, deck) if t is not a):
            assert abs(a.xy[0] - b.xy[0]) >= a.half[0] + b.half[0] or abs(a.xy[1] - b.xy[1]) >= a.half[1] + b.half[1]


def test_a_place_relation_the_goal_words_otherwise_is_stated_in_the_initial_state_too(tmp_path):
    """``atop`` in the initial state, ``rests_on`` (the same relation, other words) in the goal:
    observed, both hold wherever a thing rests on a trestle, so the initial state says both, or a
    pick learned with both as preconditions applies in no state the planner reaches."""
    from cabto.grounding.outputs import vocabulary_notes
    from cabto.io.pddl import load_pddl, taskset_from_pddl

    dom = TWO_HANDS["domain"].replace("(beside ?a ?b)", "(beside ?a ?b) (rests_on ?a ?b)")
    prob = TWO_HANDS["problem"].replace("(atop spool_n_01_1 trestle_n_01_2)", "(rests_on spool_n_01_1 trestle_n_01_2)")
    (tmp_path / "domain.pddl").write_text(textwrap.dedent(dom))
    (tmp_path / "problem.pddl").write_text(textwrap.dedent(prob))
    ts = taskset_from_pddl(load_pddl(tmp_path / "domain.pddl", [tmp_path / "problem.pddl"]), platform="dual-arm")
    assert parse_atoms(["rests_on(spool_n_01_1, trestle_n_01_1)", "rests_on(peg_n_03_1, trestle_n_01_2)"]) <= ts.init
    assert not any(a.predicate == "rests_on" and a.args[0].startswith("droid") for a in ts.init)  # not of arms
    assert ts.scene_dict()["stated_synonyms"] == {"rests_on": ["atop"]}  # only into what a goal asks with
    assert any("rests_on wherever it says atop" in n for n in vocabulary_notes(ts))


def test_tables_between_two_arms_stand_in_a_row_that_never_overlaps_whatever_their_widths(tmp_path):
    from cabto.sim.pybullet.scene import build_spec

    text = textwrap.dedent("""\
        version: 1
        name: row
        platform: dual-arm
        types: {arm: object, table: object, tub: object, cube: object, ground: object}
        objects:
          arm_l: {type: arm}
          arm_r: {type: arm}
          ground_1: {type: ground}
          t1: {type: table}
          t2: {type: table}
          t3: {type: table}
          tub_1: {type: tub}
          c1: {type: cube}
          c2: {type: cube}
        predicates:
          Holding: {args: [arm, object], role: holding}
          Free: {args: [arm], role: handempty}
          On: {args: [object, object], role: on}
          In: {args: [cube, tub], role: in}
        init: ["Free(arm_l)", "Free(arm_r)", "On(arm_l, ground_1)", "On(arm_r, ground_1)", "On(t1, ground_1)",
               "On(t2, ground_1)", "On(t3, ground_1)", "On(tub_1, t2)", "On(c1, t1)", "On(c2, t3)"]
        goals: {g: ["In(c1, tub_1)", "On(c2, t1)"]}
        """)
    (tmp_path / "row.yaml").write_text(text)
    spec = build_spec(load_taskset(tmp_path / "row.yaml"))
    row = sorted((spec.objects[n] for n in ("t1", "t2", "t3")), key=lambda o: o.xy[1])
    assert len({o.xy[0] for o in row}) == 1 and row[1].half[1] > row[0].half[1]  # the tub's table is wider
    for a, b in zip(row, row[1:]):
        assert b.xy[1] - b.half[1] >= a.xy[1] + a.half[1] + 0.019  # 2 cm apart, whatever the widths
    ground = spec.objects["ground_1"]
    assert all(abs(ground.xy[1] - o.xy[1]) >= ground.half[1] + o.half[1] for o in row)  # the floor clear of it


def test_a_negative_goal_naming_the_robot_made_two_arms_is_asked_of_each_arm(tmp_path):
    from cabto.io.pddl import load_pddl, taskset_from_pddl

    prob = TWO_HANDS["problem"].replace("(inside peg_n_03_1 crate_n_02_1))))",
                                        "(inside peg_n_03_1 crate_n_02_1) (not (on_ground droid_n_01_1 deck_n_01_1)))))")
    dom = TWO_HANDS["domain"].replace(":requirements :strips :typing", ":requirements :strips :typing :negative-preconditions")
    (tmp_path / "domain.pddl").write_text(textwrap.dedent(dom))
    (tmp_path / "problem.pddl").write_text(textwrap.dedent(prob))
    ts = taskset_from_pddl(load_pddl(tmp_path / "domain.pddl", [tmp_path / "problem.pddl"], negative_goals=True),
                           platform="dual-arm")
    (_, goal), = ts.goals
    asked = {a for a in goal if a.predicate.startswith("not_")}
    assert {a.args for a in asked} == {("droid_n_01_1_left", "deck_n_01_1"), ("droid_n_01_1_right", "deck_n_01_1")}
