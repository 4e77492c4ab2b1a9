"""BT Expansion on random problems in the style of the BT Expansion paper, and on IPC instances.

Run: python benchmarks/bench_expansion.py [--quick]

Random problems: n literals, a random start state, actions generated along
random walks from the start (for each literal: if it holds it becomes a
precondition with probability 1/2 and is then deleted with probability 1/2;
otherwise it is added with probability 1/2, else deleted with probability 1/2),
goal = the end state of a walk of depth n; then n more actions from states the
walks visited, jumping between them (as the BT Expansion authors' generator
does), 2n actions in all. Two baselines, measured in
the same run on the same problems: a straightforward set-based implementation
of the same algorithm (frozensets, linear pruning scan), and the algorithm as
the authors implement it (an explicit tree ticked from the start after every
expansion). Then, for IPC instances, BT
Expansion against Fast Downward plus plan compilation.
"""

from __future__ import annotations

import argparse
import random
import statistics
import time
from collections import deque
from pathlib import Path

import sys

from cabto.core import Atom, GroundAction, Task
from cabto.planning.expansion import bt_expansion
from cabto.planning.instantiate import GroundProblem

IPC = Path(__file__).resolve().parents[1] / "tests" / "data" / "ipc"  # vendored, see its README.md
sys.path.insert(0, str(Path(__file__).resolve().parent))  # authors_btexpansion.py beside this file


def _random_action(name: str, state: set, atoms: list, rng: random.Random) -> GroundAction:
    """For each literal: if it holds, it becomes a precondition with probability 1/2 (and is then
    deleted with probability 1/2); a literal that did not become a precondition is added with
    probability 1/2, else deleted with probability 1/2 (the BT Expansion authors' generator reads
    the rule this way: a literal that holds but is no precondition may be deleted, or re-added)."""
    pre, add, dele = set(), set(), set()
    for a in atoms:
        if a in state and rng.random() < 0.5:
            pre.add(a)
            if rng.random() < 0.5:
                dele.add(a)
            continue
        if rng.random() < 0.5:
            add.add(a)
        elif rng.random() < 0.5:
            dele.add(a)
    return GroundAction(name, (), frozenset(pre), frozenset(add), frozenset(dele - add))


def random_problem(n: int, rng: random.Random) -> GroundProblem:
    """A random start; a walk of depth n from it, one new action per step, whose end state is the
    goal; then n more actions, each generated from a state the walks visited (chosen at random), so
    that there are actions off the solution path too (2n actions in all)."""
    atoms = [Atom(f"l{i}") for i in range(n)]
    start = frozenset(a for a in atoms if rng.random() < 0.5)
    states = [start]
    actions = []
    state = set(start)
    for k in range(n):
        act = _random_action(f"a{k}", state, atoms, rng)
        actions.append(act)
        state = set(act.apply(frozenset(state)))
        if frozenset(state) not in states:
            states.append(frozenset(state))
    goal = frozenset(state) or frozenset(atoms[:1])
    state = set(start)
    for k in range(n):
        act = _random_action(f"b{k}", state, atoms, rng)
        actions.append(act)
        nxt = act.apply(frozenset(state))
        if nxt not in states:
            states.append(nxt)
        state = set(rng.choice(states))
    return GroundProblem(Task("r", (), start, goal), tuple(actions), frozenset(atoms))


def baseline(gp: GroundProblem) -> bool:
    """The same algorithm on frozensets: the reference point for the speed-up."""
    s0, goal = gp.task.init, gp.task.goal
    if goal <= s0:
        return True
    explored = [goal]
    queue = deque([goal])
    while queue:
        c = queue.popleft()
        for a in gp.actions:
            if a.add & c and not a.delete & c:
                cp = a.pre | (c - a.add)
                if any(x <= cp for x in explored):
                    continue
                explored.append(cp)
                if cp <= s0:
                    return True
                queue.append(cp)
    return False


class _Node:
    """A node of the published algorithm's explicit BT: a condition leaf, an action leaf, or a
    composite ('?' fallback, '>' sequence)."""

    __slots__ = ("kind", "content", "children", "parent", "index")

    def __init__(self, kind, content=None):
        self.kind, self.content, self.children, self.parent, self.index = kind, content, [], None, 0

    def add(self, *kids):
        for k in kids:
            k.parent, k.index = self, len(self.children)
            self.children.append(k)

    def tick(self, state):
        if self.kind == "cond":
            return "success" if self.content <= state else "failure"
        if self.kind == "act":
            return "running" if self.content.pre <= state else "failure"
        for c in self.children:
            v = c.tick(state)
            if self.kind == "?" and v != "failure" or self.kind == ">" and v != "success":
                return v
        return "failure" if self.kind == "?" else "success"


def published(gp: GroundProblem) -> bool:
    """The algorithm as the BT Expansion authors implement it, in outline: an explicit tree that is
    ticked from the start state after every expansion (the stopping test), conditions chosen as the
    first unexpanded leaf in creation order, pruning by a scan of the expanded conditions, and the
    expanded leaf copied into its new fallback. The second baseline: what "the authors' code" costs."""
    import copy

    s0, goal = gp.task.init, gp.task.goal
    top = _Node(">")
    top.add(_Node("cond", goal))
    leaves = [top.children[0]]
    expanded: list = []
    while top.tick(s0) not in ("success", "running"):
        leaf = next((x for x in leaves if x.content not in expanded), None)
        if leaf is None:
            return False
        c = leaf.content
        fb = _Node("?")
        fb.add(copy.copy(leaf))
        for a in gp.actions:
            if c & ((a.pre | a.add) - a.delete) and not (c & a.delete):
                cp = (a.pre | c) - a.add
                if any(x <= cp for x in expanded):
                    continue
                seq = _Node(">")
                cond = _Node("cond", cp)
                seq.add(cond, _Node("act", a))
                fb.add(seq)
                leaves.append(cond)
        parent, i = leaf.parent, leaf.index
        parent.children[i] = fb
        fb.parent, fb.index = parent, i
        expanded.append(c)
    return True


def bench_random(n: int, count: int, seed: int) -> None:
    rng = random.Random(seed + n)
    problems = [random_problem(n, rng) for _ in range(count)]
    ours, base, pub, expanded, sizes = [], [], [], [], []
    from cabto.bt.nodes import size

    for gp in problems[:5]:  # warm up (first-call imports and caches stay out of the figures)
        bt_expansion(gp), baseline(gp), published(gp)
    for gp in problems:
        t = time.perf_counter()
        r = bt_expansion(gp)
        ours.append((time.perf_counter() - t) * 1000)
        t = time.perf_counter()
        b = baseline(gp)
        base.append((time.perf_counter() - t) * 1000)
        t = time.perf_counter()
        q = published(gp)
        pub.append((time.perf_counter() - t) * 1000)
        assert r.solved == b == q, "implementations disagree"
        expanded.append(r.expanded)
        sizes.append(size(r.tree) if r.tree is not None else 0)
        del r  # freed here, not inside the next problem's timing (the baselines free theirs as they return)
    med, bmed, pmed = statistics.median(ours), statistics.median(base), statistics.median(pub)
    print(f"n={n:<3} problems={count:<5} median {med:8.3f} ms  max {max(ours):9.2f} ms  "
          f"set-based {bmed:8.3f} ms ({bmed / med:5.2f}x)  published-style {pmed:8.3f} ms ({pmed / med:5.2f}x)  "
          f"expanded median {statistics.median(expanded):6.0f}  BT size median {statistics.median(sizes):5.0f}")


def bench_authors(n: int, count: int, seed: int) -> float:
    """cabto's BT Expansion against the authors' published algorithm, on the authors' own random
    generator (see authors_btexpansion.py); the same verdict on every problem. Returns the ratio of
    the medians.

    The protocol of the authors' scripts/benchmark.py: each problem is generated, then planned at
    once (its data fresh, as theirs is). Both algorithms plan every problem; which goes first
    alternates from problem to problem, so neither always meets the caches the other left behind.
    Printed: the ratio of the per-problem medians, and that of the total times (the authors' own
    figure, a sum over the problems)."""
    from authors_btexpansion import authors_bt_expansion, authors_problem

    rng = random.Random(seed + 1000 + n)
    atoms = [Atom(f"l{i}") for i in range(n)]

    def convert(start, goal, acts) -> GroundProblem:
        def atoms_of(xs):
            return frozenset(atoms[i] for i in xs)
        # Their successor is (s | add) - del (a delete wins); as cabto's (s - del) | add that is add - del.
        ground = tuple(GroundAction(a.name, (), atoms_of(a.pre), atoms_of(a.add - a.del_set), atoms_of(a.del_set))
                       for a in acts)
        return GroundProblem(Task("r", (), atoms_of(start), atoms_of(goal)), ground, frozenset(atoms))

    for _ in range(5):  # warm up (first-call imports and caches stay out of the figures)
        raw = authors_problem(n, random.Random(seed + n))
        bt_expansion(convert(*raw)).tree, authors_bt_expansion(*raw)
    ours, theirs, solved = [], [], 0
    for k in range(count):
        start, goal, acts = authors_problem(n, rng)
        gp = convert(start, goal, acts)
        for who in ((0, 1) if k % 2 == 0 else (1, 0)):
            t = time.perf_counter()
            if who == 0:
                r = bt_expansion(gp)
                r.tree  # noqa: B018 - the BT is part of the answer (theirs builds one too)
                ours.append((time.perf_counter() - t) * 1000)
            else:
                q = authors_bt_expansion(start, goal, acts)
                theirs.append((time.perf_counter() - t) * 1000)
        solved += r.solved
        assert r.solved == q, "cabto and the authors' algorithm disagree"
        del r  # freed here, not inside the next problem's timing (theirs frees its tree as it returns)
    med, amed = statistics.median(ours), statistics.median(theirs)
    print(f"n={n:<3} problems={count:<5} cabto median {med:8.4f} ms   authors' algorithm {amed:9.4f} ms   "
          f"ratio {amed / med:6.1f}x   total-time ratio {sum(theirs) / sum(ours):6.1f}x   (solved {solved}/{count})")
    return amed / med


def bench_ipc() -> None:
    from cabto.bt.nodes import execute
    from cabto.io.pddl import load_pddl
    from cabto.planning.compile import compile_plan, solve_classical
    from cabto.planning.instantiate import instantiate

    print(f"\n{'instance':<28} {'BT Expansion':>14} {'expanded':>9} {'FD+compile':>11} {'FD steps':>9}")
    for folder, prob in [("blocks", "probBLOCKS-4-0"), ("blocks", "probBLOCKS-5-0"), ("blocks", "probBLOCKS-6-0"),
                         ("gripper", "prob01"), ("hanoi", "pfile1"), ("hanoi", "pfile2"), ("depot", "pfile1"),
                         ("logistics00", "problogistics-4-0")]:
        m = load_pddl(IPC / folder / "domain.pddl", [IPC / folder / f"{prob}.pddl"])
        task = m.tasks[0]
        t = time.perf_counter()
        r = bt_expansion(instantiate(m.domain, task), time_limit=20)
        te = time.perf_counter() - t
        t = time.perf_counter()
        c = solve_classical(m.domain, task)
        tree = compile_plan(c.plan, task.goal)
        steps = len(execute(tree, task.init).actions)
        tc = time.perf_counter() - t
        bt = f"{te:.2f} s" if r.solved else f"{r.status.value}"
        print(f"{folder + '/' + prob:<28} {bt:>14} {r.expanded:>9} {tc:>9.2f} s {steps:>9}")


def bench_grounding() -> None:
    """cabto's grounder (type-respecting join + delete-relaxed reachability) against
    unified-planning's fastest tried, the Fast Downward grounder, on the same instances."""
    from unified_planning.engines import CompilationKind
    from unified_planning.shortcuts import Compiler

    from cabto.io.pddl import load_pddl, to_up_problem, up_env
    from cabto.planning.instantiate import instantiate

    up_env()
    print(f"\n{'grounding':<28} {'cabto':>9} {'actions':>8} {'UP fast-downward-grounder':>26} {'actions':>8} {'ratio':>6}")
    for folder, prob in [("blocks", "probBLOCKS-6-0"), ("gripper", "prob01"), ("hanoi", "pfile2"),
                         ("depot", "pfile1"), ("logistics00", "problogistics-4-0"), ("rovers", "pfile1"),
                         ("satellite", "pfile1")]:
        path = IPC / folder / f"{prob}.pddl"
        if not path.is_file():
            continue
        m = load_pddl(IPC / folder / "domain.pddl", [path])
        task = m.tasks[0]
        ours = []
        for _ in range(5):
            t = time.perf_counter()
            gp = instantiate(m.domain, task)
            ours.append(time.perf_counter() - t)
        problem = to_up_problem(m.domain, task)
        theirs = []
        for _ in range(3):
            t = time.perf_counter()
            with Compiler(name="fast-downward-grounder") as g:
                res = g.compile(problem, CompilationKind.GROUNDING)
            theirs.append(time.perf_counter() - t)
        a, b = statistics.median(ours), statistics.median(theirs)
        print(f"{folder + '/' + prob:<28} {a * 1000:>7.1f}ms {len(gp.actions):>8} {b * 1000:>24.1f}ms "
              f"{len(res.problem.actions):>8} {b / a:>5.1f}x")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer problems")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--no-ipc", action="store_true")
    args = ap.parse_args()
    counts = {10: 1000, 20: 300, 30: 100, 50: 30} if not args.quick else {10: 200, 20: 50, 30: 20, 50: 10}
    for n, count in counts.items():
        bench_random(n, count, args.seed)
    print("\nagainst the BT Expansion authors' published algorithm, on their generator "
          "(Caiyishuai/BTExpansion-demo, run_algorithm_selTree):")
    ratios = [bench_authors(n, count, args.seed) for n, count in counts.items()]
    print(f"smallest ratio {min(ratios):.1f}x")
    if not args.no_ipc:
        bench_ipc()
        bench_grounding()


if __name__ == "__main__":
    main()
