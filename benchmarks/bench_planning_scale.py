"""Planning at the scale of real task sets: BT Expansion alone, Fast Downward's plan compiled to a BT,
and the default planner auto, on Cover-K, Blocks-N and the IPC instances in tests/data/ipc.

    .venv/bin/python benchmarks/bench_planning_scale.py [--limit 20] [--quick]

Per goal and planner: the verdict, wall time, conditions expanded, BT size, and coverage (the
share of reachable states, sampled when there are too many, from which ticking the BT reaches the
goal: what reactivity buys). Fast Downward's own plan time, measured in the same run, is the
yardstick: the last column is auto's time over it. ``--limit`` is the per-goal time limit of each
planner (BT Expansion alone usually hits it from Cover-9 on).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))

from cabto.bt.nodes import execute, size  # noqa: E402
from cabto.evaluation.scaled import blocks_n, cover_k  # noqa: E402
from cabto.io.pddl import bind_to_taskset, load_domain, load_pddl  # noqa: E402
from cabto.io.taskset import reference_domain_path  # noqa: E402
from cabto.planning.auto import plan_auto  # noqa: E402
from cabto.planning.compile import compile_plan, solve_classical  # noqa: E402
from cabto.planning.coverage import coverage, reachable_states  # noqa: E402
from cabto.planning.expansion import bt_expansion  # noqa: E402
from cabto.planning.instantiate import instantiate  # noqa: E402

IPC = REPO / "tests" / "data" / "ipc"


def problems(quick: bool):
    ks = (3, 6) if quick else (3, 6, 9, 12)
    ns = (4, 6) if quick else (4, 6, 8, 10)
    for k in ks:
        ts = cover_k(k)
        d = ts.domain(bind_to_taskset(load_domain(reference_domain_path("cover")), ts).schemas)
        for task in ts.tasks():
            yield f"cover-{k}/{task.name}", d, task
    for n in ns:
        ts = blocks_n(n)
        d = ts.domain(bind_to_taskset(load_domain(reference_domain_path("blocks")), ts).schemas)
        for task in ts.tasks():
            yield f"blocks-{n}/{task.name}", d, task
    if quick:
        return
    for folder in sorted(p for p in IPC.iterdir() if p.is_dir()):
        probs = sorted(p for p in folder.glob("*.pddl") if p.name != "domain.pddl")[:1]
        model = load_pddl(folder / "domain.pddl", probs)
        if any(s.neg_pre for s in model.domain.schemas):
            continue
        for task in model.tasks:
            yield f"ipc-{folder.name}/{task.name}", model.domain, task


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--limit", type=float, default=20.0, help="seconds per goal and planner")
    ap.add_argument("--quick", action="store_true", help="Cover-3/6 and Blocks-4/6 only")
    args = ap.parse_args()
    print(f"{'goal':28s} {'planner':13s} {'verdict':14s} {'time s':>8s} {'expanded':>9s} {'BT size':>8s} "
          f"{'coverage':>9s}")
    ratios, auto_times = [], []
    for label, domain, task in problems(args.quick):
        problem = instantiate(domain, task)
        states, sampled = reachable_states(problem, samples=150, seed=0)

        def cov(tree):
            return coverage(tree, problem, states, sampled=sampled)["share"] if tree is not None else 0.0

        fd, fd_s = timed(lambda: solve_classical(domain, task, timeout=args.limit))
        rows = []
        bte, bte_s = timed(lambda: bt_expansion(problem, time_limit=args.limit, output="full"))
        rows.append(("bt-expansion", bte.status.value, bte_s, bte.expanded, bte.tree))
        tree = compile_plan(fd.plan, task.goal) if fd.solved else None
        rows.append(("fast-downward", fd.status, fd_s, None, tree))
        auto, auto_s = timed(lambda: plan_auto(domain, task, time_limit=args.limit, output="full"))
        rows.append(("auto", auto.status.value, auto_s, auto.expanded, auto.tree))
        for name, verdict, secs, expanded, tree in rows:
            ok = tree is None or task.goal <= execute(tree, task.init).state
            print(f"{label:28s} {name:13s} {verdict + ('' if ok else ' (!)'):14s} {secs:8.3f} "
                  f"{'' if expanded is None else expanded:>9} {size(tree) if tree is not None else 0:8d} "
                  f"{cov(tree):9.3f}" + (f"  (coverage over {len(states)} sampled states)" if sampled and
                                         name == "auto" else ""), flush=True)
        auto_times.append(auto_s)
        if fd.solved and auto.solved:
            ratios.append(auto_s / fd_s)
    print()
    print(f"auto: median {statistics.median(auto_times):.3f} s, max {max(auto_times):.3f} s per goal; "
          f"time over Fast Downward's (same run): median {statistics.median(ratios):.2f}x, "
          f"max {max(ratios):.2f}x")


if __name__ == "__main__":
    main()
