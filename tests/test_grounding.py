"""The CABTO grounding loop: on the example plugin's symbolic world (fast) and on PyBullet end to end."""

import json
import os
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import pddl
import pytest

from cabto.core.atoms import parse_atom
from cabto.grounding.executor import InProcessExecutor
from cabto.grounding.loop import Cabto, GroundingConfig, model_key
from cabto.grounding.runner import Runner
from cabto.grounding.work import WorkerSpec
from cabto.io.pddl import bind_to_taskset, load_domain
from cabto.io.taskset import builtin_taskset_dir, load_taskset, reference_domain_path
from cabto.lm.offline import OfflineBackend, refine
from cabto.plugins import LMBackend, PluginRegistry


def _path(name):
    return str(builtin_taskset_dir() / f"{name}.yaml")


def symbolic_loop(name, lm, **config):
    """Run Algorithm 2 in-process on the symbolic world of task set ``name``."""
    ts = load_taskset(_path(name))
    reg = PluginRegistry()
    with InProcessExecutor(WorkerSpec(_path(name), "symbolic")) as ex:
        runner = Runner(ex)
        res = Cabto(ts, lm=lm, policy_types={"domain-action": reg.create("policy", "domain-action")},
                    runner=runner, config=GroundingConfig(**config)).run()
    return ts, res, runner


def reference_models(name):
    ts = load_taskset(_path(name))
    return {s.name: s for s in bind_to_taskset(load_domain(reference_domain_path(name)), ts).schemas}


@pytest.mark.parametrize("name", ["cover", "blocks", "tidy_home", "cook_meal"])
def test_offline_loop_on_the_symbolic_world_learns_the_world_models(name):
    """The symbolic world's skills are its domain's actions, so the learned models must be them."""
    ts, res, runner = symbolic_loop(name, OfflineBackend(seed=0, per_typing=2))
    assert res.complete, {g: r.context.unsupported for g, r in res.plans.items()}
    truth = reference_models(name)
    for a in res.system.actions:
        ref = truth[a.policy.skill]
        # the learned model is over the same arguments; it never needs more than the world
        # (safe preconditions) and its effect on them is the world's
        assert a.model.add == ref.add and a.model.delete == ref.delete - ref.add, a.model.name
        assert ref.pre <= a.model.pre, a.model.name
        assert a.consistency == 1.0
    assert runner.stats()["probes_run"] > 0


def test_planning_context_feedback_turns_an_incomplete_proposal_into_a_complete_one():
    class ForgetsStack(OfflineBackend):
        """The offline proposer, made to forget what it learned of Stack after its first round: the
        planning context (the goals' On atoms no model makes true) must lead it back."""

        def propose_models(self, request):
            models = super().propose_models(request)
            if self.rounds == 1:
                for key in [k for k, g in self.learner.groups.items() if g.skill == "Stack"]:
                    del self.learner.groups[key]
                models = self.learner.models()
            return models

    ts, res, _ = symbolic_loop("blocks", ForgetsStack(seed=0, per_typing=1))
    first, last = res.proposals[0], res.proposals[-1]
    assert first["solved"] < len(ts.goals), "the first proposal should be incomplete here"
    assert res.fc >= 1 and last["solved"] == len(ts.goals) and res.complete
    assert last["models"] > first["models"]


class Defective(LMBackend):
    """Proposes the world's models with one defect injected; refines like the offline backend."""

    def __init__(self, name, action, **change):
        self.models = dict(reference_models(name))
        self.models[action] = self.models[action].__class__(**{**self.models[action].__dict__, **change})
        self.refined = []

    def propose_models(self, request):
        return list(self.models.values())

    def sample_policy(self, request):
        return None

    def refine_model(self, request):
        out = refine(request.model, request.execution)
        self.refined.append((request.model, out))
        return out


def test_a_model_with_a_wrong_delete_is_refined():
    ref = reference_models("cover")["PickFromSurface"]
    wrong = ref.delete - {parse_atom("On(?x, ?s)")}  # the stale location of the paper's Table 3
    lm = Defective("cover", "PickFromSurface", delete=wrong)
    _, res, _ = symbolic_loop("cover", lm)
    assert [r.model for r in res.refinements] == ["PickFromSurface"]
    assert "del +On(?x, ?s)" in res.refinements[0].why
    fixed = {a.model.name: a for a in res.system.actions}["PickFromSurface"]
    assert fixed.model.delete == ref.delete and fixed.consistency == 1.0
    assert res.complete and res.refinement_cycles == 1


def test_a_missing_precondition_is_refined_from_the_execution_contexts():
    ref = reference_models("tidy_home")["PutIn"]
    lm = Defective("tidy_home", "PutIn", pre=ref.pre - {parse_atom("IsOpened(?c)")})
    _, res, _ = symbolic_loop("tidy_home", lm, n_starts=8)
    fixed = {a.model.name: a for a in res.system.actions}["PutIn"]
    assert parse_atom("IsOpened(?c)") in fixed.model.pre
    assert any("pre +IsOpened(?c)" in r.why for r in res.refinements)


def test_a_model_no_policy_satisfies_and_nothing_repairs_is_pruned():
    ref = reference_models("cover")["PlaceOnSurface"]
    # claims the item ends up nowhere: no policy can match, and the backend offers no refinement
    lm = Defective("cover", "PlaceOnSurface", add=ref.add - {parse_atom("On(?x, ?s)")})
    lm.refine_model = lambda request: None
    _, res, _ = symbolic_loop("cover", lm)
    assert "PlaceOnSurface" not in {a.model.name for a in res.system.actions}
    assert [t.consistent for t in res.attempts if t.model == "PlaceOnSurface"] == [False] * 3
    assert res.complete  # the other models still solve every goal


def test_model_key_ignores_names():
    m = reference_models("cover")["PickFromSurface"]
    assert model_key(m) == model_key(m.__class__(**{**m.__dict__, "name": "Other"}))


# -- the command, on PyBullet -----------------------------------------------------------

def _check_outputs(out, ts):
    from unified_planning.engines import PlanGenerationResultStatus
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner

    import behaviortreepy as btpy

    d = out / "domain.pddl"
    assert pddl.parse_domain(d).name == ts.name
    for goal in ts.goal_names:
        p = out / "problems" / f"{goal}.pddl"
        assert pddl.parse_problem(p).name == goal
        with OneshotPlanner(name="fast-downward") as planner:
            result = planner.solve(PDDLReader().parse_problem(str(d), str(p)))
        assert result.status in (PlanGenerationResultStatus.SOLVED_SATISFICING,
                                 PlanGenerationResultStatus.SOLVED_OPTIMALLY), goal
        root = ET.parse(out / "bt" / f"{goal}.xml").getroot()
        ids = {el.get("ID") for el in root.find("TreeNodesModel")}
        for el in root.iter():
            if el.tag in ids:
                el.attrib.clear()
        root.remove(root.find("TreeNodesModel"))
        factory = btpy.BehaviorTreeFactory()
        for el in ET.parse(out / "bt" / f"{goal}.xml").getroot().find("TreeNodesModel"):
            reg = factory.register_simple_condition if el.tag == "Condition" else factory.register_simple_action
            reg(el.get("ID"), lambda node: btpy.NodeStatus.SUCCESS)
        factory.register_behavior_tree_from_text(ET.tostring(root, encoding="unicode"))
        assert factory.create_tree(goal) is not None
        assert (out / "bt" / f"{goal}.dot").read_text().startswith("digraph")
    system = json.loads((out / "system.json").read_text())
    assert system["actions"] and all(a["consistency"] >= 0.8 for a in system["actions"])
    assert (out / "report.md").read_text().startswith(f"# Grounding report: {ts.name}")


@pytest.mark.slow
def test_cabto_ground_on_pybullet_end_to_end_and_reproducible(cli, tmp_path):
    code, out, err = cli("ground", "cover", "--out", tmp_path / "a", "--seed", "3")
    assert code == 0, err
    assert "[proposal]" in err and "[sampling]" in err
    ts = load_taskset(_path("cover"))
    _check_outputs(tmp_path / "a", ts)
    rep = json.loads((tmp_path / "a" / "report.json").read_text())
    assert rep["metrics"]["csr"] == 1.0 and rep["metrics"]["asr"] == 1.0
    assert rep["simulator"]["policy_executions"] > 0 and rep["settings"]["seed"] == 3
    assert "reading" not in rep and "## Reading" not in (tmp_path / "a" / "report.md").read_text()  # offline: one reader
    # same seed, two workers: byte-identical domain and the same figures
    code, _, err = cli("ground", "cover", "--out", tmp_path / "b", "--seed", "3", "--jobs", "2", "-q")
    assert code == 0, err
    assert (tmp_path / "a" / "domain.pddl").read_bytes() == (tmp_path / "b" / "domain.pddl").read_bytes()
    rep_b = json.loads((tmp_path / "b" / "report.json").read_text())
    assert rep_b["metrics"] == rep["metrics"] and rep_b["actions"] == rep["actions"]
    assert rep_b["simulator"]["workers"] == 2


@pytest.mark.slow
def test_resume_after_a_killed_run_gives_the_uninterrupted_result(cli, tmp_path):
    code, _, err = cli("ground", "blocks", "--out", tmp_path / "full", "-q")
    assert code == 0, err
    journal = tmp_path / "cut" / "journal.jsonl"
    proc = subprocess.Popen([sys.executable, "-m", "cabto", "ground", "blocks", "--out", str(tmp_path / "cut"),
                             "-q"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline and proc.poll() is None:
        if journal.exists() and len(journal.read_text().splitlines()) > 25:
            break
        time.sleep(0.05)
    assert proc.poll() is None, "the run finished before it could be killed"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not (tmp_path / "cut" / "report.json").exists()
    kept = len(journal.read_text().splitlines()) - 1
    code, _, err = cli("ground", "blocks", "--out", tmp_path / "cut", "--resume", "-q")
    assert code == 0, err
    a, b = tmp_path / "full", tmp_path / "cut"
    assert (a / "domain.pddl").read_bytes() == (b / "domain.pddl").read_bytes()
    ra, rb = (json.loads((d / "report.json").read_text()) for d in (a, b))
    assert ra["metrics"] == rb["metrics"] and ra["actions"] == rb["actions"]
    assert rb["simulator"]["replayed_from_journal"] >= kept > 0


def test_resume_refuses_a_journal_of_another_run(cli, tmp_path):
    symbolic = ("--sim", "symbolic", "--policy", "domain-action")
    code, _, _ = cli("ground", "cover", "--out", tmp_path, "-q", *symbolic)
    assert code == 0
    code, _, err = cli("ground", "cover", "--out", tmp_path, "-q", "--resume", "--seed", "1", *symbolic)
    assert code == 1 and "different run" in err and "Traceback" not in err


def test_a_second_run_writing_to_the_same_directory_is_refused(tmp_path):
    from cabto.errors import InputError
    from cabto.grounding.journal import Journal

    first = Journal(tmp_path / "journal.jsonl", {"run": 1})
    with pytest.raises(InputError, match="another cabto run is writing to this directory"):
        Journal(tmp_path / "journal.jsonl", {"run": 1})
    first.close()
    Journal(tmp_path / "journal.jsonl", {"run": 1}, resume=True).close()  # free again once closed


def test_ground_on_the_symbolic_simulator_through_the_cli(cli, tmp_path):
    code, _, err = cli("ground", "cover", "--sim", "symbolic", "--policy", "domain-action", "--out", tmp_path, "-q")
    assert code == 0, err
    rep = json.loads((tmp_path / "report.json").read_text())
    assert rep["settings"]["simulator"] == "symbolic" and rep["metrics"]["csr"] == 1.0
    assert rep["dropped"] == []  # every grounded Cover action is usable from the initial state


@pytest.mark.parametrize("args, message", [
    (["--lm", "nope"], "no LM backend named 'nope'"),
    (["--export", "pdf"], "unknown export 'pdf'"),
    (["--sim", "nope"], "no simulator named 'nope'"),
    (["--policy", "domain-action"], "cannot run in simulator 'pybullet'"),
    (["--executor", "spark"], "expected one of auto, in-process, pool, ray"),
])
def test_ground_bad_options_are_clear_errors(cli, tmp_path, args, message):
    code, _, err = cli("ground", "cover", "--out", tmp_path, *args)
    assert code != 0 and message in err and "Traceback" not in err


@pytest.mark.slow
def test_naive_algorithm_1_is_exhaustive_and_honest_about_its_cost():
    from cabto.grounding.naive import naive_grounding, space_size

    ts = load_taskset(_path("cover"))
    reg = PluginRegistry()
    pts = {"domain-action": reg.create("policy", "domain-action")}
    with InProcessExecutor(WorkerSpec(_path("cover"), "symbolic")) as ex:
        full = naive_grounding(ts, policy_types=pts, runner=Runner(ex), max_models=10_000)
        cut = naive_grounding(ts, policy_types=pts, runner=Runner(ex), max_models=100)
    # four skills over two typed arguments each: 4 condition atoms for the place typings and
    # 3 for the surface ones (IsEmpty takes a place)
    assert full.space == 2 * space_size(4) + 2 * space_size(3) == full.checked and full.exhausted
    assert full.complete
    truth = reference_models("cover")
    found = {(a.policy.skill, a.model.pre, a.model.add, a.model.delete) for a in full.system.actions}
    for name, ref in truth.items():
        assert (name, ref.pre, ref.add, ref.delete - ref.add) in found, name
    assert cut.checked == 100 and not cut.exhausted


@pytest.mark.slow
def test_same_seed_gives_the_same_domain_in_processes_with_different_string_hashing(tmp_path):
    outs = []
    for h in ("1", "2"):
        out = tmp_path / h
        env = {**os.environ, "PYTHONHASHSEED": h}
        subprocess.run([sys.executable, "-m", "cabto", "ground", "blocks", "--sim", "symbolic", "--policy",
                        "domain-action", "--out", str(out), "-q", "--lm-option", "per_typing=2"],
                       check=True, env=env, capture_output=True)
        outs.append(out)
    assert (outs[0] / "domain.pddl").read_bytes() == (outs[1] / "domain.pddl").read_bytes()
    ra, rb = (json.loads((o / "report.json").read_text()) for o in outs)
    assert ra["metrics"] == rb["metrics"] and ra["attempts"] == rb["attempts"]


def test_refinement_specializes_an_argument_when_no_atom_explains_the_failures():
    from cabto.core.system import policy_args, policy_call
    from cabto.plugins.contexts import ExecutionContext, StartOutcome

    model = reference_models("cover")["PlaceOnSurface"].__class__(
        name="Place", parameters=reference_models("cover")["PickFromPlace"].parameters,
        pre=frozenset({parse_atom("IsHolding(?x)")}), add=frozenset({parse_atom("On(?x, ?p)")}),
        delete=frozenset({parse_atom("IsHolding(?x)")}), description="skill: place [policy type scripted]")
    start = ["IsHolding(a)", "IsEmpty(place_a)", "IsEmpty(place_b)"]
    outcomes = [StartOutcome(args=["a", p], start=start, final=start, consistent=ok)
                for p, ok in [("place_a", True), ("place_b", False), ("place_a", True), ("place_b", False),
                              ("place_a", True), ("place_c", True)]]
    ctx = ExecutionContext(action="Place", model={}, policy={}, n_starts=6, outcomes=outcomes)
    out = refine(model, [ctx])
    assert isinstance(out, list) and [m.name for m in out] == ["Place_place_a"]  # place_c: one start only
    (m,) = out
    assert [p.name for p in m.parameters] == ["?x"] and parse_atom("On(?x, place_a)") in m.add
    assert policy_call(m) == ("place", ("?x", "place_a")) and policy_args(m, ("b",)) == ("b", "place_a")
    # the domain declares the constant once and Fast Downward-ready PDDL comes out
    ts = load_taskset(_path("cover"))
    assert [o.name for o in ts.domain([m]).constants] == ["place_a"]


def test_a_task_set_with_an_unseen_vocabulary_grounds_on_pybullet(cli, tmp_path):
    """Names the simulator has never seen (At, Grasped, GripperFree, Vacant; fruit on mats): the
    scene and the predicates' physical roles come from types, names and meanings, and the offline
    proposer learns the models from scratch."""
    from conftest import DATA

    code, _, err = cli("ground", DATA / "dev_sorting.yaml", "--out", tmp_path, "-q", "--jobs", "2")
    assert code == 0, err
    rep = json.loads((tmp_path / "report.json").read_text())
    assert rep["metrics"]["csr"] == 1.0
    models = {a["model"]["name"]: a["model"] for a in json.loads((tmp_path / "system.json").read_text())["actions"]}
    place = next(m for n, m in models.items() if n.startswith("Place") and "Vacant(?s)" in m["pre"])
    assert "At(?x, ?s)" in place["add"] and "Vacant(?s)" in place["del"]


@pytest.mark.slow
def test_an_unseen_dual_arm_task_set_needs_and_learns_a_handover(cli, tmp_path):
    from conftest import DATA

    code, _, err = cli("ground", DATA / "dev_transfer.yaml", "--out", tmp_path, "-q", "--jobs", "2")
    assert code == 0, err
    rep = json.loads((tmp_path / "report.json").read_text())
    assert rep["metrics"]["csr"] == 1.0
    assert any(step.startswith("Handover(") for step in rep["metrics"]["goals"]["across"]["plan"])


@pytest.mark.slow
def test_an_unseen_two_arm_set_lifts_a_crate_onto_a_pallet_and_deploys(cli, tmp_path):
    """Arms named by letters, Grips/Free/RestsOn, a crate only two arms lift and a pallet on the table
    between the arms: grounded with every goal solvable, the crate put on the pallet together (the
    model specialised to the pallet), no arm working at the other arm's bench, and every goal reached
    on the robot."""
    from conftest import DATA

    code, _, err = cli("ground", DATA / "dev_pallet.yaml", "--out", tmp_path / "g", "-q", "--jobs", "2")
    assert code == 0, err
    rep = json.loads((tmp_path / "g" / "report.json").read_text())
    assert rep["metrics"]["csr"] == 1.0
    assert any(s.startswith("PlaceTogether") and "pallet" in s for s in rep["metrics"]["goals"]["easy"]["plan"])
    ts = load_taskset(DATA / "dev_pallet.yaml")
    from cabto.io.pddl import bind_to_taskset as bind
    from cabto.planning.instantiate import instantiate

    bench = {"arm_a": "bench_b", "arm_b": "bench_a"}  # the other arm's bench
    for a in instantiate(bind(load_domain(tmp_path / "g" / "domain.pddl"), ts), ts.tasks()[0], distinct=True).actions:
        arms = [x for x in a.args if x in bench]
        assert len(arms) != 1 or bench[arms[0]] not in {x for atom in a.add | a.delete for x in atom.args}, a.name
    code, out, err = cli("run", DATA / "dev_pallet.yaml", "--system", tmp_path / "g" / "system.json",
                         "--out", tmp_path / "r")
    assert code == 0, err
    run = json.loads((tmp_path / "r" / "run.json").read_text())
    assert run["goals"] and all(g["success"] for g in run["goals"]), run["goals"]


@pytest.mark.slow
def test_an_unseen_lab_bench_pours_from_a_beaker_into_a_flask_and_deploys(cli, tmp_path):
    """Glassware, Brimming/HalfFilled/Dry and a meaning "holds no water": the flask and the beaker are
    vessels (a fill level is said of their type), the levels are read from the meanings, and the wide
    beaker pours into the narrow flask on the robot (its centre placed over the flask, not the grasp
    point; its first tilt short of where it flows)."""
    from conftest import DATA

    code, _, err = cli("ground", DATA / "dev_lab.yaml", "--out", tmp_path / "g", "-q", "--jobs", "2")
    assert code == 0, err
    rep = json.loads((tmp_path / "g" / "report.json").read_text())
    assert rep["metrics"]["csr"] == 1.0
    code, out, err = cli("run", DATA / "dev_lab.yaml", "--system", tmp_path / "g" / "system.json",
                         "--out", tmp_path / "r")
    assert code == 0, err
    run = json.loads((tmp_path / "r" / "run.json").read_text())
    assert all(g["success"] for g in run["goals"]), run["goals"]
    assert any(a.startswith("Pour") for a in run["goals"][0]["actions"])


def _ground_and_deploy(cli, tmp_path, path, seeds=(0,)):
    code, _, err = cli("ground", path, "--out", tmp_path / "g", "-q", "--jobs", "2")
    assert code == 0, err
    rep = json.loads((tmp_path / "g" / "report.json").read_text())
    assert rep["metrics"]["csr"] == 1.0
    runs = []
    for seed in seeds:
        code, out, err = cli("run", path, "--system", tmp_path / "g" / "system.json", "--seed", str(seed),
                             "--out", tmp_path / f"r{seed}")
        assert code == 0, err
        run = json.loads((tmp_path / f"r{seed}" / "run.json").read_text())
        assert all(g["success"] for g in run["goals"]), run["goals"]
        runs.append(run)
    return rep, runs


def test_an_unseen_filing_cabinet_files_two_folders_into_its_drawer_and_deploys(cli, tmp_path):
    """A drawer (a prismatic joint) in words the code has not seen: Free(), Carrying, Lies, Filed,
    PulledOut/PushedIn; it grounds and the robot files both folders and slides the drawer shut."""
    from conftest import DATA

    rep, (run,) = _ground_and_deploy(cli, tmp_path, DATA / "dev_filing.yaml")
    hard = next(g for g in run["goals"] if g["goal"] == "hard")
    assert {"Filed(invoices, cabinet)", "Filed(receipts, cabinet)", "PushedIn(cabinet)"} <= set(hard["final_state"])
    assert any(a.startswith("Open") for a in hard["actions"]) and any(a.startswith("Close") for a in hard["actions"])


def test_an_unseen_workshop_with_three_tables_around_one_arm_grounds_and_deploys(cli, tmp_path):
    """A workbench in front of the arm, a shelf on its left and a rack on its right (their words say
    which side), tools tidied between them, in words the code has not seen."""
    from conftest import DATA

    rep, (run,) = _ground_and_deploy(cli, tmp_path, DATA / "dev_workshop.yaml")
    hard = next(g for g in run["goals"] if g["goal"] == "hard")
    assert {"StoredOn(hammer, rack)", "StoredOn(wrench, shelf)", "StoredOn(chisel, rack)"} <= set(hard["final_state"])


def test_an_unseen_dairy_fills_a_glass_to_the_level_each_goal_asks_and_deploys(cli, tmp_path):
    """Brim/Half/Dry of cream ("holds no cream" is a level, whatever the liquid): half full in one
    pour, full in two, the jug emptied; every goal reached on the robot."""
    from conftest import DATA

    rep, (run,) = _ground_and_deploy(cli, tmp_path, DATA / "dev_dairy.yaml")
    final = {g["goal"]: set(g["final_state"]) for g in run["goals"]}
    assert "Half(glass)" in final["half"] and "Brim(glass)" in final["full"] and "Dry(jug)" in final["emptied"]
    assert sum(a.startswith("Pour") for a in next(g for g in run["goals"] if g["goal"] == "full")["actions"]) == 2


@pytest.mark.slow
def test_an_unseen_biolab_loads_a_centrifuge_stores_tips_and_decants_and_deploys(cli, tmp_path):
    """Twelve objects at one arm, in words the code has not seen: vials go into a centrifuge (an
    appliance: door, interior, button; "runs", "is off") that is then started, pipette tips into a
    cold store's drawer, buffer decanted from a flask into a tube; every goal is reached."""
    from conftest import DATA

    rep, (run,) = _ground_and_deploy(cli, tmp_path, DATA / "dev_biolab.yaml")
    goals = {g["goal"]: set(g["final_state"]) for g in run["goals"]}
    assert {"Loaded(vial_1, centrifuge)", "Loaded(vial_2, centrifuge)", "Sealed(centrifuge)",
            "Spinning(centrifuge)"} <= goals["spin"]
    assert {"Loaded(tip_box, cryo)", "Sealed(cryo)"} <= goals["store"] and "PartFilled(tube)" in goals["decant"]


@pytest.mark.slow
def test_an_unseen_greenhouse_waters_a_planter_from_a_watering_can_and_deploys(cli, tmp_path):
    """Twelve objects on the mobile platform, in words the code has not seen: seedlings potted on,
    tools into a shed (a door), a grow light switched on, and a planter watered from a can that only
    Soaked/Moist/Parched say are vessels. The pour is learned (it refuses a can not held or a planter
    elsewhere than ?s, and exploration starts it where neither holds only from what the skill says
    it needs), and every goal is reached."""
    from conftest import DATA

    rep, (run,) = _ground_and_deploy(cli, tmp_path, DATA / "dev_greenhouse.yaml")
    goals = {g["goal"]: g for g in run["goals"]}
    assert "Moist(planter)" in goals["water"]["final_state"]
    assert any(a.startswith("Pour") for a in goals["water"]["actions"])
    assert {"Kept(trowel, shed)", "DoorShut(shed)"} <= set(goals["tools"]["final_state"])


@pytest.mark.slow
def test_an_unseen_library_names_the_support_first_and_its_arm_and_deploys(cli, tmp_path):
    """One arm the task set names (Carries(arm, book), Idle(arm)), a predicate that names the
    support first (Supports(desk, book): "the item lies on top of the furniture"), a card
    catalogue's drawer that "slides out" and is "pushed in", a repair bin and a lamp. It grounds,
    the exported domain keeps the task set's own order, and every goal is reached."""
    from conftest import DATA

    rep, (run,) = _ground_and_deploy(cli, tmp_path, DATA / "dev_library.yaml")
    goals = {g["goal"]: set(g["final_state"]) for g in run["goals"]}
    assert {"Supports(shelf, atlas)", "Supports(shelf, novel)", "Supports(shelf, poems)"} <= goals["shelve"]
    assert {"FiledIn(card_a, catalogue)", "FiledIn(card_b, catalogue)", "SlidIn(catalogue)"} <= goals["index"]
    domain = (tmp_path / "g" / "domain.pddl").read_text().lower()
    assert "(supports ?s ?x)" in domain and "(carries ?r ?x)" in domain


@pytest.mark.slow
def test_an_unseen_bar_pours_into_a_glass_a_counter_supports_and_deploys(cli, tmp_path):
    """A named arm (Grasps(robot, thing)), Supports(counter, glass) and Contains(fridge, lemon)
    naming the support and the container first, a pour whose needs are said in that order
    (Supports(?s, ?to)), a fridge, and a tray things stand on; every goal is reached."""
    from conftest import DATA

    rep, (run,) = _ground_and_deploy(cli, tmp_path, DATA / "dev_bar.yaml")
    goals = {g["goal"]: set(g["final_state"]) for g in run["goals"]}
    assert "HalfFull(glass_1)" in goals["pour"] and {"Supports(counter, lemon)", "DoorClosed(fridge)"} <= goals["lemon"]
    assert "(supports ?s ?to)" in (tmp_path / "g" / "domain.pddl").read_text().lower()


@pytest.mark.slow
def test_an_unseen_pharmacy_restocks_twelve_packs_three_into_a_cooler_and_deploys(cli, tmp_path):
    """Twelve packs at one arm, in words the code has not seen (Clutches, Stocked, Chilled, Ajar,
    Sealed), four of them into a cooler with a door and a twelve-atom goal: it grounds (CSR 0 %
    when a cooler held two and sampled starts filled it) and every goal is reached."""
    from conftest import DATA

    rep, (run,) = _ground_and_deploy(cli, tmp_path, DATA / "dev_pharmacy.yaml")
    goals = {g["goal"]: set(g["final_state"]) for g in run["goals"]}
    assert {f"Chilled(pack_{i}, cooler)" for i in (7, 8, 9, 12)} | {"Sealed(cooler)"} <= goals["restock"]
    assert {"Stocked(pack_10, shelf_a)", "Stocked(pack_6, shelf_b)"} <= goals["restock"]


@pytest.mark.slow
def test_an_unseen_mailroom_hands_letters_over_into_pigeonholes_and_deploys(cli, tmp_path):
    """Two arms in words the code has not seen: letters from the intake desk at one arm into the
    pigeonholes (places only Vacant(slot) and their words say are places) on the dispatch desk at
    the other; it grounds and all four are filed."""
    from conftest import DATA

    rep, (run,) = _ground_and_deploy(cli, tmp_path, DATA / "dev_mailroom.yaml")
    goals = {g["goal"]: set(g["final_state"]) for g in run["goals"]}
    assert {"Filed(letter_a, slot_1)", "Filed(letter_b, slot_2)", "Filed(letter_c, slot_3)",
            "Filed(letter_d, slot_4)"} <= goals["all"]


@pytest.mark.slow
def test_an_unseen_two_arm_bakery_works_the_fixture_beside_each_arm_and_deploys(cli, tmp_path):
    """Two arms, an oven (a door, an interior, a button) beside one and a drawer cabinet beside the
    other, in words the code has not seen: each is opened, filled, shut (and the oven started) by the
    arm beside it only, and a roll is handed across; every goal is reached for two layout seeds."""
    from conftest import DATA

    rep, runs = _ground_and_deploy(cli, tmp_path, DATA / "dev_bakery.yaml", seeds=(0, 1))
    for run in runs:
        goals = {g["goal"]: g for g in run["goals"]}
        assert {"Inside(bun, oven)", "Shut(oven)", "Baking(oven)"} <= set(goals["bake"]["final_state"])
        assert all("righty" not in a for a in goals["bake"]["actions"])  # lefty's oven
        assert all("lefty" not in a for a in goals["file"]["actions"])   # righty's drawer
        assert any(a.startswith("Handover") for a in goals["pass"]["actions"])


@pytest.mark.slow
def test_an_unseen_mobile_kitchen_heats_a_bowl_and_pours_milk_and_deploys(cli, tmp_path):
    """The issue's mobile kitchen: a bowl goes In the microwave (an appliance with a door, an interior
    and a button), which is started; milk is poured from a jug into a mug (half full) at the counter.
    Grounds with CSR 100 % and every goal is reached on the robot for three layout seeds."""
    from conftest import DATA

    rep, runs = _ground_and_deploy(cli, tmp_path, DATA / "dev_kitchen.yaml", seeds=(0, 1, 2))
    for run in runs:
        hard = next(g for g in run["goals"] if g["goal"] == "hard")
        assert {"Inside(bowl, microwave)", "Running(microwave)", "HalfOfMilk(mug)"} <= set(hard["final_state"])


def test_refinement_drops_an_add_effect_that_no_run_ever_produced():
    """An unverified add (the paper's Table 3): the starts that looked consistent had the atom true
    already, the others missed it; no finished run made it true. Refinement drops it."""
    from dataclasses import replace

    from cabto.plugins.contexts import ExecutionContext, StartOutcome

    good = reference_models("cover")["PickFromPlace"]
    bad = replace(good, add=good.add | {parse_atom("On(c, place_c)")})
    outcomes = []
    for _i, (x, p, c_there) in enumerate([("a", "place_a", True), ("b", "place_b", False), ("a", "place_b", False),
                                        ("b", "place_a", True), ("a", "place_a", False)]):
        start = {"IsHandEmpty()", f"On({x}, {p})"} | ({"On(c, place_c)"} if c_there else {"IsEmpty(place_c)"})
        final = (start - {"IsHandEmpty()", f"On({x}, {p})"}) | {f"IsHolding({x})", f"IsEmpty({p})"}
        outcomes.append(StartOutcome(args=[x, p], start=sorted(start), final=sorted(final), consistent=c_there,
                                     missing_adds=[] if c_there else ["On(c, place_c)"]))
    ctx = ExecutionContext(action=good.name, model={}, policy={}, n_starts=5, outcomes=outcomes)
    fixed = refine(bad, [ctx])
    assert fixed is not None and fixed.add == good.add and fixed.pre == good.pre


def test_an_action_no_reachable_state_allows_is_not_exported():
    """Lifting an item off a place, in a domain that can never put one there: vacuous, and named."""
    from cabto.core import ActionSchema, Parameter
    from cabto.grounding.outputs import vacuous_actions

    ts = load_taskset(builtin_taskset_dir() / "cover.yaml")
    ref = bind_to_taskset(load_domain(reference_domain_path("cover")), ts).schemas
    pick_place = next(s for s in ref if s.name == "PickFromPlace")
    no_place = [s for s in ref if s.name != "PlaceOnPlace"]
    assert vacuous_actions(ts.domain(ref), ts.tasks()) == {}
    assert set(vacuous_actions(ts.domain(no_place), ts.tasks())) == {"PickFromPlace"}
    lift = ActionSchema("LiftOffPlace", (Parameter("?x", "item"), Parameter("?p", "place")),
                        frozenset({parse_atom("On(?x, ?p)")}), frozenset({parse_atom("IsHolding(?x)")}),
                        frozenset({parse_atom("On(?x, ?p)")}))
    why = vacuous_actions(ts.domain(no_place + [lift]), ts.tasks())
    assert set(why) == {"PickFromPlace", "LiftOffPlace"} and "no state reachable" in why["LiftOffPlace"]
    assert pick_place.name in why


def test_static_preconditions_that_say_nothing_are_not_exported_and_those_that_restrict_stay():
    """Pour's reference as grounded models: the nullary fact ``CupNeedGraspAndSupport()`` of the
    initial state holds wherever anything can happen, so no exported action keeps it; ``CanGrasp(?r,
    ?x)`` is what stops an arm picking a cup, so ``Pick`` keeps it; the actions apply in exactly the
    same reachable states."""
    from cabto.grounding.outputs import exported_domain
    from cabto.planning.instantiate import instantiate

    ts = load_taskset(builtin_taskset_dir() / "pour.yaml")
    ref = bind_to_taskset(load_domain(reference_domain_path("pour")), ts).schemas
    domain, vacuous, statics = exported_domain(ts, ref)
    assert vacuous == {}
    by = {s.name: s for s in domain.schemas}
    assert all(parse_atom("CupNeedGraspAndSupport()") not in s.pre for s in domain.schemas)
    assert parse_atom("CanGrasp(?r, ?x)") in by["Pick"].pre
    pours = {s.name for s in ref if s.name.startswith("Pour")}
    assert len(pours) == 6 and statics == {p: ["CupNeedGraspAndSupport()"] for p in pours}
    before, after = (frozenset((a.schema, a.args) for a in instantiate(d, ts.tasks()[0], distinct=True).actions)
                     for d in (ts.domain(ref), domain))
    assert before == after
    # and a domain with no static atoms is left as it is
    cover = load_taskset(builtin_taskset_dir() / "cover.yaml")
    cref = bind_to_taskset(load_domain(reference_domain_path("cover")), cover).schemas
    assert exported_domain(cover, cref)[0].schemas == cover.domain(cref).schemas


def test_failures_one_object_explains_are_suspects_and_chance_failures_are_not():
    from cabto.grounding.loop import _suspect_arguments
    from cabto.plugins.contexts import ExecutionContext, StartOutcome

    def ctx(runs):
        outs = [StartOutcome(args=list(a), start=[], final=[], consistent=ok) for a, ok in runs]
        return ExecutionContext(action="PlaceTogether", model={}, policy={}, n_starts=len(outs),
                                consistent_starts=sum(ok for _, ok in runs), outcomes=outs)

    side = ("l", "r", "box", "left_table")
    systematic = ctx([(("l", "r", "box", "center_table"), True), (side, False), (side, False),
                      (("l", "r", "box", "box_board"), True), (("l", "r", "box", "center_table"), True)])
    assert _suspect_arguments(systematic) == [side]
    # one failure, but the same objects also succeeded: chance, nothing to confirm
    chance = ctx([(("a", "place_a"), True), (("a", "place_b"), False), (("b", "place_b"), True),
                  (("a", "place_c"), True)])
    assert _suspect_arguments(chance) == []
    # an arm at the other arm's table, twice (pooled over attempts): each arm and each table also succeed
    pair = ctx([(("left", "x", "left_table"), True), (("right", "x", "left_table"), False),
                (("right", "y", "right_table"), True), (("left", "y", "right_table"), True),
                (("right", "y", "left_table"), False), (("left", "x", "left_table"), True)])
    assert _suspect_arguments(pair) == [("right", "x", "left_table"), ("right", "y", "left_table")]


def test_refinement_splits_a_model_merged_across_two_arms_before_specialising_to_constants():
    """Placing with either arm on any surface: each arm works at its own table and the shared one and
    fails at the other's, so no atom tells success from failure (the arm does not stand at the center
    table, where most successes were) and no one surface does either: one model per arm type, each refined on its own."""
    from dataclasses import replace

    from cabto.plugins.contexts import ExecutionContext, StartOutcome

    ts = load_taskset(_path("storage"))
    place = reference_models("storage")["Put"]
    model = replace(place, name="Place", pre=place.pre - {parse_atom("On(?r, ?s)")})
    stands = ["On(left_franka, left_table)", "On(right_franka, right_table)"]
    runs = [(r, s, ok) for r, own, other in (("left_franka", "left_table", "right_table"),
                                             ("right_franka", "right_table", "left_table"))
            for s, ok in ((own, True), ("center_table", True), ("center_table", True), ("center_table", True),
                          (other, False))]
    outs = [StartOutcome(args=[r, "left_lego", s], start=stands + [f"IsHolding({r}, left_lego)"],
                         final=stands + ([f"On(left_lego, {s})", f"IsHandEmpty({r})"] if ok else
                                         [f"IsHolding({r}, left_lego)"]),
                         consistent=ok, steps=500 if ok else 0) for r, s, ok in runs]
    ctx = ExecutionContext(action="Place", model={}, policy={}, n_starts=10, consistent_starts=8, outcomes=outs)
    out = refine(model, [ctx], ts)
    assert [(m.name, m.parameters[0].type) for m in out] == [("Place_left_arm", "left_arm"),
                                                           ("Place_right_arm", "right_arm")]
    assert all(m.pre == model.pre and m.add == model.add for m in out)
    assert refine(model, [ctx]) != out  # without the task set's types there is nothing to split by


def test_a_policy_that_refused_before_moving_is_not_excused_by_min_rate():
    from cabto.grounding.loop import _refusals
    from cabto.plugins.contexts import ExecutionContext, StartOutcome

    outs = [StartOutcome(args=["left", "x", "left_table"], start=[], final=[], consistent=True, steps=700)] * 4
    refused = StartOutcome(args=["left", "x", "right_table"], start=[], final=[], consistent=False, steps=0,
                           error="x is on right_table, outside left's workspace (left_table)")
    slipped = StartOutcome(args=["left", "x", "left_table"], start=[], final=[], consistent=False, steps=640,
                           error="left: the gripper closed without grasping x")
    ctx = ExecutionContext(action="Place", model={}, policy={}, n_starts=5, consistent_starts=4, outcomes=outs + [refused])
    assert _refusals(ctx) == [refused.error]
    noisy = ctx.model_copy(update={"outcomes": outs + [slipped]})
    assert _refusals(noisy) == []  # a grasp that slipped is physics: 4/5 may pass


@pytest.mark.slow
def test_storage_grounds_what_each_arm_can_do_where_it_works_and_held_out_goals_are_reached(tmp_path):
    """Storage with each arm's workspace (its own table and the center table): the exported domain puts
    the big box down only where both arms reach, lets no arm pick from or put on the other arm's table,
    agrees with the reference on exploration walks, and plans and reaches held-out goals on the robot."""
    from cabto.evaluation.compare import compare_domains
    from cabto.evaluation.heldout import draw_goals, heldout_rows
    from cabto.grounding.pipeline import ground_taskset
    from cabto.io.system_file import load_system
    from cabto.io.taskset import resolve_taskset_path
    from cabto.planning.instantiate import instantiate

    run = ground_taskset(resolve_taskset_path("storage"), tmp_path, jobs=2, entry_points=False)
    assert run.report["metrics"]["csr"] == 1.0
    ts = load_taskset(resolve_taskset_path("storage"))
    exported = bind_to_taskset(load_domain(tmp_path / "domain.pddl"), ts)
    own = {"left_franka": "left_table", "right_franka": "right_table"}
    for a in instantiate(exported, ts.tasks()[0], distinct=True).actions:
        box_on = {x.args[1] for x in a.add if x.predicate == "On" and x.args[0] == "center_big_box"}
        assert not box_on & {"left_table", "right_table"}, a.name
        arms = [x for x in a.args if x in own]
        tables = {x.args[1] for x in a.add | a.delete if x.predicate == "On" and x.args[1] in own.values()}
        if len(arms) == 1:
            assert tables <= {own[arms[0]]}, a.name
    ref = ts.domain(bind_to_taskset(load_domain(reference_domain_path("storage")), ts).schemas)
    assert compare_domains(exported, ref, ts.tasks()[0])["walk"]["f1"] >= 0.9
    _, system = load_system(tmp_path / "system.json", ts)
    reg = PluginRegistry(entry_points=False)
    sim = reg.create("simulator", "pybullet")
    try:
        rows = heldout_rows(ts, system, tmp_path, draw_goals(ts, ref, 10, seed=0), sim=sim,
                            policy_types={"scripted": reg.create("policy", "scripted")})
    finally:
        sim.close()
    planned = [r for r in rows if r["planned"]]
    assert len(planned) >= 9 and sum(r["reached"] for r in planned) >= 9, [r["reason"] for r in rows]
    assert all("unsolvable" in r["reason"] for r in rows if not r["planned"])  # honest: not claimed


def test_failures_a_missing_precondition_explains_are_not_accepted():
    """Placing on a place: the one failure is the start where the place was not empty (4/5 is above
    min_rate, but IsEmpty(?s) tells the failure from the successes)."""
    from cabto.core import ActionSchema
    from cabto.grounding.loop import _missing_precondition
    from cabto.plugins.contexts import ExecutionContext, StartOutcome

    m = ActionSchema.from_dict({"name": "Place", "parameters": [["?x", "item"], ["?s", "place"]],
                                "pre": ["IsHolding(?x)"], "add": ["On(?x, ?s)", "IsHandEmpty()"],
                                "del": ["IsHolding(?x)", "IsEmpty(?s)"]})

    def run(x, s, empty, ok, extra=()):
        start = [f"IsHolding({x})", "On(b, table)", *extra] + ([f"IsEmpty({s})"] if empty else [])
        return StartOutcome(args=[x, s], start=start, final=[], consistent=ok)

    outs = [run("a", "place_a", True, True), run("a", "place_b", True, True, ["IsEmpty(place_c)"]),
            run("c", "place_a", True, True), run("a", "place_c", False, False), run("b", "place_b", True, True)]
    ctx = ExecutionContext(action="Place", model={}, policy={}, n_starts=5, consistent_starts=4, outcomes=outs)
    assert [str(a) for a in _missing_precondition(m, ctx)] == ["IsEmpty(?s)"]
    flaky = outs[:3] + [run("a", "place_c", True, False), outs[4]]
    assert _missing_precondition(m, ctx.model_copy(update={"outcomes": flaky})) == []


def test_an_action_the_same_as_another_but_for_its_name_is_exported_once():
    """Two actions alike but for their names reach the export (dropping static preconditions can make
    them so): the domain keeps the first name and says why the other is not there; an action that
    differs in anything is kept."""
    from dataclasses import replace

    from cabto.grounding.outputs import exported_domain

    ts = load_taskset(builtin_taskset_dir() / "cover.yaml")
    ref = bind_to_taskset(load_domain(reference_domain_path("cover")), ts).schemas
    place = next(s for s in ref if s.name == "PlaceOnPlace")
    twin = replace(place, name="PlaceOnPlace_2")
    other = replace(place, name="PlaceOnPlace_3", cost=2.0)
    domain, dropped, _ = exported_domain(ts, list(ref) + [twin, other])
    names = [s.name for s in domain.schemas]
    assert names == [s.name for s in ref] + ["PlaceOnPlace_3"]
    assert dropped == {"PlaceOnPlace_2": "the same model as PlaceOnPlace"}
