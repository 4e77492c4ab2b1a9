"""Held-out goals: is an exported domain worth handing to a planner for goals the task set never named?

For a grounded task set, N goals the task set does not name are drawn (seeded): walks of 1 to 10
random applicable actions from the initial state, in the reference domain where there is one
(else in the grounded models), and 1 to 4 of the atoms the walk made true. Each goal is written as
a PDDL problem beside the exported ``domain.pddl``, read back from the files and planned by Fast
Downward (as a user would), then run on the robot in the simulator with a Fast Downward plan compiled
into a reactive BT (``cabto run --goal-atoms ... --planner fast-downward``). Per goal: planned,
reached, and every completed action whose observed outcome differed from its model.
"""

from __future__ import annotations

import random
from pathlib import Path
from typing import Any

from cabto.core import Atom, Task

WALK = (1, 10)   # actions per walk
MAX_ATOMS = 4    # atoms per goal


def draw_goals(ts, domain, n: int, seed: int = 0) -> list[frozenset[Atom]]:
    """``n`` distinct goals (fewer if the walks find fewer), none of them a goal of ``ts``, each of
    1 to ``MAX_ATOMS`` atoms made true by a random walk in ``domain`` from the initial state."""
    from cabto.planning.instantiate import instantiate

    problem = instantiate(domain, Task("walk", ts.objects, ts.init, ts.goal(ts.goal_names[0])), distinct=True)
    rng = random.Random(f"heldout:{seed}:{ts.name}")
    named = {g for _, g in ts.goals}
    goals: list[frozenset[Atom]] = []
    for _ in range(60 * max(1, n)):
        if len(goals) >= n:
            break
        state = ts.init
        for _ in range(rng.randint(*WALK)):
            applicable = [a for a in problem.actions if a.applicable(state)]
            if not applicable:
                break
            state = rng.choice(applicable).apply(state)
        made = sorted(state - ts.init)
        if not made:
            continue
        goal = frozenset(rng.sample(made, rng.randint(1, min(MAX_ATOMS, len(made)))))
        if goal not in named and goal not in goals:
            goals.append(goal)
    return goals


def heldout_rows(ts, system, export_dir: str | Path, goals: list[frozenset[Atom]], *, sim, policy_types: dict,
                 seed: int = 0, plan_time: float = 60.0, say=None) -> list[dict[str, Any]]:
    """Plan each goal through the exported files with Fast Downward, and run it on the robot."""
    from cabto.deploy import deploy
    from cabto.deploy.goals import add_goals
    from cabto.errors import CabtoError
    from cabto.io.files import write_atomic
    from cabto.io.pddl import load_pddl, task_to_pddl
    from cabto.planning.compile import solve_classical
    from cabto.plugins.builtin import ClassicalPlanner

    export_dir = Path(export_dir)
    domain_path = export_dir / "domain.pddl"
    # the problems are written as the export writes its own (over the task set's vocabulary, with the
    # exported actions), and read back together with domain.pddl from the files
    names = {s.name.lower() for s in load_pddl(domain_path).domain.schemas}
    writer = ts.domain(tuple(s for s in system.schemas if s.name.lower() in names))
    planner = ClassicalPlanner("fast-downward")
    rows = []
    with_goals, names = add_goals(ts, goals, "heldout")
    for name, goal in zip(names, goals):
        atoms = sorted(map(str, goal))
        if say:
            say("heldout", f"{ts.name}: {name} = {', '.join(atoms)}")
        row: dict[str, Any] = {"goal": name, "atoms": atoms, "planned": False, "reached": False, "plan_steps": None,
                               "reason": "", "deviations": [], "failures": []}
        path = write_atomic(export_dir / "heldout" / f"{name}.pddl",
                            task_to_pddl(writer, Task(name, ts.objects, ts.init, goal)))
        try:
            model = load_pddl(domain_path, [path])
            found = solve_classical(model.domain, model.tasks[0], "fast-downward", timeout=plan_time)
        except CabtoError as e:  # the exported files do not read or plan: that is the finding
            row["reason"] = f"planning through the files failed: {e.message}"
            rows.append(row)
            continue
        if not found.solved:
            row["reason"] = f"Fast Downward on the exported domain: {found.status}"
            rows.append(row)
            continue
        row["planned"], row["plan_steps"] = True, len(found.plan)
        sim.load(with_goals, seed=seed)
        r = deploy(with_goals, system, name, sim=sim, policy_types=policy_types, seed=seed, frames=False,
                   planner=planner, plan_time=plan_time)
        row.update(reached=r.success, reason=r.reason, deviations=r.deviations, failures=r.failures,
                   actions=len(r.actions))
        rows.append(row)
    return rows


def heldout_summary(rows: list[dict]) -> dict:
    n = len(rows)
    return {"goals": n, "planned": round(sum(r["planned"] for r in rows) / n, 4) if n else 0.0,
            "reached": round(sum(r["reached"] for r in rows) / n, 4) if n else 0.0}
