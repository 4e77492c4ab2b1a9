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

Speed (issue 34):

    python benchmarks/bench_ground.py --speed                      # paper sets, tests/data, Cover-K
    python benchmarks/bench_ground.py --speed --tasksets pour tests/data/dev_bar.yaml --cover-k 3 6
    python benchmarks/bench_ground.py --speed --baseline /path/to/old/checkout/src
    python benchmarks/bench_ground.py --profile --tasksets pour    # where a grounding's time goes

``--speed`` grounds each task set in a process of its own and prints wall time, policy
executions, executions per second per core, and the scene's raw PyBullet stepping rate (the
initial state with everything awake, arms holding still: what the physics of the whole scene
costs a step, before sleeping spares what rests). With ``--baseline SRC`` every set is grounded by that
source tree too (an older checkout's ``src``), the two alternating who goes first, with
ratios and whether the two domain.pddl are the same bytes. ``--profile`` grounds in this
process (``--jobs 1``) under cProfile and splits the time by phase and unit: scene builds,
resets, state sampling, skill execution (of it: stepping and IK), observation, the journal,
and the rest (proposal, planning, bookkeeping).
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


# -- speed (issue 34) ---------------------------------------------------------------------------

REPO = Path(__file__).resolve().parent.parent

#: Run in a child process: ground one task set (a name, a file, or ``cover-K``) and print a JSON line.
_CHILD = r"""
import json, os, sys, time
os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
from pathlib import Path
from cabto.grounding.loop import GroundingConfig
from cabto.grounding.pipeline import ground_taskset
name, out, jobs = sys.argv[1], Path(sys.argv[2]), int(sys.argv[3])
if name.startswith("cover-"):
    from cabto.evaluation.scaled import cover_k
    from cabto.io.taskset import dump_taskset
    path = out.parent / (out.name + ".yaml")
    path.write_text(dump_taskset(cover_k(int(name[6:]))))
else:
    from cabto.io.taskset import resolve_taskset_path
    path = resolve_taskset_path(name)
t = time.perf_counter()
run = ground_taskset(path, out, config=GroundingConfig(seed=0), jobs=jobs)
wall = time.perf_counter() - t
print(json.dumps({"wall": wall, "csr": run.report["metrics"]["csr"], "acts": run.report["metrics"]["acts"],
                  "executions": run.report["simulator"]["policy_executions"],
                  "phases": run.report["time_s"]}))
"""

#: The raw stepping rate of a scene: built, reset to its initial state, everything awake (what the
#: physics of the whole scene costs a step, before sleeping spares the resting things), arms still.
_RAW = r"""
import json, os, sys, time
from pathlib import Path
from cabto.sim.pybullet.sim import PyBulletSimulator
name = sys.argv[1]
if name.startswith("cover-"):
    from cabto.evaluation.scaled import cover_k
    ts = cover_k(int(name[6:]))
else:
    from cabto.io.taskset import load_taskset, resolve_taskset_path
    ts = load_taskset(resolve_taskset_path(name))
sim = PyBulletSimulator()
sim.load(ts, 0, meshes=False)
rates = []
for _ in range(3):
    sim.reset(ts.init)
    sim._wake()
    t = time.perf_counter()
    sim.world.step(1200)
    rates.append(1200 / (time.perf_counter() - t))
print(json.dumps({"steps_per_s": sorted(rates)[1]}))
"""


def _child(code: str, src: Path, *argv: str) -> dict:
    import json
    import subprocess

    env = dict(os.environ, PYTHONPATH=str(src), LITELLM_LOCAL_MODEL_COST_MAP="True")
    r = subprocess.run([sys.executable, "-c", code, *argv], capture_output=True, text=True, env=env, cwd=REPO)
    if r.returncode != 0:
        return {"error": (r.stderr.strip().splitlines() or ["failed"])[-1]}
    return json.loads(r.stdout.strip().splitlines()[-1])


def speed_sets(tasksets: list[str] | None, cover_ks: list[int]) -> list[str]:
    if tasksets:
        return list(tasksets) + [f"cover-{k}" for k in cover_ks]
    data = sorted(str(p.relative_to(REPO)) for p in (REPO / "tests" / "data").glob("*.yaml"))
    return TASKSETS + data + [f"cover-{k}" for k in cover_ks]


def speed(names: list[str], jobs: int, root: Path, baseline: Path | None) -> None:
    cores = min(jobs, os.cpu_count() or 1)
    src = REPO / "src"
    print(f"\ngrounding speed, --jobs {jobs} on {os.cpu_count()} cores "
          f"(exec/s/core: policy executions per second of wall time per core used)")
    head = f"{'task set':<34} {'wall s':>7} {'CSR':>5} {'exec':>6} {'exec/s/core':>11} {'awake steps/s':>13}"
    if baseline:
        head += f" {'base wall':>9} {'base exec/s/core':>16} {'speed-up':>8} {'domain':>9}"
    print(head)
    speedups, walls = [], []
    for i, name in enumerate(names):
        runs = {}
        order = [("new", src)] + ([("base", baseline)] if baseline else [])
        if i % 2:  # alternate who goes first: the machine is shared and its load drifts
            order.reverse()
        for tag, tree in order:
            runs[tag] = _child(_CHILD, tree, name, str(root / f"{tag}-{i}"), str(jobs))
        new = runs["new"]
        if "error" in new:
            print(f"{name:<34} failed: {new['error']}")
            continue
        raw = _child(_RAW, src, name).get("steps_per_s", float("nan"))
        rate = new["executions"] / new["wall"] / cores
        walls.append(new["wall"])
        line = f"{name:<34} {new['wall']:>7.1f} {new['csr']:>5.0%} {new['executions']:>6} {rate:>11.2f} {raw:>13.0f}"
        if baseline:
            b = runs["base"]
            if "error" in b:
                line += f"  baseline failed: {b['error']}"
            else:
                same = (root / f"new-{i}" / "domain.pddl").read_bytes() == (root / f"base-{i}" / "domain.pddl").read_bytes()
                b_rate = b["executions"] / b["wall"] / cores
                speedups.append(b["wall"] / new["wall"])
                line += (f" {b['wall']:>9.1f} {b_rate:>16.2f} {b['wall'] / new['wall']:>7.2f}x "
                         f"{'same' if same else 'differs':>9}")
        print(line, flush=True)
    if walls:
        print(f"total {sum(walls):.0f} s over {len(walls)} sets; median {statistics.median(walls):.1f} s; "
              f"slowest {max(walls):.1f} s")
    if speedups:
        print(f"speed-up against the baseline: median {statistics.median(speedups):.2f}x, "
              f"min {min(speedups):.2f}x, max {max(speedups):.2f}x")


def profile(names: list[str], root: Path) -> None:
    """Ground in this process under cProfile and split the time by phase and unit."""
    import cProfile
    import pstats

    buckets = [  # (label, file fragment, function): cumulative time unless marked (self)
        ("scene build (fresh, load)", "pybullet/sim.py", "load"),
        ("reset (arrange, settle, verify)", "pybullet/arrangement.py", "_reset"),
        ("state sampling", "pybullet/arrangement.py", "_sample_state"),
        ("skill execution", "policies/scripted.py", "execute"),
        ("  of all: physics steps (self)", "~", "<built-in method pybullet.stepSimulation>"),
        ("  of all: inverse kinematics (self)", "~", "<built-in method pybullet.calculateInverseKinematics>"),
        ("observation", "pybullet/observation.py", "_observe"),
        ("journal", "grounding/journal.py", "record"),
        ("simulator work in all (units)", "grounding/work.py", "run"),
    ]
    for name in names:
        out = root / f"profile-{name.replace('/', '_')}"
        prof = cProfile.Profile()
        t = time.perf_counter()
        prof.enable()
        ground(name, out, 0, 1)
        prof.disable()
        wall = time.perf_counter() - t
        st = pstats.Stats(prof).stats  # {(file, line, func): (cc, nc, tt, ct, callers)}
        print(f"\nwhere the time goes: {name} (--jobs 1, under cProfile: {wall:.1f} s)")
        units = 0.0
        for label, frag, func in buckets:
            hits = [(v[1], v[2], v[3]) for (file, _, fn), v in st.items() if fn == func and frag in file]
            calls = sum(h[0] for h in hits)
            t_ = sum(h[1] if "(self)" in label else h[2] for h in hits)
            if label.startswith("simulator work"):
                units = t_
            print(f"  {label:<38} {t_:>7.1f} s {100 * t_ / wall:>5.1f}%  {calls:>8} calls")
        print(f"  {'proposal, planning, bookkeeping':<38} {wall - units:>7.1f} s {100 * (wall - units) / wall:>5.1f}%")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="cover, blocks and tidy_home only")
    ap.add_argument("--tasksets", nargs="*", default=None)
    ap.add_argument("--seeds", nargs="*", type=int, default=[0])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--speed", action="store_true", help="wall time and execution rates per set (issue 34)")
    ap.add_argument("--cover-k", nargs="*", type=int, default=list(range(3, 13)), help="Cover-K sizes for --speed")
    ap.add_argument("--baseline", type=Path, default=None, help="another checkout's src/, ground side by side")
    ap.add_argument("--profile", action="store_true", help="where the time goes, per phase and unit")
    args = ap.parse_args()
    if args.speed or args.profile:
        with tempfile.TemporaryDirectory() as tmp:
            if args.profile:
                profile(args.tasksets or ["pour"], Path(tmp))
            if args.speed:
                speed(speed_sets(args.tasksets, args.cover_k if args.tasksets is None or "--cover-k" in sys.argv else []),
                      args.jobs, Path(tmp), args.baseline)
        return
    names = args.tasksets or (["cover", "blocks", "tidy_home"] if args.quick else TASKSETS)
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        table(names, args.seeds, args.jobs, root)
        determinism("cover", root)
        naive_vs_cabto(root)


if __name__ == "__main__":
    sys.exit(main())
