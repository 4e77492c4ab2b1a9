"""BT Expansion on random problems in the style of the BT Expansion paper, and on IPC instances.

Run: python benchmarks/bench_expansion.py [--quick]
     python benchmarks/bench_expansion.py --authors PATH [--quick] [--seed S]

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

``--authors PATH``: instead, cabto against the published code itself, not a re-implementation.
PATH is the root of a local clone of Caiyishuai/BTExpansion-demo (fetched by you, e.g.
``git clone https://github.com/Caiyishuai/BTExpansion-demo``; nothing of it is copied into this
repository): its ``src/`` is put on ``sys.path`` at run time and its generator
``bt_expansion.planning.get_act_start_goal(literals_num=n, depth=n, iters=n)`` and algorithm
``bt_expansion.algorithm.BTExpAlgorithm.run_algorithm_selTree`` are imported from there (they need
numpy, tabulate and py_trees installed). For 10, 20, 30 and 50 literals, several seeds each
(``--seed S``: the first, S + 1 by default; ``random`` is seeded with each before generating, since
the generator draws from the global ``random``), every problem is converted to cabto's input and
solved by both, side by side in this process: which goes first alternates from problem to problem,
the cyclic garbage collector is paused inside each timed call (and each tree is freed outside it),
and each problem is generated and converted just before both plan it (the protocol of the authors'
own benchmark loop: both inputs fresh). Printed per size: the problems, the
median number of actions, the median time of each, the ratio of the medians, the median of the
per-problem ratios, how many verdicts (solved or not) agree, and, of the problems both solve, on how
many cabto's BT, ticked from the start, reaches the goal. About a minute and a half on one core (``--quick``:
under a minute). Only this comparison runs with ``--authors``.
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


def load_published(root: str):
    """``get_act_start_goal`` and ``BTExpAlgorithm`` from a local clone of Caiyishuai/BTExpansion-demo
    (``root`` is the clone's top folder; its ``src/`` goes on ``sys.path``, as its ``main.py`` does)."""
    src = Path(root).expanduser().resolve() / "src"
    if not (src / "bt_expansion" / "algorithm.py").is_file() or not (src / "bt_expansion" / "planning.py").is_file():
        raise SystemExit(f"--authors {root}: expected the root of a clone of Caiyishuai/BTExpansion-demo "
                         "(with src/bt_expansion/algorithm.py and planning.py)")
    sys.path.insert(0, str(src))
    try:
        from bt_expansion.algorithm import BTExpAlgorithm
        from bt_expansion.planning import get_act_start_goal
    except ImportError as e:  # its imports: numpy, tabulate, py_trees (see the clone's requirements.txt)
        raise SystemExit(f"--authors {root}: importing the published code failed ({e}); "
                         "install what it imports (pip install numpy tabulate py_trees)") from e
    return get_act_start_goal, BTExpAlgorithm


def published_to_ground(n: int, start: set, goal: set, acts: list) -> GroundProblem:
    """One of the published generator's problems (integer literals 0..n-1, actions with ``pre``,
    ``add``, ``del_set``) as cabto's input. Their successor is (s | add) - del, a delete winning; cabto's
    is (s - del) | add, so cabto's add is add - del (their generator never makes the two overlap)."""
    atoms = [Atom(f"l{i}") for i in range(n)]

    def of(xs) -> frozenset:
        return frozenset(atoms[i] for i in xs)

    ground = tuple(GroundAction(a.name, (), of(a.pre), of(a.add - a.del_set), of(a.del_set)) for a in acts)
    return GroundProblem(Task("r", (), of(start), of(goal)), ground, frozenset(atoms))


PUBLISHED_SIZES = {10: (5, 400), 20: (5, 150), 30: (5, 60), 50: (5, 20)}  # literals: (seeds, problems per seed)
PUBLISHED_QUICK = {10: (2, 50), 20: (2, 25), 30: (2, 10), 50: (2, 4)}


def bench_published(root: str, sizes: dict[int, tuple[int, int]], first_seed: int) -> list[float]:
    """cabto's BT Expansion against the published code itself (see the module's doc): per literal
    count, the medians, their ratio and the median per-problem ratio; returns the ratios of medians."""
    import gc
    import io

    from cabto.bt.nodes import Status, execute

    get_act_start_goal, BTExpAlgorithm = load_published(root)
    sink = io.StringIO()  # their algorithm prints 'Failure' on an unsolvable problem

    def theirs(start, goal, acts):
        algo = BTExpAlgorithm()
        algo.clear()  # sets the counters run_algorithm_selTree increments (as their own scripts do)
        saved, sys.stdout = sys.stdout, sink
        gc.disable()
        try:
            t = time.perf_counter()
            bt = algo.run_algorithm_selTree(start, goal, acts)
            dt = time.perf_counter() - t
        finally:
            gc.enable()
            sys.stdout = saved
        sink.seek(0), sink.truncate()
        return bt is not False, dt * 1000, bt

    def ours(gp):
        gc.disable()
        t = time.perf_counter()
        r = bt_expansion(gp)
        r.tree  # noqa: B018 - the BT is part of the answer (theirs builds one too)
        dt = time.perf_counter() - t
        gc.enable()
        return r, dt * 1000

    def generate(n: int, seed: int, count: int):
        """The problems get_act_start_goal(seed, literals_num=n, depth=n, iters=n, total_count=count)
        makes, one at a time: each is generated just before it is planned (both inputs fresh, as in the
        authors' own benchmark loop). The generator draws from the global ``random`` and nothing else
        (its ``seed`` argument is unused; the module seeds ``random`` with 1 when imported), so seeding
        it here and asking for one problem at a time gives the same problems as one call for all."""
        random.seed(seed)
        for _ in range(count):
            acts, starts, goals = get_act_start_goal(seed=seed, literals_num=n, depth=n, iters=n, total_count=1)
            yield starts[0], goals[0], acts[0]

    print(f"\nagainst the published code ({Path(root).expanduser().resolve()}: get_act_start_goal(literals_num=n, "
          "depth=n, iters=n), BTExpAlgorithm.run_algorithm_selTree), side by side, which goes first "
          "alternating, the cyclic GC paused in each timed call:")
    print(f"{'literals':>8} {'problems':>8} {'actions':>7} {'cabto ms':>10} {'published ms':>13} {'ratio':>7} "
          f"{'med. ratio':>10} {'same verdict':>12} {'both solved':>11} {'BT reaches goal':>15}")
    ratios = []
    for n, (n_seeds, per_seed) in sizes.items():
        for start, goal, acts in generate(n, 10**6 + n, 3):  # warm-up: first-call costs stay out of the figures
            ours(published_to_ground(n, start, goal, acts)), theirs(start, goal, acts)
        t_ours, t_theirs, per, n_actions = [], [], [], []
        agree = solved = valid = k = 0
        for seed in range(first_seed, first_seed + n_seeds):
            for start, goal, acts in generate(n, seed, per_seed):
                gp = published_to_ground(n, start, goal, acts)
                if k % 2 == 0:
                    r, a = ours(gp)
                    q, b, bt = theirs(start, goal, acts)
                else:
                    q, b, bt = theirs(start, goal, acts)
                    r, a = ours(gp)
                k += 1
                del bt  # freed here, outside the timed calls (as cabto's result below)
                t_ours.append(a), t_theirs.append(b), per.append(b / a), n_actions.append(len(acts))
                agree += r.solved == q
                if r.solved and q:
                    solved += 1
                    run = execute(r.tree, gp.task.init)
                    valid += run.status is Status.SUCCESS and gp.task.goal <= run.state
                del r
        mo, mt = statistics.median(t_ours), statistics.median(t_theirs)
        ratios.append(mt / mo)
        print(f"{n:>8} {k:>8} {statistics.median(n_actions):>7.0f} {mo:>10.4f} {mt:>13.4f} {mt / mo:>6.1f}x "
              f"{statistics.median(per):>9.1f}x {agree:>12} {solved:>11} {valid:>15}")
    return ratios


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
    ap.add_argument("--authors", metavar="PATH",
                    help="root of a local clone of Caiyishuai/BTExpansion-demo: compare with the published code "
                         "(only that comparison runs)")
    args = ap.parse_args()
    if args.authors:
        ratios = bench_published(args.authors, PUBLISHED_QUICK if args.quick else PUBLISHED_SIZES, args.seed + 1)
        print(f"smallest ratio of medians {min(ratios):.1f}x")
        return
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
