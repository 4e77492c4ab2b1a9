"""PyBullet benchmark: scripted-skill success (the paper's Table 2 layout), consistency-check
throughput per core, process-pool scaling, and determinism across processes.

    python benchmarks/bench_sim.py            # 50 starts per action
    python benchmarks/bench_sim.py --quick    # 10 starts per action

A "check" is one start: sample a state satisfying the model's preconditions,
reset the world to it, run the policy, observe, compare. The reference
domains in domains/ give the models (ground truth for benchmarking only).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import multiprocessing as mp
import os
import random
import statistics
import sys
import time
from dataclasses import replace

os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")

TASKSETS = ["cover", "blocks", "handover", "storage", "pour", "tidy_home", "cook_meal"]
SKILL_OF = {"PickFromSurface": "pick", "PickFromPlace": "pick", "PlaceOnPlace": "place", "PlaceOnSurface": "place",
            "Pick": "pick", "Unstack": "pick", "PutDown": "place", "Stack": "stack", "Put": "place",
            "Handover": "handover", "PutIn": "put_in", "LiftTogether": "lift_together",
            "PlaceTogetherOnCenterTable": "place_together(?l, ?r, ?b, center_table)",
            "PutOnCenterTable": "place(?r, ?x, center_table)",
            "PlaceTogetherOnBoxBoard": "place_together(?l, ?r, ?b, box_board)", "PourHalf": "pour", "PourRest": "pour",
            "PourHalfTopUp": "pour", "PourRestTopUp": "pour", "PourHalfOverflow": "pour", "PourRestOverflow": "pour", "TakeOut": "pick",
            "Open": "open", "Close": "close", "SwitchOn": "press", "SwitchOff": "press", "SwitchOnAppliance": "press"}

_cache: dict = {}


def _setup(name: str, seed: int = 0):
    """One simulator per process and task set, reused across work units."""
    if name not in _cache:
        from cabto.io.pddl import bind_to_taskset, load_domain
        from cabto.io.taskset import load_taskset, reference_domain_path, resolve_taskset_path
        from cabto.plugins import PluginRegistry

        reg = PluginRegistry(entry_points=False)
        ts = load_taskset(resolve_taskset_path(name))
        sim = reg.create("simulator", "pybullet")
        sim.load(ts, seed=seed)
        pt = reg.create("policy", "scripted")
        skills = {s.name: s for s in pt.skills(ts)}
        # each reference model described with the skill call that realizes it (constants included)
        models = {s.name: replace(s, description=f"skill: {SKILL_OF[s.name]}")
                  for s in bind_to_taskset(load_domain(reference_domain_path(name)), ts).schemas}
        _cache[name] = (ts, sim, pt, skills, models)
    return _cache[name]


def reachable_bindings(sim, ts, model, n: int, seed: int) -> list[tuple[str, ...]]:
    """Random bindings whose surfaces every named arm reaches: skill success is measured where the
    skill can physically act (a model that allows more is the consistency check's business)."""
    from cabto.sim.consistency import sample_bindings as _bindings

    out = []
    gen = _bindings(model, ts, random.Random(seed))
    for args in gen:
        arms = [a for a in args if a in sim.arms]
        surfaces = [a for a in args if sim.kinds.get(a) == "surface"]
        if all(s in sim.spec.reach.get(a, {s}) or sim.spec.objects[s].support in sim.spec.reach.get(a, ())
               for a in arms for s in surfaces):
            out.append(args)
        if len(out) >= 20 * n:
            break
    return out


def unit(job: tuple[str, str, int, int]) -> dict:
    """Check one action from ``n`` starts: the work unit shipped to pool workers."""
    from cabto.sim.consistency import check_consistency as check

    name, action, n, seed = job
    ts, sim, pt, skills, models = _setup(name)
    pol = pt.sample(skills[SKILL_OF[action].split("(")[0]], random.Random(0))
    t0 = time.perf_counter()
    ctx = check(models[action], pt, pol, sim, ts, n_starts=n, seed=seed,
                bindings=reachable_bindings(sim, ts, models[action], n, seed))
    return {"taskset": name, "action": action, "ok": ctx.consistent_starts, "runs": len(ctx.outcomes),
            "steps": [o.steps for o in ctx.outcomes], "time": time.perf_counter() - t0,
            "errors": sorted({o.error for o in ctx.outcomes if o.error})[:2],
            "digest": hashlib.sha256(json.dumps(ctx.model_dump(exclude={"time_s"}), sort_keys=True).encode()).hexdigest()}


def success_table(n: int, tasksets=TASKSETS) -> list[dict]:
    rows = []
    for name in tasksets:
        _, _, _, _, models = _setup(name)
        for action in models:
            rows.append(unit((name, action, n, 1)))
    print(f"\nScripted-skill success over {n} sampled starts per action (reference models, PyBullet)")
    print(f"{'task set':<10} {'action':<16} {'success':>9} {'rate':>6} {'steps':>7} {'checks/s':>9}  errors")
    for r in rows:
        rate = r["ok"] / r["runs"] if r["runs"] else 0.0
        cps = r["runs"] / r["time"] if r["time"] else 0.0
        print(f"{r['taskset']:<10} {r['action']:<16} {r['ok']:>4}/{r['runs']:<4} {rate:>6.0%} "
              f"{statistics.median(r['steps']) if r['steps'] else 0:>7.0f} {cps:>9.1f}  {'; '.join(r['errors'])}")
    return rows


def pool_throughput(workers: int, jobs: list) -> tuple[float, int]:
    ctx = mp.get_context("spawn")
    with ctx.Pool(workers) as pool:
        list(pool.imap_unordered(unit, [(j[0], j[1], 1, 0) for j in jobs[:workers]]))  # warm: build scenes
        t0 = time.perf_counter()
        results = list(pool.imap_unordered(unit, jobs))
        dt = time.perf_counter() - t0
    return sum(r["runs"] for r in results) / dt, sum(r["runs"] for r in results)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--starts", type=int, default=None)
    ap.add_argument("--tasksets", default=",".join(TASKSETS), help="for the success table only")
    ap.add_argument("--table-only", action="store_true", help="only the skill-success table")
    args = ap.parse_args()
    n = args.starts or (10 if args.quick else 50)
    print(f"python {sys.version.split()[0]}, {os.cpu_count()} CPUs")
    rows = success_table(n, [t for t in args.tasksets.split(",") if t])
    total = sum(r["runs"] for r in rows)
    ok = sum(r["ok"] for r in rows)
    print(f"overall: {ok}/{total} = {ok / total:.1%}; lowest action rate "
          f"{min(r['ok'] / r['runs'] for r in rows if r['runs']):.0%}")
    if args.table_only:
        return

    by_ts: dict[str, list] = {}
    for r in rows:
        by_ts.setdefault(r["taskset"], []).append(r)
    print("\nSingle-process throughput (checks per second, one core)")
    for name, rs in by_ts.items():
        runs, t = sum(r["runs"] for r in rs), sum(r["time"] for r in rs)
        print(f"  {name:<10} {runs / t:6.1f} checks/s")

    import pybullet as p

    print("\nEngine settings (blocks, Unstack, 10 starts each): cabto's against PyBullet's defaults")
    _, sim, *_ = _setup("blocks")
    rates = {}
    for label, kw in (("defaults (50 iterations, cone friction)", {"numSolverIterations": 50, "enableConeFriction": 1}),
                      ("cabto (20 iterations, pyramid friction)", {"numSolverIterations": 20, "enableConeFriction": 0})):
        p.setPhysicsEngineParameter(physicsClientId=sim.world.cid, **kw)
        r = unit(("blocks", "Unstack", 10, 2))
        rates[label] = r["runs"] / r["time"]
        print(f"  {label:<40} {rates[label]:6.1f} checks/s, {r['ok']}/{r['runs']} consistent")
    a, b = rates.values()
    print(f"  speed-up {b / a:.2f}x")

    jobs = [("cover", a, 4, s) for s in range(3) for a in ("PickFromSurface", "PlaceOnPlace", "PlaceOnSurface",
                                                            "PickFromPlace")]
    print("\nProcess pool (cover, tabletop checks; spawn workers, one simulator each)")
    base = None
    for w in (1, 2):
        cps, runs = pool_throughput(w, jobs)
        base = base or cps
        print(f"  {w} worker(s): {cps:6.1f} checks/s over {runs} checks; scaling {cps / base:.2f}x")

    print("\nDeterminism: the same units in two fresh processes")
    ctx = mp.get_context("spawn")
    digests = []
    for _ in range(2):
        with ctx.Pool(1) as pool:
            digests.append([r["digest"] for r in pool.map(unit, [("blocks", "Stack", 3, 5), ("cover", "PickFromPlace", 3, 5)])])
    print(f"  identical: {digests[0] == digests[1]}")


if __name__ == "__main__":
    main()
