"""Pour benchmark: the scripted pick-then-pour chain, as deployment runs it, against a pour from a
start that `reset` put in the hand (how consistency checks start), on the same seeded layouts.

    python benchmarks/bench_pour.py              # 10 seeds per arm
    python benchmarks/bench_pour.py --seeds 4

Measured (2 CPUs, 10 seeds): chained 20/20 good, 1 particle of 240 spilled; reset-held 20/20, 6
spilled. Before the lip turn and the set-back spout: chained 9/12, 31 of 144; reset-held 12/12, 24.

For each arm of the Pour task set and each seed: the layout is the initial state nudged by the seed
(as `cabto run` does), the arm picks its full bottle and pours into its cup with the skills' default
hyperparameters. A run is good when both vessels end half full (a quarter to three quarters of a
bottle's particles). Printed: good runs, particles spilled (neither in the bottle nor in the cup),
and runs whose policy failed, for the chained and the reset-held starts.
"""

from __future__ import annotations

import argparse
import os
import random
import statistics
import time

os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10)
    args = ap.parse_args()

    from cabto.core import parse_atom
    from cabto.core.system import PolicyRef
    from cabto.io.taskset import builtin_taskset_dir, load_taskset
    from cabto.plugins import PluginRegistry, PolicyFailure, UnrealizableState

    ts = load_taskset(builtin_taskset_dir() / "pour.yaml")
    reg = PluginRegistry(entry_points=False)
    sim = reg.create("simulator", "pybullet")
    pt = reg.create("policy", "scripted")
    skills = {s.name: s for s in pt.skills(ts)}
    policy = {n: PolicyRef("scripted", n, skills[n].defaults()) for n in ("pick", "pour")}
    cap = sim.spec.capacity if hasattr(sim, "spec") else 12

    def run(policy_name, args_) -> str | None:
        try:
            for _ in pt.execute(sim, policy[policy_name], args_, 6000):
                pass
        except PolicyFailure as e:
            return e.reason
        return None

    results: dict[str, list] = {"chained": [], "reset-held": []}
    t0 = time.perf_counter()
    for side in ("left", "right"):
        arm, bottle, cup, table = f"{side}_franka", f"{side}_milk", f"{side}_cup", f"{side}_table"
        for seed in range(args.seeds):
            for mode in results:
                sim.load(ts, seed=seed)
                cap = sim.spec.capacity
                if mode == "chained":
                    sim.reset(ts.init)
                    sim.jitter(random.Random(f"start:{seed}"))
                    err = run("pick", (arm, bottle, table))
                else:
                    held = (ts.init - {a for a in ts.init if bottle in a.args and a.predicate != "IsFull"}
                            - {parse_atom(f"IsHandEmpty({arm})")}) | {parse_atom(f"IsHolding({arm}, {bottle})")}
                    try:
                        sim.reset(frozenset(held))
                        err = None
                    except UnrealizableState as e:
                        err = f"reset: {e.reason}"
                if err is None:
                    err = run("pour", (arm, bottle, cup, table))
                f = sim.fill_counts()
                c, b = f[cup], f[bottle]
                good = err is None and cap // 4 <= c <= 3 * cap // 4 and cap // 4 <= b <= 3 * cap // 4
                results[mode].append({"arm": side, "seed": seed, "cup": c, "bottle": b, "spilled": cap - c - b,
                                      "error": err, "good": good})
    sim.close()
    print(f"{'start':<11} {'good':>7} {'spilled':>8} {'policy failed':>14}  per run (cup, bottle)")
    for mode, rows in results.items():
        good = sum(r["good"] for r in rows)
        print(f"{mode:<11} {good:>3}/{len(rows):<3} {sum(r['spilled'] for r in rows):>8} "
              f"{sum(r['error'] is not None for r in rows):>14}  "
              + " ".join(f"{r['arm'][0]}{r['seed']}:({r['cup']},{r['bottle']})" for r in rows))
    ch = statistics.mean(r["good"] for r in results["chained"])
    rh = statistics.mean(r["good"] for r in results["reset-held"])
    print(f"good-run rate: chained {ch:.0%}, reset-held {rh:.0%} (ratio {ch / rh if rh else float('nan'):.2f}); "
          f"{time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
