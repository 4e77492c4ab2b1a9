"""`cabto bench`: the paper's tables for a task set, the domain comparison, and report.html in a real
headless Chromium."""

import json
import re
import shutil
import subprocess
from dataclasses import replace

import pytest

from cabto.io.pddl import bind_to_taskset, load_domain
from cabto.io.taskset import load_taskset, reference_domain_path, resolve_taskset_path

# With pytest-xdist (README's test command), one worker runs them all: they share the module's
# grounded benchmark (about 40 s to make).
pytestmark = pytest.mark.xdist_group("bench")

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def bench(tmp_path_factory):
    from cabto.cli import main

    out = tmp_path_factory.mktemp("bench")
    try:
        main(["bench", "cover", "--defects", "1", "--out", str(out / "a"), "-q"])
    except SystemExit as e:
        assert not e.code
    return out


def _figures(rep):
    """The report without wall-clock times and paths."""
    text = json.dumps(rep["tasksets"], sort_keys=True)
    return re.sub(r'"(time_s|wall_s)": [0-9.]+', '"t": 0', text)


@pytest.mark.slow
def test_the_tables_are_there(bench):
    rep = json.loads((bench / "a" / "report.json").read_text())
    cover = rep["tasksets"]["cover"]
    for key in ("feedback", "no_feedback"):
        row = cover["proposal"][key]
        assert row["csr"] == 1.0 and row["asr"] == 1.0 and row["acts"] >= 4 and row["steps"] > 0
    pol = cover["policies"]
    assert {r["policy_type"] for r in pol} == {"scripted", "keypoint"}  # vla has no model: left out
    assert all(0 <= r["no_context_rate"] <= r["with_context_rate"] <= 1 for r in pol)
    kinds = [r["defect"] for r in cover["refinement"]]
    assert kinds.count("missing-precondition") == kinds.count("unverified-add") == kinds.count("stale-delete") == 1
    assert all(r["outcome"] in ("benign", "missed", "repaired", "failed") for r in cover["refinement"])
    dom = cover["domains"]
    assert dom["walk"]["f1"] > 0.9 and all(a["matches"] for a in dom["actions"].values())
    assert rep["settings"]["planner"] == "auto" and rep["settings"]["plan_time"] == 60.0
    held = cover["heldout"]
    assert held["goals"] == 10 and held["drawn_in"] == "reference domain"
    assert held["planned"] >= 0.9 and held["reached"] >= 0.85, held["rows"]
    assert rep["summary"]["heldout"]["goals"] == 10
    dep = cover["deploy"]
    assert len(dep) == 6 and all(r["success"] for r in dep if not r["disturb"])
    md = (bench / "a" / "report.md").read_text()
    for title in ("Table 1: high-level proposal", "Table 2: policy sampling", "Table 3: cross-level refinement",
                  "Grounded vs reference domain", "Deployment", "Held-out goals"):
        assert title in md
    assert "| cover | 100% | 100% |" in md


@pytest.mark.slow
def test_a_rerun_with_the_same_seed_reproduces_the_figures(bench):
    from cabto.cli import main

    try:
        main(["bench", "cover", "--defects", "1", "--out", str(bench / "b"), "-q", "--no-images"])
    except SystemExit as e:
        assert not e.code
    a = json.loads((bench / "a" / "report.json").read_text())
    b = json.loads((bench / "b" / "report.json").read_text())
    assert _figures(a) == _figures(b)
    assert a["summary"] == b["summary"]


@pytest.mark.slow
@pytest.mark.skipif(CHROMIUM is None, reason="needs a Chromium browser: apt-get install chromium (Debian), which .ci/run does")
def test_report_html_renders_in_headless_chromium_with_diagrams_and_images(bench):
    page = bench / "a" / "report.html"
    dom = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--virtual-time-budget=10000",
                          "--dump-dom", page.as_uri()], capture_output=True, text=True, timeout=120).stdout
    assert 'data-diagrams="3"' in dom  # one BT per goal, drawn
    loaded = int(re.search(r'data-images-loaded="(\d+)"', dom).group(1))
    rep = json.loads((bench / "a" / "report.json").read_text())
    n_actions = rep["tasksets"]["cover"]["proposal"]["feedback"]["acts"]
    # before and after of every action's check, and the deployment frames of every goal
    assert loaded >= 2 * n_actions + 3 * 2
    assert dom.count("<img") == loaded  # every image decoded
    for goal in ("easy", "medium", "hard"):
        assert f'data-goal="{goal}"' in dom and f"Deployment of goal {goal}" in dom
    assert "Table 3: cross-level refinement" in dom and "<svg" in dom
    shot = bench / "a" / "shot.png"
    subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", f"--screenshot={shot}",
                    "--window-size=1280,2000", page.as_uri()], capture_output=True, timeout=120)
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_domain_comparison_finds_what_is_wrong():
    from cabto.evaluation.compare import compare_domains

    ts = load_taskset(resolve_taskset_path("blocks"))
    ref = bind_to_taskset(load_domain(reference_domain_path("blocks")), ts)
    same = compare_domains(ref, ref, ts.tasks()[0])
    assert same["walk"] == {**same["walk"], "precision": 1.0, "recall": 1.0, "f1": 1.0}
    assert all(a["pre_precision"] == a["pre_recall"] == a["eff_recall"] == 1.0 for a in same["actions"].values())
    stack = next(s for s in ref.schemas if s.name == "Stack")
    clear = next(a for a in stack.pre if a.predicate == "Clear")
    sloppy = replace(ref, schemas=tuple(replace(s, pre=s.pre - {clear}) if s.name == "Stack" else s
                                        for s in ref.schemas))
    cmp = compare_domains(sloppy, ref, ts.tasks()[0])
    assert cmp["actions"]["Stack"]["pre_recall"] < 1.0 and cmp["actions"]["Stack"]["pre_precision"] == 1.0
    assert cmp["walk"]["precision"] < 1.0 and cmp["walk"]["recall"] == 1.0


def test_bench_refuses_unknown_tables_and_executors(cli, tmp_path):
    code, _, err = cli("bench", "cover", "--tables", "proposal,nonsense", "--out", tmp_path)
    assert code == 2 and "unknown table 'nonsense'" in err
    code, _, err = cli("bench", "cover", "--executor", "threads", "--out", tmp_path)
    assert code == 2 and "--executor" in err
    code, _, err = cli("bench", "cover", "--planner", "nope", "--out", tmp_path)
    assert code == 2 and "no planner named 'nope'" in err
    assert not (tmp_path / "report.json").exists()
