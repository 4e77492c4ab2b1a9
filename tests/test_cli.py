"""The CLI: commands, exit codes, clean stdout, atomic outputs."""

import json
from pathlib import Path
import os
import subprocess
import sys


from cabto import __version__
from cabto.io.taskset import load_taskset

from conftest import IPC


def test_version(cli):
    code, out, err = cli("--version")
    assert code == 0 and out.strip() == f"cabto {__version__}"


def test_tasksets_lists_the_seven(cli):
    code, out, _ = cli("tasksets")
    assert code == 0
    names = [line.split()[0] for line in out.splitlines()]
    assert names == sorted(["cover", "blocks", "storage", "handover", "pour", "tidy_home", "cook_meal"])


def test_schema_taskset_is_json(cli):
    code, out, _ = cli("schema", "taskset")
    assert code == 0 and json.loads(out)["title"] == "cabto task set"


def test_export_pddl_writes_domain_and_problems_and_stdout_stays_clean(cli, tmp_path):
    code, out, err = cli("export", "pddl", "handover", "--out", tmp_path)
    assert code == 0
    assert sorted(p.name for p in (tmp_path / "problems").iterdir()) == ["easy.pddl", "hard.pddl", "medium.pddl"]
    # stdout has only the written paths: no unified-planning credits banner
    assert out.splitlines() == [str(tmp_path / "domain.pddl")] + [
        str(tmp_path / "problems" / f"{g}.pddl") for g in ("easy", "medium", "hard")]
    code, out, err = cli("validate", tmp_path / "domain.pddl", *sorted((tmp_path / "problems").iterdir()))
    assert code == 0 and out.count("ok:") == 4, err


def test_export_with_explicit_domain_and_bad_domain_keeps_old_output(cli, tmp_path):
    from conftest import REPO

    code, _, _ = cli("export", "pddl", REPO / "tasksets" / "cover.yaml", "--domain", REPO / "domains" / "cover.pddl", "--out", tmp_path)
    assert code == 0
    before = (tmp_path / "domain.pddl").read_text()
    code, _, err = cli("export", "pddl", "cover", "--domain", REPO / "domains" / "blocks.pddl", "--out", tmp_path)
    assert code == 1 and "not a type of task set 'cover'" in err
    assert (tmp_path / "domain.pddl").read_text() == before
    assert not [p for p in tmp_path.rglob("*.tmp")]


def test_import_pddl_writes_a_valid_task_set(cli, tmp_path):
    out_file = tmp_path / "gripper.yaml"
    code, out, err = cli("import", "pddl", IPC / "gripper" / "domain.pddl", IPC / "gripper" / "prob01.pddl", "--out", out_file)
    assert code == 0, err
    ts = load_taskset(out_file)
    assert ts.goal_names == ("strips-gripper-x-1",) and len(ts.objects) == 8
    code, out, err = cli("validate", out_file)
    assert code == 0


def test_import_rejects_problems_with_different_initial_states(cli, tmp_path):
    b = IPC / "blocks"
    code, _, err = cli("import", "pddl", b / "domain.pddl", b / "probBLOCKS-4-0.pddl", b / "probBLOCKS-4-1.pddl",
                       "--out", tmp_path / "x.yaml")
    assert code == 1 and "different" in err and "Traceback" not in err
    assert not (tmp_path / "x.yaml").exists()


def test_usage_errors_exit_2(cli):
    assert cli("no-such-command")[0] == 2
    assert cli("export", "pddl")[0] == 2
    assert cli("import", "pddl", "d.pddl", "p.pddl", "--out", "x.yaml", "--platform", "tank")[0] == 2


def test_unknown_task_set_is_invalid_input(cli):
    code, out, err = cli("export", "pddl", "nonesuch", "--out", "/tmp/never")
    assert code == 1 and "no built-in task set 'nonesuch'" in err and "cover" in err
    assert len(err.strip().splitlines()) == 1


def test_debug_shows_traceback(cli):
    code, _, err = cli("--debug", "export", "pddl", "nonesuch", "--out", "/tmp/never")
    assert code == 1 and "Traceback" in err


def test_real_entry_point_starts_without_heavy_imports(tmp_path):
    env = dict(os.environ, PYTHONPATH="")
    code = ("import sys, runpy; sys.argv=['cabto','--version']\n"
            "try:\n    runpy.run_module('cabto', run_name='__main__')\nexcept SystemExit: pass\n"
            "heavy=[m for m in ('unified_planning','litellm','pybullet','up_fast_downward') if m in sys.modules]\n"
            "print('HEAVY', heavy)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=60)
    assert "HEAVY []" in r.stdout, r.stdout + r.stderr


def test_commands_without_plugins_do_not_load_the_plugin_machinery(tmp_path):
    cover = Path(__file__).resolve().parent.parent / "tasksets" / "cover.yaml"
    code = (f"import sys, runpy; sys.argv=['cabto','--disable-plugin','x','validate',{str(cover)!r}]\n"
            "try:\n    runpy.run_module('cabto', run_name='__main__')\nexcept SystemExit: pass\n"
            "print('LOADED', [m for m in ('pluggy', 'cabto.plugins') if m in sys.modules])")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert "ok:" in r.stdout and "LOADED []" in r.stdout, r.stdout + r.stderr


def test_plan_writes_bts_and_summary(cli, tmp_path):
    code, out, err = cli("plan", "tidy_home", "--out", tmp_path)
    assert code == 0, err
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert set(summary["goals"]) == {"easy", "medium", "hard"}
    for goal, entry in summary["goals"].items():
        assert entry["status"] == "solved" and entry["reaches_goal"]
        for ext in ("xml", "dot", "txt"):
            assert (tmp_path / "bt" / f"{goal}.{ext}").stat().st_size > 0
    assert "digraph" in (tmp_path / "bt" / "hard.dot").read_text()
    assert out.strip() == str(tmp_path / "summary.json")


def test_plan_with_fast_downward_on_a_pddl_problem(cli, tmp_path):
    code, out, err = cli("plan", IPC / "gripper" / "prob01.pddl", "--domain", IPC / "gripper" / "domain.pddl",
                         "--planner", "fast-downward", "--export", "xml", "--out", tmp_path)
    assert code == 0, err
    entry = json.loads((tmp_path / "summary.json").read_text())["goals"]["strips-gripper-x-1"]
    assert entry["status"] == "solved" and entry["plan_length"] == 11


def test_plan_reports_unsolvable_goals_with_their_context(cli, tmp_path):
    from conftest import REPO

    # Cover's reference models cut down to the picking action cannot place anything:
    # the planning context names the atom that no action adds.
    dom = tmp_path / "pick_only.pddl"
    dom.write_text((REPO / "domains" / "cover.pddl").read_text().split("  (:action PickFromPlace")[0] + ")\n")
    code, out, err = cli("plan", "cover", "--domain", dom, "--goal", "easy", "--out", tmp_path / "o")
    assert code == 0, err
    entry = json.loads((tmp_path / "o" / "summary.json").read_text())["goals"]["easy"]
    assert entry["status"] == "unsolvable"
    assert entry["planning_context"]["unsupported"] == ["On(a, place_a)"]


def test_plan_rejects_unknown_goal_and_planner(cli, tmp_path):
    code, _, err = cli("plan", "cover", "--goal", "impossible", "--out", tmp_path)
    assert code == 1 and "no goal 'impossible'" in err
    code, _, err = cli("plan", "cover", "--planner", "nosuch", "--out", tmp_path)
    assert code == 1 and "unknown planner 'nosuch'" in err


def test_pybullets_build_banner_is_not_printed(tmp_path):
    """PyBullet's C library prints "pybullet build time: ..." on stderr at its first import; a
    command that builds a scene prints only its own lines (a fresh process: the import is its first)."""
    p = subprocess.run([sys.executable, "-m", "cabto", "scene", "cover", "--json"], capture_output=True, text=True,
                       env=dict(os.environ, LITELLM_LOCAL_MODEL_COST_MAP="True"), timeout=300)
    assert p.returncode == 0, p.stderr
    assert "pybullet build time" not in p.stderr + p.stdout
    json.loads(p.stdout)  # stdout is the JSON alone
