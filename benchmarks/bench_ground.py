"""Grounding benchmark: CABTO with the offline proposer on the seven paper task sets (PyBullet),
against Algorithm 1 (naive exhaustive search) as the baseline, measured in the same run.

    python benchmarks/bench_ground.py                 # all seven task sets, --jobs 2
    python benchmarks/bench_ground.py --quick         # cover, blocks and tidy_home
    python benchmarks/bench_ground.py --tasksets pour --seeds 0 1 2

Prints per task set the paper's Table 1 figures (ASR, CSR, FC, Acts, Conds,
Steps) with the reference domain's Acts beside them, the smallest consistency
rate of an action, simulator work and wall time; the total wall time; a
determinism check (the same seed with 1 and 2 workers gives a byte-identical
domain.pddl); and the naive baseline on the symbolic Cover world (how many
models each algorithm checks for the same complete system, and the ratio).
"""

from __future__ import annotations

import argparse
import hashlib
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")

TASKSETS = ["cover", "blocks", "handover", "storage", "pour", "tidy_home", "cook_meal"]


def ground(name: str, out: Path, seed: int, jobs: int, **kw):
    from cabto.grounding.loop import GroundingConfig
    from cabto.grounding.pipeline import ground_taskset
    from cabto.io.taskset import resolve_taskset_path

    return ground_taskset(resolve_taskset_path(name), out, config=GroundingConfig(seed=seed), jobs=jobs, **kw)


def reference_acts(name: str) -> int:
    from cabto.io.pddl import load_domain
    from cabto.io.taskset import reference_domain_path

    return len(load_domain(reference_domain_path(name)).schemas)


def table(names: list[str], seeds: list[int], jobs: int, root: Path) -> float:
    print(f"\nCABTO, offline proposer, PyBullet, --jobs {jobs}")
    print(f"{'task set':<10} {'seed':>4} {'ASR':>6} {'CSR':>5} {'FC':>3} {'Acts':>5} {'ref':>4} {'Conds':>6} "
          f"{'Steps':>6} {'min cons.':>9} {'probes':>7} {'checks':>7} {'time s':>7}")
    t_all = time.perf_counter()
    csr = []
    for name in names:
        for seed in seeds:
            run = ground(name, root / f"{name}-{seed}", seed, jobs)
            m, sim = run.report["metrics"], run.report["simulator"]
            rates = [a["consistency"] for a in run.report["actions"]]
            csr.append(m["csr"])
            print(f"{name:<10} {seed:>4} {m['asr']:>6.0%} {m['csr']:>5.0%} {m['fc']:>3} {m['acts']:>5} "
                  f"{reference_acts(name):>4} {m['conds']:>6} {m['steps']:>6} {min(rates, default=0):>9.0%} "
                  f"{sim['probes_run']:>7} {sim['checks_run']:>7} {run.report['time_s']['total']:>7.1f}")
    total = time.perf_counter() - t_all
    print(f"total wall time {total:.1f} s; CSR over all runs {statistics.mean(csr):.0%}")
    return total


def determinism(name: str, root: Path) -> None:
    digests = []
    for jobs in (1, 2):
        ground(name, root / f"det-{jobs}", 0, jobs)
        digests.append(hashlib.sha256((root / f"det-{jobs}" / "domain.pddl").read_bytes()).hexdigest()[:12])
    print(f"\ndeterminism ({name}, seed 0): domain.pddl sha256 with 1 worker {digests[0]}, with 2 workers "
          f"{digests[1]} -> {'identical' if digests[0] == digests[1] else 'DIFFERENT'}")


def naive_vs_cabto(root: Path) -> None:
    from cabto.grounding.executor import InProcessExecutor
    from cabto.grounding.naive import naive_grounding
    from cabto.grounding.runner import Runner
    from cabto.grounding.work import WorkerSpec
    from cabto.io.taskset import load_taskset, resolve_taskset_path
    from cabto.plugins import PluginRegistry

    try:
        import cabto_example  # noqa: F401
    except ImportError:
        print("\nnaive baseline skipped: install plugins/cabto-example for the symbolic world")
        return
    path = str(resolve_taskset_path("cover"))
    ts = load_taskset(path)
    pts = {"domain-action": PluginRegistry().create("policy", "domain-action")}
    with InProcessExecutor(WorkerSpec(path, "symbolic")) as ex:
        t0 = time.perf_counter()
        naive = naive_grounding(ts, policy_types=pts, runner=Runner(ex), max_models=100_000)
        t_naive = time.perf_counter() - t0
    t0 = time.perf_counter()
    run = ground("cover", root / "cabto-symbolic", 0, 1, simulator="symbolic", policy_types=["domain-action"])
    t_cabto = time.perf_counter() - t0
    sim = run.report["simulator"]
    print("\nAlgorithm 1 (naive) vs CABTO on the symbolic Cover world (same consistency check)")
    print(f"  naive: {naive.checked} models checked of a space of {naive.space}, {naive.consistent} consistent, "
          f"complete={naive.complete}, {t_naive:.2f} s")
    print(f"  CABTO: {sim['checks_run']} models checked ({sim['probes_run']} probes), "
          f"complete={run.report['metrics']['csr'] == 1.0}, {t_cabto:.2f} s")
    print(f"  ratio: {naive.checked / max(1, sim['checks_run']):.0f}x fewer models checked, "
          f"{t_naive / t_cabto:.1f}x faster")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="cover, blocks and tidy_home only")
    ap.add_argument("--tasksets", nargs="*", default=None)
    ap.add_argument("--seeds", nargs="*", type=int, default=[0])
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    names = args.tasksets or (["cover", "blocks", "tidy_home"] if args.quick else TASKSETS)
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        table(names, args.seeds, args.jobs, root)
        determinism("cover", root)
        naive_vs_cabto(root)


if __name__ == "__main__":
    sys.exit(main())
