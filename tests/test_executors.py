"""Executors: in-process, process pool and Ray give identical results; crashed or hung workers are
replaced and their units retried."""

import json
import os
import random
import signal

import pytest

from cabto.grounding.executor import InProcessExecutor, PoolExecutor, make_executor
from cabto.grounding.pipeline import ground_taskset
from cabto.grounding.work import CheckUnit, WorkerSpec
from cabto.io.pddl import bind_to_taskset, load_domain
from cabto.io.taskset import builtin_taskset_dir, load_taskset, reference_domain_path
from cabto.plugins import PluginRegistry

# With pytest-xdist (README's test command), one worker runs every Ray test (two local Ray clusters at
# once fight over the machine) and shares the module's fixtures.
pytestmark = pytest.mark.xdist_group("ray")

COVER = str(builtin_taskset_dir() / "cover.yaml")


def check_units(n):
    """``n`` consistency checks of Cover's reference PickFromSurface, each with its own seed."""
    ts = load_taskset(COVER)
    model = {s.name: s for s in bind_to_taskset(load_domain(reference_domain_path("cover")), ts).schemas}
    pt = PluginRegistry(entry_points=False).create("policy", "scripted")
    skill = {s.name: s for s in pt.skills(ts)}["pick"]
    return [CheckUnit(model["PickFromSurface"], pt.sample(skill, random.Random(0)), 2, seed) for seed in range(n)]


def digest(results):
    return [json.dumps(r.model_dump(exclude={"time_s"}), sort_keys=True) for r in results]


@pytest.fixture(scope="module")
def reference_results():
    units = check_units(10)
    with InProcessExecutor(WorkerSpec(COVER)) as ex:
        return units, digest(ex.map(units))


def _kill_first_worker_on_first_result(ex, sig=signal.SIGKILL, every=False):
    """On the first result, send ``sig`` to the first worker (or to ``every`` one: a stopped worker
    that happens to be idle would simply never be noticed)."""
    state = {"done": False}

    def on_result(i, r):
        if not state["done"]:
            state["done"] = True
            for pid in ex.worker_pids()[: None if every else 1]:
                os.kill(pid, sig)

    return on_result


def test_pool_replaces_a_killed_worker_and_retries_its_unit(reference_results):
    units, want = reference_results
    with PoolExecutor(WorkerSpec(COVER), 2) as ex:
        got = ex.map(units, _kill_first_worker_on_first_result(ex))
        assert ex.retried >= 1 and ex.failed == 0
    assert digest(got) == want


@pytest.mark.slow
def test_pool_replaces_a_hung_worker(reference_results):
    units, want = reference_results
    # The timeout also covers a fresh worker's start (PyBullet, the scene): 3 s failed a retried unit
    # three times over when CI's other worker was grounding on both cores.
    with PoolExecutor(WorkerSpec(COVER), 2, unit_timeout=10.0) as ex:
        got = ex.map(units, _kill_first_worker_on_first_result(ex, signal.SIGSTOP, every=True))
        assert ex.retried >= 1
    assert digest(got) == want


def test_a_unit_whose_worker_dies_past_its_retries_is_a_failed_check_and_the_run_goes_on(reference_results,
                                                                                          tmp_path):
    from cabto.grounding.journal import Journal
    from cabto.grounding.runner import Runner
    from cabto.grounding.work import unit_key

    units, want = reference_results
    journal = Journal(tmp_path / "journal.jsonl", {"test": 1})
    with PoolExecutor(WorkerSpec(COVER), 1, retries=0) as ex:
        runner = Runner(ex, journal)
        ex_map = ex.map
        ex.map = lambda us, on_result=None: ex_map(us, _chain(on_result, _kill_first_worker_on_first_result(ex)))
        got = runner.run(units[:2])
        assert ex.failed >= 1
    journal.close()
    assert digest(got[:1]) == want[:1]
    assert got[1].failure and "crashed or hung" in got[1].failure and not got[1].outcomes
    assert "the check could not run" in got[1].to_text()
    assert unit_key(units[0]) in journal.entries and unit_key(units[1]) not in journal.entries


def _chain(*callbacks):
    def on_result(i, r):
        for cb in callbacks:
            if cb:
                cb(i, r)
    return on_result


@pytest.mark.slow
def test_grounding_finishes_with_the_same_result_when_a_pool_worker_is_killed_mid_run(tmp_path):
    import multiprocessing
    import threading
    import time

    want = ground_taskset(COVER, tmp_path / "calm").report
    journal = tmp_path / "hit" / "journal.jsonl"
    killed = []

    def killer():
        deadline = time.time() + 60
        while time.time() < deadline and not killed:
            if journal.exists() and len(journal.read_text().splitlines()) > 15:
                kids = multiprocessing.active_children()
                if kids:
                    os.kill(kids[0].pid, signal.SIGKILL)
                    killed.append(kids[0].pid)
            time.sleep(0.01)

    t = threading.Thread(target=killer, daemon=True)
    t.start()
    got = ground_taskset(COVER, tmp_path / "hit", jobs=2).report
    t.join()
    assert killed, "no worker was killed"
    assert got["simulator"]["retried_units"] >= 1 and got["simulator"]["failed_units"] == 0
    assert (tmp_path / "calm" / "domain.pddl").read_bytes() == (tmp_path / "hit" / "domain.pddl").read_bytes()
    assert got["metrics"] == want["metrics"] and got["attempts"] == want["attempts"]


@pytest.fixture(scope="module")
def ray_local():
    import ray  # in the test extra: README's install command brings it

    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, logging_level="ERROR")
    yield
    ray.shutdown()


@pytest.mark.slow
def test_ray_executor_gives_the_in_process_results_and_survives_a_killed_actor(ray_local, reference_results):
    units, want = reference_results
    with make_executor(WorkerSpec(COVER), 2, "ray") as ex:
        assert ex.name == "ray" and len(ex.worker_pids()) == 2
        got = ex.map(units, _kill_first_worker_on_first_result(ex))
        assert ex.retried >= 1 and ex.failed == 0
    assert digest(got) == want


@pytest.mark.slow
def test_the_same_grounding_run_under_every_executor_is_byte_identical(ray_local, tmp_path):
    reports = {}
    for name, jobs in (("in-process", 1), ("pool", 2), ("ray", 2)):
        run = ground_taskset(COVER, tmp_path / name, executor=name, jobs=jobs)
        reports[name] = run.report
        assert run.report["simulator"]["executor"] == {"pool": "process-pool"}.get(name, name)
        assert run.report["simulator"]["workers"] == jobs
    domains = {n: (tmp_path / n / "domain.pddl").read_bytes() for n in reports}
    assert domains["in-process"] == domains["pool"] == domains["ray"]
    for n in ("pool", "ray"):
        assert reports[n]["metrics"] == reports["in-process"]["metrics"]
        assert reports[n]["actions"] == reports["in-process"]["actions"]
        assert reports[n]["attempts"] == reports["in-process"]["attempts"]


POUR = str(builtin_taskset_dir() / "pour.yaml")


def pour_units():
    """Pour's reference PourHalf (poured liquid amplifies the smallest difference in physics) and
    Pick, each checked from two starts."""
    ts = load_taskset(POUR)
    model = {s.name: s for s in bind_to_taskset(load_domain(reference_domain_path("pour")), ts).schemas}
    pt = PluginRegistry(entry_points=False).create("policy", "scripted")
    skill = {s.name: s for s in pt.skills(ts)}
    pour = CheckUnit(model["PourHalf"], pt.sample(skill["pour"], random.Random(0)), 2, 3)
    others = [CheckUnit(model["Pick"], pt.sample(skill["pick"], random.Random(0)), 2, s) for s in (1, 2)]
    return pour, others


@pytest.mark.slow
def test_a_units_result_does_not_depend_on_what_its_worker_ran_before():
    # Bullet's contact order is not in any saved state: after other work a reset used to settle a
    # few ulps differently, enough for poured liquid to end elsewhere (--jobs 2 grounded another
    # system than --jobs 1). Every unit now starts from a newly built scene, so even the bodies'
    # final poses are bitwise the same.
    import pybullet as p

    def poses(ex):
        sim = ex.world.sim
        return [p.getBasePositionAndOrientation(b, physicsClientId=sim.world.cid) for b in sorted(sim.world.names)]

    pour, others = pour_units()
    with InProcessExecutor(WorkerSpec(POUR)) as ex:
        alone = digest(ex.map([pour]))
        alone_poses = poses(ex)
    with InProcessExecutor(WorkerSpec(POUR)) as ex:
        after = digest(ex.map(others + [pour]))
        assert poses(ex) == alone_poses
        assert digest(ex.map([others[0], pour]))[1] == after[2] == alone[0]
    assert len(json.loads(alone[0])["outcomes"]) == 2  # both starts ran


@pytest.mark.slow
def test_images_do_not_change_what_a_unit_observes():
    # units that take no images build the arms without their visual meshes: the physics is the same
    import dataclasses

    pour, _ = pour_units()
    with InProcessExecutor(WorkerSpec(POUR)) as ex:
        plain, seen = ex.map([pour, dataclasses.replace(pour, images=True)])
    assert all(o.before_png for o in seen.outcomes) and not any(o.before_png for o in plain.outcomes)
    strip = {"time_s": True, "outcomes": {"__all__": {"before_png", "after_png"}}}
    assert plain.model_dump(exclude=strip) == seen.model_dump(exclude=strip)
