"""Policy-type benchmark: what the sandbox costs. Keypoint programs (each run in a fresh sandboxed
worker process) against the scripted skills doing the same motions, measured in the same run, and the
sandbox's fixed cost per program.

    python benchmarks/bench_policies.py            # 3 repetitions, medians
    python benchmarks/bench_policies.py --reps 1

Per action of Cover and Blocks (pick, place, stack): the wall time of one consistency-check start
(reset, execute, observe), scripted vs keypoint template, and the ratio. Fixed cost: the median
time of running a program that makes one API call and ends (worker spawn, rlimits, the JSON
channel), and of screening a template program.
"""

from __future__ import annotations

import argparse
import os
import random
import statistics
import time

os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")

ACTIONS = {"cover": [("PickFromSurface", "pick"), ("PlaceOnPlace", "place")],
           "blocks": [("Pick", "pick"), ("Stack", "stack")]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--starts", type=int, default=6)
    args = ap.parse_args()

    from cabto.io.pddl import bind_to_taskset, load_domain
    from cabto.io.taskset import builtin_taskset_dir, load_taskset, reference_domain_path
    from cabto.plugins import PluginRegistry
    from cabto.policies.keypoint import TEMPLATES, program_for
    from cabto.policies.sandbox import run_program, screen
    from cabto.sim.consistency import check_consistency as check

    reg = PluginRegistry(entry_points=False)
    print(f"{'task set':9} {'action':16} {'scripted ms':>12} {'keypoint ms':>12} {'ratio':>6}  consistent")
    ratios = []
    for name, actions in ACTIONS.items():
        ts = load_taskset(builtin_taskset_dir() / f"{name}.yaml")
        models = {s.name: s for s in bind_to_taskset(load_domain(reference_domain_path(name)), ts).schemas}
        sim = reg.create("simulator", "pybullet")
        sim.load(ts, seed=0)
        types = {n: reg.create("policy", n) for n in ("scripted", "keypoint")}
        for action, skill in actions:
            per: dict[str, list[float]] = {n: [] for n in types}
            ok: dict[str, int] = {n: 0 for n in types}
            for rep in range(args.reps):
                for n, pt in types.items():
                    sk = next(s for s in pt.skills(ts) if s.name == skill)
                    ctx = check(models[action], pt, pt.sample(sk, random.Random(0)), sim, ts,
                                n_starts=args.starts, seed=rep)
                    per[n].append(ctx.time_s / max(1, len(ctx.outcomes)) * 1000)
                    ok[n] += ctx.consistent_starts
            s, k = statistics.median(per["scripted"]), statistics.median(per["keypoint"])
            ratios.append(k / s)
            total = args.reps * args.starts
            print(f"{name:9} {action:16} {s:12.1f} {k:12.1f} {k / s:6.2f}  "
                  f"scripted {ok['scripted']}/{total}, keypoint {ok['keypoint']}/{total}")
        sim.close()
    print(f"median keypoint/scripted time ratio: {statistics.median(ratios):.2f}")

    def one_call():
        yield 1
        return None

    times = []
    for _ in range(max(10, 10 * args.reps)):
        t0 = time.perf_counter()
        list(run_program("wait(1)\n", {"wait": lambda n: one_call()}, {}))
        times.append(time.perf_counter() - t0)
    src = program_for(next(s for s in reg.create("policy", "keypoint").skills(
        load_taskset(builtin_taskset_dir() / "cover.yaml")) if s.name == "pick"), {})
    t0 = time.perf_counter()
    for _ in range(200):
        screen(src)
    screen_ms = (time.perf_counter() - t0) / 200 * 1000
    print(f"sandbox fixed cost per program: median {statistics.median(times) * 1000:.1f} ms "
          f"(worker spawn + channel); screening a template: {screen_ms:.2f} ms; templates: {', '.join(TEMPLATES)}")


if __name__ == "__main__":
    main()
