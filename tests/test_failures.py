"""Failures are never silent: plugin errors, starts that cannot be realised, an initial state the
scene cannot show, effects nobody can observe; and output files as users expect them."""

import json
import os
import stat
from pathlib import Path

import pytest

from cabto.grounding.loop import GroundingConfig
from cabto.grounding.pipeline import ground_taskset
from cabto.io.taskset import builtin_taskset_dir

from conftest import REPO

# With pytest-xdist (README's test command), one worker runs every Ray test (two local Ray clusters at
# once fight over the machine) and shares the module's fixtures.
pytestmark = pytest.mark.xdist_group("ray")

COVER = str(builtin_taskset_dir() / "cover.yaml")
TESTS = str(Path(__file__).resolve().parent)


@pytest.fixture(scope="module")
def ray_with_tests_on_path():
    import ray  # in the test extra

    # Ray's workers do not inherit sys.path; the faulty plugin lives in tests/.
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, logging_level="ERROR",
             runtime_env={"env_vars": {"PYTHONPATH": os.pathsep.join([TESTS, os.environ.get("PYTHONPATH", "")])}})
    yield
    ray.shutdown()


def _faulty_run(out, executor, jobs):
    return ground_taskset(COVER, out, config=GroundingConfig(max_fc=0), policy_types=["faulty"],
                          plugins=["faulty_plugin:plugin"], executor=executor, jobs=jobs)


@pytest.fixture(scope="module")
def faulty_in_process(tmp_path_factory):
    out = tmp_path_factory.mktemp("in-process")
    return out, _faulty_run(out, "in-process", 1).report


def _check_faulty_report(rep: dict, out: Path) -> None:
    [err] = rep["errors"]
    assert err["error"] == "RuntimeError: the gripper driver is not connected"
    assert err["where"].endswith("faulty_plugin.py:26 in execute")
    assert err["unit"] == "probe" and err["policy_type"] == "faulty" and err["count"] > 0
    assert all(a.startswith("place(") for a in err["actions"])
    assert rep["metrics"]["units_not_run"] == err["count"]
    assert any("could not run" in w for w in rep["fell_short"])
    md = (out / "report.md").read_text()
    assert "## Errors" in md and "RuntimeError: the gripper driver is not connected" in md
    assert "faulty_plugin.py:26 in execute" in md and err["actions"][0] in md


def test_a_plugin_error_is_reported_with_the_action_exception_and_place(faulty_in_process):
    out, rep = faulty_in_process
    _check_faulty_report(rep, out)


@pytest.mark.parametrize("executor", [pytest.param("pool", marks=pytest.mark.slow), pytest.param("ray", marks=pytest.mark.slow)])
def test_a_plugin_error_is_reported_identically_under_every_executor(executor, faulty_in_process, tmp_path,
                                                                      request):
    if executor == "ray":
        request.getfixturevalue("ray_with_tests_on_path")
    _, want = faulty_in_process
    rep = _faulty_run(tmp_path, executor, 2).report
    _check_faulty_report(rep, tmp_path)
    assert rep["errors"] == want["errors"] and rep["metrics"] == want["metrics"]
    assert rep["fell_short"] == want["fell_short"]


def test_probes_whose_starts_cannot_be_realised_are_counted_with_their_atoms(tmp_path, capfd):
    # The symbolic world reaches only its initial state here: every probe that asks for anything else
    # finds no start. The report and the progress output must say so, and name the atoms.
    run = ground_taskset(COVER, tmp_path, simulator="symbolic", simulator_options={"max_states": 1},
                         policy_types=["domain-action"], config=GroundingConfig(max_fc=1),
                         progress=lambda phase, msg: print(f"[{phase}] {msg}"))
    starts = run.report["simulator"]["unrealized_starts"]
    assert starts["without_start"] > 0 and starts["probes"] >= starts["without_start"]
    assert starts["reasons"][0]["reason"] == "no state reachable from the initial state has these atoms"
    assert starts["atoms"] and all(a["count"] > 0 for a in starts["atoms"])
    md = (tmp_path / "report.md").read_text()
    assert "## Starts the simulator could not realise" in md and starts["atoms"][0]["atom"] in md
    # counted for the report, not said while exploring (on a run that succeeds it is no fault)
    assert "found no start" not in capfd.readouterr().out


def test_a_run_that_falls_short_says_which_starts_could_not_be_realised_and_one_that_succeeds_does_not(
        cli, tmp_path):
    code, _, err = cli("ground", COVER, "--sim", "symbolic", "--sim-option", "max_states=1", "--policy",
                       "domain-action", "--max-fc", "1", "--out", tmp_path / "short")
    assert code == 3, err
    starts = json.loads((tmp_path / "short" / "report.json").read_text())["simulator"]["unrealized_starts"]
    line = next(ln for ln in err.splitlines() if ln.startswith("exploration:"))
    assert f"{starts['without_start']} of {starts['probes']} probes found no start" in line
    assert starts["atoms"][0]["atom"] in line and "report.md" in line
    code, _, err = cli("ground", "handover", "--out", tmp_path / "ok")  # 12 of its 36 probes find no start
    assert code == 0, err
    ok = json.loads((tmp_path / "ok" / "report.json").read_text())["simulator"]["unrealized_starts"]
    assert ok["without_start"] > 0 and "found no start" not in err


UNREALIZABLE = """
version: 1
name: twice
platform: single-arm
types: {location: object, place: location, surface: location, item: object}
objects:
  a: {type: item, description: a small red cube}
  table: {type: surface, description: the table}
  place_a: {type: place, description: a marked square}
  place_b: {type: place, description: another marked square}
predicates:
  IsHandEmpty: {args: []}
  On: {args: [item, location]}
init: ["IsHandEmpty()", "On(a, place_a)", "On(a, place_b)"]
goals:
  easy: ["On(a, place_b)"]
"""


@pytest.mark.parametrize("args", [["--jobs", "1"], ["--jobs", "2"],
                                  pytest.param(["--executor", "ray", "--jobs", "2"], marks=pytest.mark.slow)],
                         ids=["in-process", "pool", "ray"])
def test_an_initial_state_the_scene_cannot_show_stops_the_run_at_once(cli, tmp_path, args):
    ts = tmp_path / "twice.yaml"
    ts.write_text(UNREALIZABLE)
    code, out, err = cli("ground", ts, "--out", tmp_path / "out", "-q", *args)
    lines = [ln for ln in err.splitlines() if ln.strip() and not ln.startswith("pybullet build")]
    assert code == 1 and len(lines) == 1, err
    assert lines[0] == (f"error: {ts}: init: simulator 'pybullet' cannot realise the initial state: an object "
                        "cannot be in two places at once (On(a, place_a), On(a, place_b))")
    assert not (tmp_path / "out" / "journal.jsonl").exists()  # nothing was started


def test_effects_the_simulator_cannot_observe_are_marked_unverified(cli, tmp_path):
    # Cover with one more predicate that no sensor of the scene decides, and models (given by the
    # PDDL oracle) whose pick also claims it: the check cannot confirm that effect.
    text = Path(COVER).read_text().replace(
        "predicates:\n", "predicates:\n  IsInspected: {args: [item], meaning: someone has looked at the item, "
        "role: none}\n")
    # (a predicate a goal names and no sensor decides is unobservable; one no goal names is static;
    # without `role: none` the reader would ask for its role before the run)
    text = text[:text.index("goals:")] + 'goals:\n  easy: ["On(a, place_a)", "IsInspected(a)"]\n'
    ts = tmp_path / "inspected.yaml"
    ts.write_text(text)
    domain = tmp_path / "domain.pddl"
    domain.write_text("""(define (domain inspected) (:requirements :strips :typing)
  (:types location item - object place surface - location)
  (:predicates (IsHandEmpty) (IsHolding ?x - item) (IsEmpty ?p - place) (On ?x - item ?l - location)
               (IsInspected ?x - item))
  (:action pick :parameters (?x - item ?s - surface)
    :precondition (and (IsHandEmpty) (On ?x ?s))
    :effect (and (IsHolding ?x) (IsInspected ?x) (not (IsHandEmpty)) (not (On ?x ?s))))
  (:action place :parameters (?x - item ?p - place)
    :precondition (and (IsHolding ?x) (IsEmpty ?p))
    :effect (and (On ?x ?p) (IsHandEmpty) (not (IsHolding ?x)) (not (IsEmpty ?p)))))
""")
    code, _, err = cli("ground", ts, "--lm", "pddl-oracle", "--lm-option", f"domain={domain}", "--out",
                       tmp_path / "out", "-q", "--max-fc", "0")
    assert code == 0, err
    rep = json.loads((tmp_path / "out" / "report.json").read_text())
    by_name = {a["action"]: a for a in rep["actions"]}
    assert by_name["pick"]["unverified"] == ["add IsInspected(?x)"]
    assert by_name["place"]["unverified"] == []
    assert rep["metrics"]["unverified_effects"] == 1 and rep["metrics"]["unverified_actions"] == 1
    md = (tmp_path / "out" / "report.md").read_text()
    assert "add IsInspected(?x)" in md and "not verified" in md


def test_outputs_get_the_mode_a_plain_write_gives_and_the_lock_goes_when_the_run_ends(tmp_path):
    from cabto.io.files import write_atomic

    old = os.umask(0o027)
    try:
        p = write_atomic(tmp_path / "new.txt", "x")
        assert stat.S_IMODE(p.stat().st_mode) == 0o640
        p.chmod(0o604)
        write_atomic(p, "y")  # an existing file keeps its mode
        assert stat.S_IMODE(p.stat().st_mode) == 0o604
        run = ground_taskset(COVER, tmp_path / "run", simulator="symbolic", policy_types=["domain-action"])
    finally:
        os.umask(old)
    assert run.written
    for f in run.written:
        assert stat.S_IMODE(f.stat().st_mode) == 0o640, f
    assert (tmp_path / "run" / "journal.jsonl").exists()
    assert not (tmp_path / "run" / "journal.jsonl.lock").exists()


def test_the_repository_needs_nothing_beside_it():
    # tests and benchmarks read only what the repository holds (a user's clone has nothing beside it)
    for folder in ("tests", "benchmarks"):
        for f in (REPO / folder).rglob("*.py"):
            if f == Path(__file__).resolve():
                continue
            text = f.read_text()
            sibling = "shared"  # the folder beside the repository a developer's checkout has
            assert "/".join(("..", sibling)) not in text and f'"{sibling}"' not in text, f
