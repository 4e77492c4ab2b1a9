"""PDDL import/export speed on every file in tests/data/ipc.

Run: python benchmarks/bench_pddl_io.py [--repeat N]

Prints the one-off start-up cost (importing unified-planning) and, per IPC
domain, the median milliseconds to import the domain, import one problem,
and export each; the baseline in the same run is unified-planning's own
reader and writer on the same files, so the ratio is cabto's overhead.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

IPC = Path(__file__).resolve().parents[1] / "tests" / "data" / "ipc"  # vendored, see its README.md


def median_ms(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t) * 1000)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()

    t = time.perf_counter()
    from cabto.io import pddl as P

    P.up_env()
    from unified_planning.io import PDDLReader, PDDLWriter
    startup = time.perf_counter() - t
    print(f"start-up (import unified-planning and register engines): {startup:.2f} s\n")
    print(f"{'domain':<12} {'import dom':>10} {'import prob':>11} {'export dom':>10} {'export prob':>11} "
          f"{'UP read':>8} {'UP write':>8} {'cabto/UP':>8}")
    worst = 0.0
    for d in sorted(IPC.iterdir()):
        dom = d / "domain.pddl"
        prob = sorted(p for p in d.glob("*.pddl") if p.name != "domain.pddl")[0]
        dtext, ptext = dom.read_text(), prob.read_text()
        model = P.load_pddl(dom, [prob])
        usable = P._parse_domain(dtext, str(dom), ptext)[1]
        imp_d = median_ms(lambda: P.parse_domain(dtext, str(dom), ptext), args.repeat)
        imp_p = median_ms(lambda: P.parse_problem(model.domain, usable, ptext, str(prob)), args.repeat)
        exp_d = median_ms(lambda: P.domain_to_pddl(model.domain), args.repeat)
        exp_p = median_ms(lambda: P.task_to_pddl(model.domain, model.tasks[0]), args.repeat)
        ptext_up = P._drop_redeclared(ptext, {o.name for o in model.domain.constants})
        up_r = median_ms(lambda: PDDLReader().parse_problem_string(P._dedupe_predicate_params(usable), ptext_up), args.repeat)
        pb = PDDLReader().parse_problem_string(P._dedupe_predicate_params(usable), ptext_up)
        up_w = median_ms(lambda: (PDDLWriter(pb).get_domain(), PDDLWriter(pb).get_problem()), args.repeat)
        ratio = (imp_p + exp_d + exp_p) / (up_r + up_w)
        worst = max(worst, imp_d, imp_p, exp_d, exp_p)
        print(f"{d.name:<12} {imp_d:>9.1f}  {imp_p:>10.1f}  {exp_d:>9.1f}  {exp_p:>10.1f}  "
              f"{up_r:>7.1f}  {up_w:>7.1f}  {ratio:>7.2f}x")
    print(f"\nslowest single-file operation after start-up: {worst:.1f} ms")


if __name__ == "__main__":
    main()
