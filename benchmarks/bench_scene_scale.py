"""Grounding as the scene grows: Cover with K items and K places (K = 3, 6, 9, 12), offline, PyBullet.

    python benchmarks/bench_scene_scale.py              # K = 3, 6, 9, 12, --jobs 2, and deployment
    python benchmarks/bench_scene_scale.py --k 3 12 --no-deploy
    python benchmarks/bench_scene_scale.py --scene stations   # the mobile robot at K tables
    python benchmarks/bench_scene_scale.py --scene handover   # two arms, K boxes to hand over
    python benchmarks/bench_scene_scale.py --scene dual-cover # two arms, K places on the right table
    python benchmarks/bench_scene_scale.py --scene dual-split # two arms, K places on both tables

The task sets are generated like the paper's Cover (``cabto.evaluation.scaled.cover_k``: no scene
hints, so the layout is cabto's own). Per K: grounding wall time, exploration probes and their
unrealisable share, consistency checks, ASR, CSR, actions; then (unless ``--no-deploy``) the
grounded system deployed on the robot for every goal (``cabto run``'s code path): reached goals
and the robot's actions. Last, the growth of the wall time from the smallest K to the largest
(issue 19 asks for at most 4x from K = 3 to 12), measured in this run.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--k", nargs="*", type=int, default=[3, 6, 9, 12])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--no-deploy", action="store_true")
    ap.add_argument("--scene", choices=["cover", "stations", "handover", "dual-cover", "dual-split"], default="cover",
                    help="cover: K items and K places (single arm); stations: K tables around the room (mobile); "
                    "handover: K boxes on the left arm's table (dual arm); dual-cover: K items handed over onto K "
                    "places on the right arm's table; dual-split: K places, half on each arm's table")
    args = ap.parse_args()

    from cabto.deploy import run_goals
    from cabto.evaluation.scaled import cover_k, dual_cover_k, dual_split_k, handover_k, stations_k
    from cabto.grounding.loop import GroundingConfig
    from cabto.grounding.pipeline import ground_taskset
    from cabto.io.taskset import dump_taskset

    make = {"cover": cover_k, "stations": stations_k, "handover": handover_k, "dual-cover": dual_cover_k,
            "dual-split": dual_split_k}[args.scene]
    print(f"{args.scene}-K, offline proposer, PyBullet, --jobs {args.jobs}, seed {args.seed}")
    print(f"{'K':>3} {'ASR':>5} {'CSR':>5} {'acts':>5} {'probes':>7} {'no start':>9} {'checks':>7} "
          f"{'ground s':>9} {'planning s':>10} {'deployed':>9} {'robot actions':>14} {'deploy s':>9}")
    walls = {}
    with tempfile.TemporaryDirectory() as tmp:
        for k in args.k:
            path = Path(tmp) / f"{args.scene}-{k}.yaml"
            path.write_text(dump_taskset(make(k)))
            t0 = time.perf_counter()
            run = ground_taskset(path, Path(tmp) / f"out-{k}", config=GroundingConfig(seed=args.seed), jobs=args.jobs,
                                 entry_points=False)
            walls[k] = time.perf_counter() - t0
            m, sim = run.report["metrics"], run.report["simulator"]
            unrealised = run.report["simulator"]["unrealized_starts"]
            unrealised = unrealised.get("without_start", 0)
            deployed, acts, t_dep = "-", "-", 0.0
            if not args.no_deploy and m["csr"] == 1.0:
                t1 = time.perf_counter()
                rep = run_goals(path, Path(tmp) / f"out-{k}" / "system.json", seed=args.seed, frames=False,
                                entry_points=False)
                t_dep = time.perf_counter() - t1
                deployed = f"{sum(g['success'] for g in rep['goals'])}/{len(rep['goals'])}"
                acts = str(sum(len(g["actions"]) for g in rep["goals"]))
            print(f"{k:>3} {m['asr']:>5.0%} {m['csr']:>5.0%} {m['acts']:>5} {sim['probes_run']:>7} {unrealised:>9} "
                  f"{sim['checks_run']:>7} {walls[k]:>9.1f} {run.report['time_s']['planning']:>10.1f} {deployed:>9} "
                  f"{acts:>14} {t_dep:>9.1f}")
    lo, hi = min(walls), max(walls)
    print(f"grounding wall time growth from K={lo} to K={hi}: {walls[hi] / walls[lo]:.2f}x")


if __name__ == "__main__":
    sys.exit(main())
