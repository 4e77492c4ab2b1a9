"""PDDL problems written for other systems, imported and grounded: untyped predicates, no predicate
for the hand, the robot and the floor as objects, negative goals (``cabto import pddl``)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from cabto.core import Atom
from cabto.core.atoms import parse_atom
from cabto.io.pddl import load_pddl, taskset_from_pddl
from cabto.io.taskset import load_taskset, resolve_taskset_path
from cabto.scene import Kind, read

DEV = Path(__file__).resolve().parent / "data" / "pddl_dev"


def imported(name: str, platform: str = "single-arm", **kw):
    model = load_pddl(DEV / f"{name}_domain.pddl", [DEV / f"{name}_problem.pddl"], negative_goals=True)
    return taskset_from_pddl(model, platform=platform, **kw)


def test_untyped_predicates_are_typed_by_the_objects_the_atoms_put_there():
    ts = imported("books", "mobile")
    preds = {p.name: p.types for p in ts.predicates}
    assert preds["ontop"] == ("book_n_02", "ontop_2")  # the books rest, on the table or the shelf
    assert {t for t, parent in ts.types.parents if parent == "ontop_2"} == {"shelf_n_01", "table_n_02"}
    assert preds["onfloor"] == ("agent_n_01", "floor_n_01")
    assert preds["inside"] == ("object", "object")  # no atom uses it: nothing to infer from
    assert ts.scene_dict()["inferred_types"] == ["ontop_2"]


def test_a_domain_with_no_predicate_for_the_hand_gets_cabtos_own_the_hands_empty_at_the_start():
    ts = imported("books", "mobile")
    r = read(ts)
    assert r.kinds["agent_n_01_1"] == Kind.ARM and r.kinds["book_n_02_1"] == Kind.ITEM
    assert r.roles["holding"] == "holding" and r.roles["handempty"] == "handempty"
    assert Atom("handempty", ("agent_n_01_1",)) in ts.init
    assert ts.scene_dict()["added_predicates"] == ["holding", "handempty"]
    assert "added by cabto" in next(p.meaning for p in ts.predicates if p.name == "holding")
    single = imported("fruit", "single-arm")  # no robot object: the one gripper's
    assert {p.name: p.arity for p in single.predicates if p.name in ("holding", "handempty")} == \
        {"holding": 1, "handempty": 0}
    assert Atom("handempty", ()) in single.init


def test_without_the_added_predicates_the_run_stops_before_simulation_naming_the_lines(cli, tmp_path):
    out = tmp_path / "books.yaml"
    code, _, err = cli("import", "pddl", DEV / "books_domain.pddl", DEV / "books_problem.pddl", "--out", out,
                       "--platform", "mobile", "--no-robot-state")
    assert code == 0, err
    code, _, err = cli("ground", out, "--out", tmp_path / "run", "-q")
    assert code == 1 and "no predicate says what a hand holds" in err and "role: holding" in err
    assert "Traceback" not in err and not (tmp_path / "run" / "domain.pddl").exists()


def test_a_negative_goal_becomes_a_goal_of_its_own_observed_as_the_negation():
    ts = imported("cupboard", "mobile")
    goal = dict(ts.goals)["put_away_jars_0"]
    assert Atom("not_open", ("cabinet_n_01_1",)) in goal
    assert Atom("not_open", ("cabinet_n_01_1",)) in ts.init  # nothing says it is open at the start
    r = read(ts).predicates["not_open"]
    assert r.role == "open" and r.negated and r.effective == "closed"
    assert ts.scene_dict()["negated_goals"] == {"put_away_jars_0": ["not open(cabinet_n_01_1)"]}


def test_a_negative_goal_elsewhere_is_still_a_clear_error():
    from cabto.errors import UnsupportedError

    with pytest.raises(UnsupportedError, match=r"negative goal \(not open\(cabinet_n_01_1\)\) is not supported"):
        load_pddl(DEV / "cupboard_domain.pddl", [DEV / "cupboard_problem.pddl"])


def test_import_names_the_set_after_its_problem_and_says_what_it_added(cli, tmp_path):
    out = tmp_path / "cup.yaml"
    code, stdout, err = cli("import", "pddl", DEV / "cupboard_domain.pddl", DEV / "cupboard_problem.pddl", "--out", out,
                            "--platform", "mobile")
    assert code == 0, err
    ts = load_taskset(out)
    assert ts.name == "put_away_jars_0" and ts.platform.value == "mobile"
    assert "added holding, handempty" in " ".join(err.split()) and "not open(cabinet_n_01_1)" in err
    generated = ts.scene_dict()["generated_meanings"]
    assert set(generated) == {"ontop", "inside", "open", "onfloor"}
    assert next(p.meaning for p in ts.predicates if p.name == "ontop") == "ontop (jar_n_01, countertop_n_01)"
    before = out.read_bytes()
    code, _, err = cli("import", "pddl", DEV / "cupboard_domain.pddl", DEV / "cupboard_problem.pddl", "--out", out,
                       "--name", "jars")  # a file that is there (perhaps edited since) is not replaced unasked
    assert code == 1 and "exists; choose another name, or pass --force to replace it" in err
    assert out.read_bytes() == before
    code, _, err = cli("import", "pddl", DEV / "cupboard_domain.pddl", DEV / "cupboard_problem.pddl", "--out", out,
                       "--name", "jars", "--force")
    assert code == 0 and load_taskset(out).name == "jars"


def test_the_exported_domain_heads_what_cabto_added_as_comments(tmp_path):
    from cabto.grounding.outputs import vocabulary_notes
    from cabto.io.pddl import parse_domain, write_pddl

    ts = imported("cupboard", "mobile")
    notes = vocabulary_notes(ts)
    assert any("holding, handempty" in n for n in notes) and any("not_open" in n for n in notes)
    write_pddl(ts.domain(), ts.tasks(), tmp_path, notes)
    text = (tmp_path / "domain.pddl").read_text()
    assert text.startswith("; added by cabto: holding, handempty")
    assert {p.name for p in parse_domain(text).predicates} >= {"holding", "handempty", "not_open"}


def test_a_run_that_learns_nothing_says_what_each_skill_changed():
    from cabto.grounding.outputs import fell_short

    rep = {"metrics": {"goals": {"g": {"solvable": False, "status": "unsolvable", "expanded": 1}}},
           "actions": [{"skill": "open"}],
           "lm": {"stats": {"skills": {
               "pick": {"runs": 9, "started": 9, "unchanged": 0, "changed": ["ontop"], "added": []},
               "place": {"runs": 5, "started": 5, "unchanged": 5, "changed": [], "added": []},
               "press": {"runs": 3, "started": 0, "unchanged": 0, "changed": [], "added": []},
               "open": {"runs": 2, "started": 2, "unchanged": 0, "changed": ["open"], "added": ["open"]}}}}}
    lines = fell_short(rep)
    assert any("pick ran 9 time(s) and only ended ontop" in x and "role: holding" in x for x in lines)
    assert any("place ran 5 time(s) and changed nothing the task set can name" in x for x in lines)
    assert any("press ran 3 time(s) but never found a start" in x for x in lines)
    assert not any("skill open" in x for x in lines)  # it was learned


def test_a_goal_that_fills_a_chest_past_what_it_holds_is_an_error_naming_the_goal():
    from cabto.errors import UnsupportedError
    from cabto.io.taskset import parse_taskset
    from cabto.sim.pybullet.scene import CHEST_ROOM_MAX, build_spec

    n = CHEST_ROOM_MAX + 1
    items = "".join(f"  i{j}: {{type: item, description: a cube}}\n" for j in range(n))
    ts = parse_taskset(f"""version: 1
name: crowded
platform: single-arm
types: {{item: object, furniture: object}}
objects:
{items}  desk: {{type: furniture, description: the desk}}
  cab: {{type: furniture, description: a cabinet with a hinged door}}
predicates:
  Free: {{args: [], meaning: the gripper holds nothing}}
  Held: {{args: [item], meaning: the gripper holds the item}}
  On: {{args: [item, furniture], meaning: the item lies on the furniture}}
  In: {{args: [item, furniture], meaning: the item is inside the cabinet}}
  Shut: {{args: [furniture], meaning: the cabinet is shut}}
  Open: {{args: [furniture], meaning: the cabinet is open}}
init: {["Free()", "Shut(cab)", *(f"On(i{j}, desk)" for j in range(n))]}
goals:
  stow_all: {[f"In(i{j}, cab)" for j in range(n)]}
  one: ["Open(cab)"]
""".replace("'", '"'))
    with pytest.raises(UnsupportedError, match=rf"goal 'stow_all' puts {n} things in cab.*at most {CHEST_ROOM_MAX}"):
        build_spec(ts)


def _domain_with(tmp_path, name: str, old: str, new: str, platform: str = "mobile", problem: tuple = ("", "")):
    """The dev problem ``name`` with ``old`` replaced by ``new`` in its domain file (and
    ``problem[0]`` by ``problem[1]`` in its problem file)."""
    text, ptext = (DEV / f"{name}_domain.pddl").read_text(), (DEV / f"{name}_problem.pddl").read_text()
    assert old in text and problem[0] in ptext
    (tmp_path / "d.pddl").write_text(text.replace(old, new))
    (tmp_path / "p.pddl").write_text(ptext.replace(*problem) if problem[0] else ptext)
    return taskset_from_pddl(load_pddl(tmp_path / "d.pddl", [tmp_path / "p.pddl"], negative_goals=True),
                             platform=platform)


def test_a_converse_or_negation_no_atom_uses_is_declared_unobserved(tmp_path):
    """``under`` beside ``ontop``, with no atom of ``under``: observed, it would hold of every table
    under a book while the initial state says nothing of it, and nothing would be learned."""
    ts = imported("sorting_stationery", "dual-arm")
    assert ts.scene_dict()["unobserved_restatements"] == {"under": "ontop"}
    r = read(ts)
    assert r.predicates["under"].role is None and "under" not in r.roles
    assert r.roles["ontop"] == "on"
    # a negation no atom uses: "closed" beside "open", which the cupboard's negative goal uses
    shut = _domain_with(tmp_path, "cupboard", "(open ?o1)", "(open ?o1) (closed ?o1)")
    assert shut.scene_dict()["unobserved_restatements"] == {"closed": "open"}


def test_where_an_arm_stands_makes_nothing_a_restatement(tmp_path):
    """``nextto(agent, bench)`` is read as "on" (where an arm stands) but says nothing of where things
    rest: an unused ``ontop`` is no restatement of it (the tools here are inside, not on, the benches)."""
    ts = _domain_with(tmp_path, "pass", "(ontop ?o1 ?o2)", "(inside ?o1 ?o2) (ontop ?o1 ?o2)", "dual-arm",
                      ("(ontop ", "(inside "))
    assert read(ts).roles["nextto"] == "on" and read(ts).roles["inside"] == "in"
    assert "unobserved_restatements" not in ts.scene_dict()
    assert read(ts).roles["ontop"] == "on"


def test_a_restatement_the_user_declares_again_is_observed_and_no_longer_noted(cli, tmp_path):
    from cabto.grounding.outputs import vocabulary_notes

    out = tmp_path / "s.yaml"
    code, _, err = cli("import", "pddl", DEV / "sorting_stationery_domain.pddl",
                       DEV / "sorting_stationery_problem.pddl", "--out", out, "--platform", "dual-arm")
    assert code == 0 and "under restates ontop" in " ".join(err.split()), err
    assert any("not observed by cabto: under (restates ontop)" in n for n in vocabulary_notes(load_taskset(out)))
    text = out.read_text()
    assert "    under: none\n" in text
    out.write_text(text.replace("    under: none\n", ""))  # as the import's message says
    ts = load_taskset(out)
    assert read(ts).roles["under"] == "on" and not any("under" in n for n in vocabulary_notes(ts))


def test_an_unused_predicate_with_a_role_of_its_own_is_still_observed(tmp_path):
    """Unused because nothing starts open or inside: kept (the cupboard's ``open`` is used only by its
    negative goal, the books' ``inside`` by nothing, and no other predicate says either)."""
    cup = imported("cupboard", "mobile")
    assert "unobserved_restatements" not in cup.scene_dict() and read(cup).roles["open"] == "open"
    books = imported("books", "mobile")
    assert "unobserved_restatements" not in books.scene_dict() and read(books).roles["inside"] == "in"
    # an unused predicate with no role at all is no restatement either
    other = _domain_with(tmp_path, "sorting_stationery", "(under ?o1 ?o2)", "(under ?o1 ?o2) (qx17 ?o1)", "dual-arm")
    assert other.scene_dict()["unobserved_restatements"] == {"under": "ontop"}


@pytest.mark.parametrize("decl, init", [("(handfree)", "handfree()"), ("(handfree ?a - agent_n_01)",
                                                                       "handfree(agent_n_01_1)")])
def test_an_empty_hand_no_atom_states_is_put_in_the_initial_state(tmp_path, cli, decl, init):
    """A domain with a predicate for the empty hand that its problem never lists: observed, it holds
    of the idle hand, so the initial state says it (nothing is held at the start)."""
    ts = _domain_with(tmp_path, "cupboard", "(open ?o1)", f"(open ?o1) {decl}")
    assert not ts.scene_dict().get("added_predicates")  # the domain has its own: none added
    assert ts.scene_dict()["stated_empty_hands"] == ["handfree"]
    assert parse_atom(init) in ts.init
    from cabto.grounding.outputs import vocabulary_notes

    assert any("the initial state says the hands are empty (handfree)" in n for n in vocabulary_notes(ts))


@pytest.mark.parametrize("word", ["beneath", "supports", "underneath"])
def test_a_converse_in_other_words_is_a_restatement_too(tmp_path, word):
    """The rule reads roles, not spellings: the converse said in other words."""
    ts = _domain_with(tmp_path, "sorting_stationery", "(under ?o1 ?o2)", f"({word} ?o1 ?o2)", "dual-arm")
    assert ts.scene_dict()["unobserved_restatements"] == {word: "ontop"}


@pytest.mark.slow
@pytest.mark.parametrize("name, platform", [("books", "mobile"), ("cupboard", "mobile"), ("fruit", "single-arm"),
                                            ("pass", "dual-arm"), ("sorting_stationery", "dual-arm")])
def test_a_problem_written_for_another_system_imports_and_grounds(cli, tmp_path, name, platform):
    """Untyped predicates, objects typed by dictionary senses, no predicate for the hand, the robot
    and the floor as objects, a negative goal (the cupboard), "next to" (where the two arms stand), a
    relation's converse that no atom uses (sorting stationery's ``under``)."""
    out = tmp_path / f"{name}.yaml"
    code, _, err = cli("import", "pddl", DEV / f"{name}_domain.pddl", DEV / f"{name}_problem.pddl", "--out", out,
                       "--platform", platform)
    assert code == 0, err
    code, _, err = cli("ground", out, "--out", tmp_path / "run", "-q", "--jobs", "2")
    assert code == 0, err
    rep = json.loads((tmp_path / "run" / "report.json").read_text())
    assert rep["metrics"]["csr"] == 1.0 and rep["vocabulary_notes"], rep["fell_short"]
    assert (tmp_path / "run" / "domain.pddl").read_text().startswith("; added by cabto")


@pytest.mark.slow
def test_a_typed_problem_with_a_hand_predicate_learns_the_models_its_task_set_learns(cli, tmp_path):
    """Cover, exported as PDDL (typed, hand predicates, no meanings) and imported back: the same
    learned models as grounding the task set itself."""
    assert cli("export", "pddl", "cover", "--out", tmp_path / "pddl")[0] == 0
    problems = sorted((tmp_path / "pddl" / "problems").glob("*.pddl"))
    code, _, err = cli("import", "pddl", tmp_path / "pddl" / "domain.pddl", *problems, "--out", tmp_path / "c.yaml")
    assert code == 0, err
    assert not load_taskset(tmp_path / "c.yaml").scene_dict().get("added_predicates")  # it has its own
    runs = {}
    for label, path in (("own", resolve_taskset_path("cover")), ("imported", tmp_path / "c.yaml")):
        code, _, err = cli("ground", path, "--out", tmp_path / label, "-q", "--jobs", "2")
        assert code == 0, err
        text = (tmp_path / label / "domain.pddl").read_text().lower()
        runs[label] = text[text.index("(:action"):]
    assert runs["own"] == runs["imported"]


def test_a_task_set_goal_may_ask_that_something_not_hold():
    from cabto.io.taskset import dump_taskset, parse_taskset

    text = resolve_taskset_path("tidy_home").read_text().replace(
        'hard: ["In(banana, fridge)", "IsClosed(fridge)"]', 'hard: ["In(banana, fridge)", "not IsOpened(fridge)"]')
    assert "not IsOpened" in text
    ts = parse_taskset(text, "tidy.yaml")
    assert dict(ts.goals)["hard"] == {Atom("In", ("banana", "fridge")), Atom("not_IsOpened", ("fridge",))}
    assert {a for a in ts.init if a.predicate == "not_IsOpened"} == {Atom("not_IsOpened", ("fridge",)),
                                                                     Atom("not_IsOpened", ("cabinet",))}
    assert read(ts).predicates["not_IsOpened"].effective == "closed"
    assert parse_taskset(dump_taskset(ts)) == ts  # written back, it reads the same
    for other in ('"not(IsOpened(fridge))"', '"NOT   IsOpened(fridge)"', '"not (IsOpened(fridge))"'):
        again = parse_taskset(text.replace('"not IsOpened(fridge)"', other), "tidy.yaml")
        assert dict(again.goals)["hard"] == dict(ts.goals)["hard"], other


@pytest.mark.parametrize("goal, init, message", [
    ('"In(banana, fridge)", "not In(banana, fridge)"', None, "asks that In(banana, fridge) hold and not hold"),
    ('"In(banana, fridge)"', '"not IsOpened(fridge)"', "'not' is allowed only in goals"),
])
def test_a_negation_where_it_cannot_be_is_a_clear_error(goal, init, message):
    from cabto.errors import InputError
    from cabto.io.taskset import parse_taskset

    text = resolve_taskset_path("tidy_home").read_text().replace(
        '"In(banana, fridge)", "IsClosed(fridge)"', goal)
    if init:
        text = text.replace('- IsClosed(fridge)', f'- {init}', 1)
        assert init in text
    with pytest.raises(InputError, match=re.escape(message)):
        parse_taskset(text, "tidy.yaml")


def test_a_pddl_goal_that_asks_an_atom_to_hold_and_not_hold_is_a_clear_error(tmp_path):
    from cabto.errors import InputError

    with pytest.raises(InputError, match=r"asks that open\(cabinet_n_01_1\) hold and not hold"):
        _domain_with(tmp_path, "cupboard", "(open ?o1)", "(open ?o1)",
                     problem=("(not (open cabinet_n_01_1))", "(open cabinet_n_01_1) (not (open cabinet_n_01_1))"))


def test_next_to_is_read_observed_and_realised_side_by_side():
    """"The cube stands next to the other cube": both on one support, centres close; the arrangement
    sets asked pairs side by side and keeps the others apart, and observation tells them."""
    import random

    from cabto.plugins.registry import PluginRegistry
    from cabto.scene.semantics import BESIDE

    ts = load_taskset(Path(__file__).resolve().parent / "data" / "dev_beside.yaml")
    assert read(ts).roles["NextTo"] == "beside"
    sim = PluginRegistry(entry_points=False).create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        start = sim.observe()
        assert not any(a.predicate == "NextTo" for a in start)  # nothing side by side unless asked
        state = sim.sample_state(frozenset({Atom("NextTo", ("green", "blue"))}), random.Random(1))
        sim.reset(state)
        seen = sim.observe()
        assert {Atom("NextTo", ("green", "blue")), Atom("NextTo", ("blue", "green"))} <= seen
        assert Atom("NextTo", ("red", "green")) not in seen and Atom("NextTo", ("red", "blue")) not in seen
        gx, gy, _ = sim.robot().position("green")
        bx, by, _ = sim.robot().position("blue")
        assert ((gx - bx) ** 2 + (gy - by) ** 2) ** 0.5 <= BESIDE
    finally:
        sim.close()


@pytest.mark.parametrize("size", [None, (0.4, 0.065)])
def test_three_asked_side_by_side_each_stand_beside_both_others_or_the_reset_says_it_cannot(size):
    """A thing asked beside two others stands beside both; on a bench one row wide it cannot, and the
    reset says which it could not put beside which (it does not fall back to anywhere)."""
    from cabto.io.taskset import parse_taskset
    from cabto.plugins.interfaces import UnrealizableState
    from cabto.plugins.registry import PluginRegistry

    text = (Path(__file__).resolve().parent / "data" / "dev_beside.yaml").read_text()
    if size:
        old = "table: {type: furniture, description: the table in front of the robot}"
        assert old in text
        text = text.replace(old, f"table: {{type: furniture, kind: surface, size: [{size[0]}, {size[1]}, 0.02]}}")
    cubes = ("red", "green", "blue")
    state = frozenset({Atom("Empty", ()), *(Atom("On", (c, "table")) for c in cubes),
                       Atom("NextTo", ("red", "green")), Atom("NextTo", ("red", "blue")), Atom("NextTo", ("green", "blue"))})
    sim = PluginRegistry(entry_points=False).create("simulator", "pybullet")
    try:
        sim.load(parse_taskset(text, "beside.yaml"), seed=0)
        if size is None:
            sim.reset(state)
            seen = sim.observe()
            assert {Atom("NextTo", (x, y)) for x in cubes for y in cubes if x != y} <= seen
        else:
            with pytest.raises(UnrealizableState, match=r"no room beside \w+ and \w+ on table for \w+"):
                sim.reset(state)
    finally:
        sim.close()


@pytest.mark.slow
def test_things_set_side_by_side_are_learned_and_deployed(cli, tmp_path):
    code, _, err = cli("ground", Path(__file__).resolve().parent / "data" / "dev_beside.yaml", "--out", tmp_path,
                       "-q", "--jobs", "2")
    assert code == 0, err
    models = {a["model"]["name"]: a["model"] for a in json.loads((tmp_path / "system.json").read_text())["actions"]}
    beside = next(m for n, m in models.items() if n.startswith("PlaceBeside"))
    assert "NextTo(?x, ?y)" in beside["add"] and "On(?y, ?s)" in beside["pre"]
    code, out, err = cli("run", Path(__file__).resolve().parent / "data" / "dev_beside.yaml", "--system",
                         tmp_path / "system.json", "--goal", "pair", "--out", tmp_path / "run")
    assert code == 0 and "pair: reached" in out + err, out + err


def test_validate_accepts_a_negative_goal_and_says_how_import_asks_it_while_plan_refuses_it(cli, tmp_path):
    dom, prob = DEV / "cupboard_domain.pddl", DEV / "cupboard_problem.pddl"
    code, out, err = cli("validate", dom, prob)
    assert code == 0 and "2 goal atoms and 1 negated (cabto import pddl asks each through a predicate it adds: " \
        "not_open)" in " ".join(out.split()), out + err
    code, out, err = cli("plan", prob, "--domain", dom, "--out", tmp_path / "never_written")
    assert code == 1 and "negative goal (not open(cabinet_n_01_1)) is not supported" in err
    assert not (tmp_path / "never_written").exists()


HELD_OUT = Path(__file__).resolve().parent / "data" / "pddl_heldout"


def _held_out_problems():
    import yaml

    platforms = yaml.safe_load((HELD_OUT / "platforms.yaml").read_text())
    assert platforms, "no held-out PDDL problems"
    return sorted(platforms.items())


@pytest.mark.slow
@pytest.mark.parametrize("name, platform", _held_out_problems())
def test_a_held_out_problem_written_for_another_system_imports_and_grounds(cli, tmp_path, name, platform):
    """Written by a helper that had read neither src/ nor tests/data, in the style of household
    benchmark suites; committed apart from any change to the import or the reader."""
    out = tmp_path / f"{name}.yaml"
    code, _, err = cli("import", "pddl", HELD_OUT / f"{name}_domain.pddl", HELD_OUT / f"{name}_problem.pddl",
                       "--out", out, "--platform", platform)
    assert code == 0, err
    code, _, err = cli("ground", out, "--out", tmp_path / "run", "-q", "--jobs", "2")
    assert code == 0, err
    assert json.loads((tmp_path / "run" / "report.json").read_text())["metrics"]["csr"] == 1.0


DEV_12 = Path(__file__).resolve().parent / "data" / "pddl_dev12"  # the second round, development data now
DEV_3 = Path(__file__).resolve().parent / "data" / "pddl_dev3"  # the third round's development problem


def _dev_problems():
    import yaml

    out = []
    for folder in (DEV_12, DEV_3):
        platforms = yaml.safe_load((folder / "platforms.yaml").read_text())
        assert platforms, f"no problems in {folder.name}"
        out += [pytest.param(folder, n, p, id=n) for n, p in sorted(platforms.items())]
    return out


def _import(cli, tmp_path, folder, name, platform):
    out = tmp_path / f"{name}.yaml"
    code, _, err = cli("import", "pddl", folder / f"{name}_domain.pddl", folder / f"{name}_problem.pddl",
                       "--out", out, "--platform", platform)
    assert code == 0, err
    return out


@pytest.mark.slow
@pytest.mark.parametrize("folder, name, platform", _dev_problems())
def test_a_development_problem_with_furniture_on_the_floor_grounds(cli, tmp_path, folder, name, platform):
    """The second round (a helper that had read neither src/ nor tests/data, 10-12 objects, untyped
    predicates, no hand predicate, the robot and the floor as objects, furniture standing on the
    floor, "next to" between furniture, a negative goal, one robot for two arms) and the third
    round's bathroom, which made the reader change: each imports and grounds with CSR 100%."""
    out = _import(cli, tmp_path, folder, name, platform)
    code, _, err = cli("ground", out, "--out", tmp_path / "run", "-q", "--jobs", "2")
    assert code == 0, err
    assert json.loads((tmp_path / "run" / "report.json").read_text())["metrics"]["csr"] == 1.0


@pytest.mark.parametrize("folder, name, platform", _dev_problems())
def test_a_development_problem_with_furniture_on_the_floor_imports_and_its_scene_builds(cli, tmp_path, folder, name,
                                                                                         platform):
    """Each imports, and its initial scene builds (``cabto scene`` builds it as ``ground`` would):
    the floor is the ground, one robot on the dual-arm platform is two arms."""
    out = _import(cli, tmp_path, folder, name, platform)
    code, _, err = cli("scene", out)
    assert code == 0, err


HELD_OUT_3 = Path(__file__).resolve().parent / "data" / "pddl_heldout3"
#: The third held-out round as measured at 3a01225 (cabto import pddl, then cabto ground --jobs 2):
#: the mobile two ground with CSR 100%, the other three do not. Strict: a change that makes one
#: ground says so. (Each cause is the measured symptom; the problems were not looked into further,
#: so they stay held out: whoever does makes them development data.)
NOT_YET_3 = {
    "office_filing": "single-arm, CSR 0%: no model supports ontop(stapler_n_01_1, desk_n_01_1) (the stapler "
                     "starts on the floor)",
    "classroom_supplies": "dual-arm with one agent object, CSR 0%: no model supports stored_in(scissors_n_01_1, "
                          "bin_n_01_1) (the scissors start on the floor)",
    "workshop_bench": "dual-arm with two arm objects on the floor, CSR 0%: no model supports atop(wrench_n_03_1, "
                      "workbench_n_01_1) nor the put-ins into the toolbox on the workbench",
}


def _held_out_3():
    import yaml

    platforms = yaml.safe_load((HELD_OUT_3 / "platforms.yaml").read_text())
    assert platforms and set(NOT_YET_3) <= set(platforms), "the third round's problems and reasons disagree"
    return [pytest.param(n, p, id=n, marks=[pytest.mark.xfail(strict=True, reason=f"issue 38: {NOT_YET_3[n]}")]
                         if n in NOT_YET_3 else []) for n, p in sorted(platforms.items())]


@pytest.mark.slow
@pytest.mark.parametrize("name, platform", _held_out_3())
def test_a_third_round_held_out_problem_imports_and_grounds(cli, tmp_path, name, platform):
    """Written by a helper that had read neither src/ nor tests/ (6-12 objects, untyped predicates,
    no hand predicate, the robot and the floor as objects, furniture on the floor, next-to, negative
    goals, a shut chest of the type of an open one, things onto the floor, one robot for two arms),
    committed apart from any change to the import or the reader."""
    out = _import(cli, tmp_path, HELD_OUT_3, name, platform)
    code, _, err = cli("ground", out, "--out", tmp_path / "run", "-q", "--jobs", "2")
    assert code == 0, err
    assert json.loads((tmp_path / "run" / "report.json").read_text())["metrics"]["csr"] == 1.0


@pytest.mark.parametrize("name, platform", [p.values for p in _held_out_3()])
def test_a_third_round_held_out_problem_imports_and_its_scene_builds(cli, tmp_path, name, platform):
    out = _import(cli, tmp_path, HELD_OUT_3, name, platform)
    code, _, err = cli("scene", out)
    assert code == 0, err
