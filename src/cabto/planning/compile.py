"""BTs from classical plans: solve with a unified-planning engine, then backchain.

The plan a1..an is regressed from the goal: c_n = goal and
c_{i-1} = pre(a_i) ∪ (c_i \\ add(a_i)). The BT is the chain
Fallback(c_n, Sequence(Fallback(c_{n-1}, ...), a_n)): each step guarded by its
postcondition and expanded into its precondition and action, so ticking it
from the initial state reaches the goal, and it skips ahead (or recovers)
whenever a later condition already holds. This is the fast path for tasks too
large for BT Expansion's backward search.
"""

from __future__ import annotations

from dataclasses import dataclass

from cabto.bt.nodes import Action, Condition, Fallback, Node, Sequence
from cabto.core import Atom, Domain, GroundAction, Task
from cabto.errors import CabtoError, InputError


@dataclass(frozen=True)
class ClassicalResult:
    solved: bool
    plan: tuple[GroundAction, ...]
    status: str
    engine: str


def available_engines() -> list[str]:
    from cabto.io.pddl import up_env

    return sorted(up_env().factory.engines)


def solve_classical(domain: Domain, task: Task, engine: str = "fast-downward",
                    timeout: float | None = None) -> ClassicalResult:
    """Solve ``task`` with the unified-planning engine called ``engine``."""
    from unified_planning.engines import PlanGenerationResultStatus as PS
    from unified_planning.shortcuts import OneshotPlanner

    from cabto.io.pddl import to_up_problem, up_env

    env = up_env()
    if engine not in env.factory.engines:
        raise InputError(f"unknown planner {engine!r}; available: bt-expansion, {', '.join(available_engines())}")
    problem = to_up_problem(domain, task)
    try:
        with OneshotPlanner(name=engine) as planner:
            res = planner.solve(problem, timeout=timeout)
    except CabtoError:
        raise
    except Exception as e:  # an engine that cannot handle the problem kind, a crash...
        raise InputError(f"planner {engine!r} failed: {str(e).splitlines()[0] if str(e) else type(e).__name__}") from None
    solved = res.status in (PS.SOLVED_SATISFICING, PS.SOLVED_OPTIMALLY)
    plan: list[GroundAction] = []
    if solved and res.plan is not None:
        for ai in res.plan.actions:
            schema = domain.schema_map.get(ai.action.name) or next(
                s for s in domain.schemas if s.name.lower() == ai.action.name.lower())
            plan.append(schema.ground([p.object().name for p in ai.actual_parameters]))
    return ClassicalResult(solved, tuple(plan), res.status.name.lower(), engine)


def compile_plan(plan: list[GroundAction] | tuple[GroundAction, ...], goal: frozenset[Atom]) -> Node:
    """The reactive backchaining BT of ``plan`` for ``goal``."""
    conds = [frozenset(goal)]
    for a in reversed(plan):
        conds.append(a.pre | (conds[-1] - a.add))
    conds.reverse()  # conds[i] must hold before plan[i]; conds[-1] is the goal
    node: Node = Condition(conds[0])
    for i, a in enumerate(plan):
        node = Fallback((Condition(conds[i + 1]), Sequence((node, Action(a)))))
    return node
