"""Deployment benchmark: every goal of the seven task sets run on the robot in simulation, over seeds,
without and with a disturbance (the targets of `cabto run`: at least 9 of 10 seeds reach the goal
undisturbed, at least 8 of 10 with one disturbance).

    python benchmarks/bench_run.py                       # ground each task set (seed 0), 10 seeds
    python benchmarks/bench_run.py --systems out/bench   # reuse DIR/<taskset>/system.json where present
    python benchmarks/bench_run.py --tasksets cover,blocks --seeds 3

Per goal: reached undisturbed k/N and disturbed k/N, recoveries, the median number of actions
executed against the plan's length (the baseline: what the BT needs with nothing going wrong,
computed symbolically in the same run), and the real-time factor (simulated seconds per wall second).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")

ALL = ["cover", "blocks", "handover", "storage", "pour", "tidy_home", "cook_meal"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tasksets", default=",".join(ALL))
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--systems", default="out/bench-systems", help="where grounded systems are kept")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()

    from cabto.bt.nodes import execute
    from cabto.deploy import deploy, load_system, plan_goal as _plan
    from cabto.grounding.pipeline import ground_taskset
    from cabto.io.taskset import load_taskset, resolve_taskset_path
    from cabto.plugins import PluginRegistry

    reg = PluginRegistry(entry_points=False)
    print(f"{'task set':10} {'goal':7} {'undisturbed':>11} {'disturbed':>9} {'recovered':>9} "
          f"{'acts/plan':>9} {'RTF':>5}  misses")
    below = []
    t_all = time.perf_counter()
    for name in [t for t in args.tasksets.split(",") if t]:
        path = resolve_taskset_path(name)
        ts = load_taskset(path)
        sysfile = Path(args.systems) / name / "system.json"
        if not sysfile.exists():
            run = ground_taskset(path, sysfile.parent, jobs=args.jobs, entry_points=False)
            if not run.result.complete:
                print(f"{name:10} grounding incomplete; skipped", flush=True)
                continue
        _, system = load_system(sysfile, ts)
        types = {t: reg.create("policy", t) for t in {a.policy.type for a in system.actions}}
        sim = reg.create("simulator", "pybullet")
        domain = ts.domain(system.schemas)
        for goal in ts.goal_names:
            plan = _plan(domain, ts.task(goal))
            plan_len = len(execute(plan.tree, ts.init).actions) if plan.solved else 0
            ok = {False: 0, True: 0}
            recovered, acts, rtf, misses = 0, [], [], []
            for disturb in (False, True):
                for seed in range(args.seeds):
                    sim.load(ts, seed=seed)
                    r = deploy(ts, system, goal, sim=sim, policy_types=types, seed=seed, disturb=disturb,
                               frames=False)
                    ok[disturb] += r.success
                    recovered += r.recoveries
                    if r.success and not disturb:
                        acts.append(len(r.actions))
                    if r.wall_s > 0:
                        rtf.append(r.sim_seconds / r.wall_s)
                    if not r.success:
                        misses.append(f"{'d' if disturb else 'u'}{seed}: {(r.reason or '; '.join(r.failures))[:70]}")
            n = args.seeds
            if ok[False] < 0.9 * n or ok[True] < 0.8 * n:
                below.append(f"{name}/{goal}")
            ratio = statistics.median(acts) / plan_len if acts and plan_len else float("nan")
            print(f"{name:10} {goal:7} {ok[False]:>6}/{n:<4} {ok[True]:>4}/{n:<4} {recovered:>9} {ratio:9.2f} "
                  f"{statistics.median(rtf) if rtf else 0:5.1f}  {' | '.join(misses[:2])}", flush=True)
        sim.close()
    print(f"goals below the targets (9/10 undisturbed, 8/10 disturbed): {', '.join(below) or 'none'}; "
          f"total {time.perf_counter() - t_all:.0f} s")
    sys.exit(0)


if __name__ == "__main__":
    main()
