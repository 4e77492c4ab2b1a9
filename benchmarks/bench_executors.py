"""Executor benchmark: consistency-check throughput with 1 and 2 workers for the process pool and
Ray, against in-process execution measured in the same run, and each executor's per-unit overhead.

    python benchmarks/bench_executors.py            # 3 repetitions, medians
    python benchmarks/bench_executors.py --reps 1

Throughput: 40 PyBullet consistency checks (Cover's PickFromSurface, 2 starts each). Overhead:
400 near-empty units (probes in the example plugin's symbolic world, about 0.1 ms of work each),
so the time per unit is what the executor itself costs (submission, pickling, result transport).
Worker start-up (spawning processes, ray.init, loading the scene) is excluded: each executor is
warmed with one batch first.
"""

from __future__ import annotations

import argparse
import os
import random
import statistics
import sys
import time

os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")


def check_units(n: int):
    from cabto.grounding.work import CheckUnit
    from cabto.io.pddl import bind_to_taskset, load_domain
    from cabto.io.taskset import builtin_taskset_dir, load_taskset, reference_domain_path
    from cabto.plugins import PluginRegistry

    ts = load_taskset(builtin_taskset_dir() / "cover.yaml")
    model = {s.name: s for s in bind_to_taskset(load_domain(reference_domain_path("cover")), ts).schemas}
    pt = PluginRegistry(entry_points=False).create("policy", "scripted")
    skill = {s.name: s for s in pt.skills(ts)}["pick"]
    return [CheckUnit(model["PickFromSurface"], pt.sample(skill, random.Random(0)), 2, seed) for seed in range(n)]


def probe_units(n: int):
    from cabto.plugins import Probe

    return [Probe("domain-action", "PickFromSurface", ("a", "table"), seed=i) for i in range(n)]


def timed(ex, units, reps: int) -> float:
    ex.map(units[: max(2, ex.workers * 2)])  # warm: workers started, scenes loaded
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        ex.map(units)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=3)
    args = ap.parse_args()
    from cabto.grounding.executor import make_executor
    from cabto.grounding.work import WorkerSpec
    from cabto.io.taskset import builtin_taskset_dir

    cover = str(builtin_taskset_dir() / "cover.yaml")
    try:
        import ray
    except ImportError:
        ray = None
    configs = [("in-process", 1), ("pool", 1), ("pool", 2)] + ([("ray", 1), ("ray", 2)] if ray else [])
    checks = check_units(40)
    rows = []
    for name, jobs in configs:
        if name == "ray":
            ray.init(num_cpus=jobs, include_dashboard=False, log_to_driver=False, logging_level="ERROR")
        with make_executor(WorkerSpec(cover), jobs, name) as ex:
            t_check = timed(ex, checks, args.reps)
        try:
            import cabto_example  # noqa: F401
            with make_executor(WorkerSpec(cover, "symbolic"), jobs, name) as ex:
                probes = probe_units(400)
                t_probe = timed(ex, probes, args.reps) / len(probes)
        except ImportError:
            t_probe = float("nan")
        if name == "ray":
            ray.shutdown()
        rows.append((name, jobs, len(checks) / t_check, t_probe))
    base = rows[0][2]
    base_unit = rows[0][3]
    print(f"\nconsistency checks per second (40 checks x 2 starts, PyBullet Cover), medians of {args.reps}")
    print(f"{'executor':<11} {'workers':>7} {'checks/s':>9} {'vs in-process':>14} {'per-unit overhead':>18}")
    for name, jobs, cps, unit in rows:
        print(f"{name:<11} {jobs:>7} {cps:>9.2f} {cps / base:>13.2f}x {1000 * (unit - base_unit):>15.2f} ms")
    print(f"(in-process per-unit time on near-empty units: {1000 * base_unit:.3f} ms; overhead is the excess)")


if __name__ == "__main__":
    sys.exit(main())
