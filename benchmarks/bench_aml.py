"""cabto's learner against the published action-model learners (AMLGym), on IPC domains with opaque names.

Run: python benchmarks/bench_aml.py [--domains blocks,gripper,...] [--train 2] [--timeout 180] [--seed 0]

needs the ``bench-aml`` extra (``pip install -e '.[bench-aml]' -e plugins/cabto-example``, best in a
venv of its own: it brings torch and the learners), else it says so and stops.

For each IPC domain of ``tests/data/ipc``, the domain's predicate, action, type, object and
parameter names are replaced by opaque tokens (:func:`cabto.evaluation.aml.opaque_world`); the
initial states and goals of its ``--train`` smallest problems, side by side, form the task set, and
the next three problems are held out. The true (renamed) domain plays the robot in the example
plugin's symbolic simulator, each skill one of its actions, and cabto's normal grounding loop (the
offline proposer: discovery, generalization, precondition tests, planning feedback, refinement)
learns the models. Beside it, AMLGym's learners, fed from the same world:

- SAM, OffLAM, NOLAM, ROSAME (offline, learn from traces): cabto's own executed probes, each a
  one-step trace (state, action, next state) of an action the world ran (refused ones are left out:
  these learners take executed actions only), so they see exactly what cabto saw;
- the information-gain agent (online): explores the same world (the training problem in
  unified-planning's simulator of the same true domain) with as many steps as cabto executed.

Every learned domain is scored by AMLGym's own metrics against the true domain: syntactic precision
and recall of preconditions (pre), add effects (add) and delete effects (del), and problem solving
(the held-out problems solved by Fast Downward with the learned domain whose plan is valid in the
true domain). ``exec`` is the number of actions executed in the world to reach the model (cabto:
probes and the loop's consistency checks; offline learners: the traces they got, which cabto paid
for; online: the steps taken). Each learner runs in a child process with ``--timeout`` seconds; one
that fails (an import error, a crash, a time-out) is printed with the reason and the run goes on.
About 10-20 minutes on one core for all nine domains.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import multiprocessing
import os
import signal
import tempfile
import time
import traceback
from pathlib import Path

IPC = Path(__file__).resolve().parents[1] / "tests" / "data" / "ipc"  # vendored, see its README.md
DOMAINS = ["blocks", "gripper", "logistics00", "depot", "ferry", "hanoi", "tyreworld", "satellite", "rovers"]
OFFLINE = ["SAM", "OffLAM", "NOLAM", "ROSAME"]
ONLINE = ["InformationGainAgent"]


# -- child processes ---------------------------------------------------------------------------------


def _child(conn, fn, args):
    os.setsid()  # a group of its own: whatever it starts (planners, pools) ends with it
    try:
        with contextlib.redirect_stdout(io.StringIO()):
            conn.send(("ok", fn(*args)))
    except BaseException as e:  # noqa: BLE001  (a baseline's crash is a result to print)
        last = traceback.extract_tb(e.__traceback__)[-1] if e.__traceback__ else None
        where = f" at {Path(last.filename).name}:{last.lineno}" if last else ""
        conn.send(("error", f"{type(e).__name__}: {str(e).splitlines()[0][:160] if str(e) else ''}{where}"))


def limited(fn, args, timeout: float):
    """``fn(*args)`` in a forked child: ("ok", value), ("error", why) or ("timeout", why)."""
    ctx = multiprocessing.get_context("fork")
    recv, send = ctx.Pipe(duplex=False)
    p = ctx.Process(target=_child, args=(send, fn, args))
    p.start()
    send.close()
    if recv.poll(timeout):
        try:
            out = recv.recv()
        except EOFError:
            out = ("error", f"the process died (exit code {p.exitcode})")
    else:
        out = ("timeout", f"no model within {timeout:.0f} s")
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(p.pid, signal.SIGKILL)
    p.join()
    return out


# -- files in AMLGym's formats --------------------------------------------------------------------------


def _atoms(state) -> str:
    return " ".join(f"({a.predicate.lower()}{''.join(' ' + x for x in a.args)})" for a in sorted(state))


def write_traces(traces, folder: Path, problem: str) -> list[str]:
    """cabto's executed probes as AMLGym trajectory files, one per probe the world ran, each beside
    the problem it ran in (``trajectories/N_traj`` and ``problems/N_prob.pddl``, where ROSAME looks)."""
    paths = []
    (folder / "trajectories").mkdir(parents=True)
    (folder / "problems").mkdir()
    for steps in traces:
        (before, (skill, args), after), = steps
        if after is None:
            continue
        text = f"(:trajectory\n\n(:state {_atoms(before)})\n\n(:action ({skill.lower()} {' '.join(args)}))\n\n" \
               f"(:state {_atoms(after)})\n\n)"
        p = folder / "trajectories" / f"{len(paths)}_traj"
        p.write_text(text)
        (folder / "problems" / f"{len(paths)}_prob.pddl").write_text(problem)
        paths.append(str(p))
    return paths


def cabto_domain_text(world, schemas) -> str:
    from dataclasses import replace

    from cabto.core import Domain
    from cabto.io.pddl import domain_to_pddl

    d = world.domain
    learned = {s.name for s in schemas}
    # an action cabto has no model of is written empty (as AMLGym's empty domain has it): scored, not a crash
    empty = tuple(replace(s, pre=frozenset(), add=frozenset(), delete=frozenset(), neg_pre=frozenset())
                  for s in d.schemas if s.name not in learned)
    return domain_to_pddl(Domain(d.name, d.types, d.predicates, tuple(schemas) + empty, d.constants))


# -- the learners ---------------------------------------------------------------------------------------


def run_cabto(world, seed: int):
    from cabto.evaluation.aml import learn, model_differences

    r = learn(world, seed=seed)
    return cabto_domain_text(world, r.schemas), r.executions, r.traces, model_differences(r.schemas, world.domain)


def run_offline(name: str, empty: str, traces: list[str], workdir: str) -> str:
    from amlgym.algorithms import get_algorithm

    os.chdir(workdir)  # the adapters write ./tmp
    return get_algorithm(name).learn(empty, traces)


def run_online(name: str, true_domain: str, problem: str, empty: str, steps: int, workdir: str, seed: int):
    from amlgym.algorithms import get_algorithm
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import SequentialSimulator

    os.chdir(workdir)
    pb = PDDLReader().parse_problem(true_domain, problem)
    model, trajectory = get_algorithm(name, max_steps=steps).learn(SequentialSimulator(problem=pb), empty, seed=seed)
    return model, len(trajectory.actions)


def score(learned: str, true_domain: str, problems: list[str], workdir: str) -> dict:
    from amlgym.metrics import problem_solving, syntactic_precision, syntactic_recall

    os.chdir(workdir)
    p, r = syntactic_precision(learned, true_domain), syntactic_recall(learned, true_domain)
    s = problem_solving(learned, true_domain, problems, timeout=60, show_progress=False)
    return {"p": p, "r": r, "solved": s["solving_ratio"]}


# -- one domain --------------------------------------------------------------------------------------------


def bench_domain(name: str, args, rows: list) -> None:
    from amlgym.util.util import empty_domain

    from cabto.evaluation.aml import opaque_world
    from cabto.io.pddl import domain_to_pddl, task_to_pddl

    world = opaque_world(IPC / name, train=args.train)
    with tempfile.TemporaryDirectory(prefix=f"bench-aml-{name}-") as tmp:
        t = Path(tmp)
        true = t / "true.pddl"
        true.write_text(domain_to_pddl(world.domain))
        empty = empty_domain(str(true), str(t / "empty.pddl"))
        held = []
        for task in world.heldout:
            (t / f"{task.name}.pddl").write_text(task_to_pddl(world.domain, task))
            held.append(str(t / f"{task.name}.pddl"))
        train_problem = t / "train.pddl"
        train_problem.write_text(task_to_pddl(world.domain, world.taskset.tasks()[0]))

        def finish(learner: str, status, text: str | None, executions, seconds: float, note: str = "") -> None:
            if status != "ok":
                rows.append((name, learner, None, executions, seconds, text))
                return
            path = t / f"learned-{learner}.pddl"
            path.write_text(text)
            got = limited(score, (str(path), str(true), held, tempfile.mkdtemp(dir=tmp)), args.timeout)
            rows.append((name, learner, got[1] if got[0] == "ok" else None, executions, seconds,
                         note if got[0] == "ok" else f"scoring failed: {got[1]}"))

        t0 = time.perf_counter()
        status, value = limited(run_cabto, (world, args.seed), args.timeout)
        secs = time.perf_counter() - t0
        if status != "ok":
            finish("cabto", status, value, None, secs)
            print(f"{name}: cabto did not run ({value}); the baselines that learn from its traces cannot either")
            return
        text, executions, traces, diffs = value
        note = "exact (up to renaming)" if not diffs else f"{len(diffs)} differences, e.g. {diffs[0]}"
        finish("cabto", "ok", text, executions, secs, note)
        paths = write_traces(traces, t / "traces", train_problem.read_text())
        for learner in OFFLINE:
            t0 = time.perf_counter()
            status, value = limited(run_offline, (learner, empty, paths, tempfile.mkdtemp(dir=tmp)), args.timeout)
            finish(learner, status, value, len(paths), time.perf_counter() - t0, "cabto's executed probes")
        for learner in ONLINE:
            t0 = time.perf_counter()
            status, value = limited(run_online, (learner, str(true), str(train_problem), empty, executions,
                                                 tempfile.mkdtemp(dir=tmp), args.seed), args.timeout)
            model, steps = value if status == "ok" else (value, None)
            finish(learner, status, model, steps, time.perf_counter() - t0)


# -- the table ------------------------------------------------------------------------------------------------


def _f(x) -> str:
    return "  -" if x is None else f"{float(x):.2f}"


def print_rows(rows: list) -> None:
    print(f"{'domain':12} {'learner':21} {'pre P':>5} {'pre R':>5} {'add P':>5} {'add R':>5} {'del P':>5} "
          f"{'del R':>5} {'solved':>6} {'exec':>6} {'time':>6}  note")
    for name, learner, s, executions, seconds, note in rows:
        if s is None:
            cells = " ".join(f"{'-':>5}" for _ in range(6)) + f" {'-':>6}"
        else:
            p, r = s["p"], s["r"]
            cells = " ".join(f"{_f(v):>5}" for v in (p["precs_pos"], r["precs_pos"], p["eff_pos"], r["eff_pos"],
                                                    p["eff_neg"], r["eff_neg"])) + f" {_f(s['solved']):>6}"
        ex = "-" if executions is None else str(executions)
        print(f"{name:12} {learner:21} {cells} {ex:>6} {seconds:5.0f}s  {note}", flush=True)


def compare(rows: list) -> None:
    """cabto against the best published learner that ran, per domain (by mean of the six figures)."""
    def mean(s):
        return sum(float(s[k][m]) for k in ("p", "r") for m in ("precs_pos", "eff_pos", "eff_neg")) / 6

    print("\ncabto vs the best published learner that ran (mean of the six syntactic figures; solved):")
    for name in dict.fromkeys(r[0] for r in rows):
        mine = next((r for r in rows if r[0] == name and r[1] == "cabto" and r[2]), None)
        others = [r for r in rows if r[0] == name and r[1] != "cabto" and r[2]]
        if mine is None or not others:
            print(f"  {name}: {'cabto' if mine is None else 'no baseline'} did not run")
            continue
        best = max(others, key=lambda r: (mean(r[2]), r[2]["solved"]))
        verdict = "at or above" if (mean(mine[2]), mine[2]["solved"]) >= (mean(best[2]), best[2]["solved"]) \
            else "below"
        print(f"  {name}: cabto {mean(mine[2]):.2f} solved {_f(mine[2]['solved'])}; best {best[1]} "
              f"{mean(best[2]):.2f} solved {_f(best[2]['solved'])}: cabto {verdict}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--domains", default=",".join(DOMAINS))
    ap.add_argument("--train", type=int, default=2, help="problems side by side in the task set")
    ap.add_argument("--timeout", type=float, default=180.0, help="seconds per learner (and per scoring)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
    try:
        import amlgym  # noqa: F401
    except ImportError as e:
        raise SystemExit(f"bench_aml needs AMLGym ({e}): pip install -e '.[bench-aml]' -e plugins/cabto-example") from None
    start = time.perf_counter()
    rows: list = []
    for name in args.domains.split(","):
        n0 = len(rows)
        bench_domain(name, args, rows)
        print_rows(rows[n0:])
    print("\nall domains:")
    print_rows(rows)
    compare(rows)
    print(f"\n{time.perf_counter() - start:.0f} s in all")


if __name__ == "__main__":
    main()
