"""PDDL interop: the IPC round trip, exports that both parsers read, Fast Downward on every reference goal."""

import pddl
import pytest

from cabto.errors import InputError, UnsupportedError
from cabto.io.pddl import (
    bind_to_taskset, domain_to_pddl, load_domain, load_pddl, parse_domain, parse_problem,
    task_to_pddl, taskset_from_pddl, write_pddl,
)
from cabto.io.taskset import builtin_taskset_dir, builtin_taskset_names, load_taskset, reference_domain_path

from conftest import ipc_instances


#: the round trips run by default; the larger IPC domains run with --runslow (each takes seconds).
FAST_IPC = {"blocks", "gripper", "hanoi"}


def _ipc_cases():
    return [pytest.param(d, probs, id=d.parent.name,
                         marks=() if d.parent.name in FAST_IPC else pytest.mark.slow)
            for d, probs in ipc_instances()]


@pytest.mark.parametrize("domain_file, problems", _ipc_cases())
def test_ipc_round_trip_is_identity(domain_file, problems):
    model = load_pddl(domain_file, problems)
    dtext = domain_to_pddl(model.domain)
    again = parse_domain(dtext, "exported")
    assert again == model.domain
    for task in model.tasks:
        assert parse_problem(again, dtext, task_to_pddl(model.domain, task), "exported") == task


def reference(name):
    ts = load_taskset(builtin_taskset_dir() / f"{name}.yaml")
    return ts, bind_to_taskset(load_domain(reference_domain_path(name)), ts)


@pytest.mark.parametrize("name", builtin_taskset_names())
def test_reference_domain_export_parses_with_both_readers_and_fast_downward_solves(name, tmp_path):
    from unified_planning.engines import PlanGenerationResultStatus
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner

    ts, dom = reference(name)
    write_pddl(dom, ts.tasks(), tmp_path)
    d = tmp_path / "domain.pddl"
    pd = pddl.parse_domain(d)
    assert {a.name for a in pd.actions} == {s.name.lower() for s in dom.schemas}
    for goal in ts.goal_names:
        p = tmp_path / "problems" / f"{goal}.pddl"
        assert pddl.parse_problem(p).name == goal
        problem = PDDLReader().parse_problem(str(d), str(p))
        with OneshotPlanner(name="fast-downward") as planner:
            result = planner.solve(problem)
        assert result.status in (PlanGenerationResultStatus.SOLVED_SATISFICING,
                                 PlanGenerationResultStatus.SOLVED_OPTIMALLY), (name, goal)
        assert len(result.plan.actions) >= 1


def test_bound_reference_domain_keeps_task_set_spelling():
    ts, dom = reference("tidy_home")
    assert {p.name for p in dom.predicates} == {p.name for p in ts.predicates}
    assert bind_to_taskset(parse_domain(domain_to_pddl(dom)), ts) == dom


def test_binding_rejects_foreign_predicates(tmp_path):
    ts = load_taskset(builtin_taskset_dir() / "cover.yaml")
    with pytest.raises(Exception, match="type 'support' is not a type of task set 'cover'"):
        bind_to_taskset(load_domain(reference_domain_path("blocks")), ts)
    foreign = parse_domain("(define (domain d) (:requirements :strips) (:predicates (Glow)) "
                           "(:action a :parameters () :precondition () :effect (Glow)))")
    with pytest.raises(Exception, match="predicate 'glow' is not in the vocabulary of task set 'cover'"):
        bind_to_taskset(foreign, ts)


def test_negative_preconditions_and_costs_round_trip():
    text = """(define (domain sw) (:requirements :strips :typing :negative-preconditions :action-costs)
      (:types lamp) (:predicates (on ?l - lamp) (broken ?l - lamp)) (:functions (total-cost) - number)
      (:action turn-on :parameters (?l - lamp) :precondition (and (not (on ?l)) (not (broken ?l)))
        :effect (and (on ?l) (increase (total-cost) 3))))"""
    prob = ("(define (problem p) (:domain sw) (:objects l1 - lamp) (:init (= (total-cost) 0)) (:goal (on l1)) "
            "(:metric minimize (total-cost)))")
    d = parse_domain(text)
    (s,) = d.schemas
    assert {str(a) for a in s.neg_pre} == {"on(?l)", "broken(?l)"}
    t = parse_problem(d, text, prob)
    out = domain_to_pddl(d)
    assert ":negative-preconditions" in out
    assert parse_domain(out).schemas[0].neg_pre == s.neg_pre
    assert parse_problem(parse_domain(out), out, task_to_pddl(d, t)) == t


def test_costs_are_read_from_a_problem_metric():
    # UP attaches action costs to the problem's metric: read with a problem, they survive.
    text = """(define (domain sw) (:requirements :strips :action-costs) (:predicates (on))
      (:functions (total-cost) - number) (:action a :parameters () :precondition () :effect (and (on) (increase (total-cost) 3))))"""
    prob = "(define (problem p) (:domain sw) (:init (= (total-cost) 0)) (:goal (on)) (:metric minimize (total-cost)))"
    from pathlib import Path
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        Path(d, "d.pddl").write_text(text)
        Path(d, "p.pddl").write_text(prob)
        model = load_pddl(Path(d, "d.pddl"), [Path(d, "p.pddl")])
    assert model.domain.schemas[0].cost == 3.0


@pytest.mark.parametrize("req", [":conditional-effects", ":durative-actions", ":adl", ":fluents"])
def test_unsupported_requirements_are_named(req):
    text = (f"(define (domain x) (:requirements :strips {req}) (:predicates (p)) "
            "(:action a :parameters () :precondition (p) :effect (not (p))))")
    with pytest.raises(UnsupportedError, match=f"requirement {req} is not supported"):
        parse_domain(text, "x.pddl")


def test_import_into_a_task_set_needs_a_shared_initial_state(tmp_path):
    blocks = [d for d, _ in ipc_instances() if d.parent.name == "blocks"][0]
    probs = sorted(blocks.parent.glob("probBLOCKS-4-*.pddl"))
    with pytest.raises(InputError, match="different"):
        taskset_from_pddl(load_pddl(blocks, probs[:2]))
    ts = taskset_from_pddl(load_pddl(blocks, probs[:1]), name="b4")
    assert ts.name == "b4" and len(ts.goals) == 1 and len(ts.objects) == 4


def test_parameter_inequality_round_trips_and_binds_planners(tmp_path):
    """`(not (= ?a ?b))` is how cabto exports "these parameters name different objects" (what its
    consistency check verifies): it reads back, grounding respects it, and Fast Downward does too."""
    from cabto.core import parse_atom
    from cabto.core.actions import ActionSchema
    from cabto.core.tasks import Domain, Task
    from cabto.core.types import Object, Parameter, TypeHierarchy, make_predicate
    from cabto.planning.compile import solve_classical
    from cabto.planning.instantiate import instantiate

    types = TypeHierarchy.from_mapping({"arm": None, "box": None})
    preds = (make_predicate("Free", ["arm"]), make_predicate("Up", ["box"]))
    lift = ActionSchema("Lift", (Parameter("?r", "arm"), Parameter("?r2", "arm"), Parameter("?x", "box")),
                        frozenset({parse_atom("Free(?r)"), parse_atom("Free(?r2)")}),
                        frozenset({parse_atom("Up(?x)")})).with_distinct_parameters(types)
    assert lift.distinct == {("?r", "?r2")}
    dom = Domain("d", types, preds, (lift,))
    task = Task("t", (Object("left", "arm"), Object("right", "arm"), Object("big", "box")),
                frozenset({parse_atom("Free(left)"), parse_atom("Free(right)")}), frozenset({parse_atom("Up(big)")}))
    written = write_pddl(dom, [task], tmp_path)
    text = (tmp_path / "domain.pddl").read_text()
    assert "(not (= ?r ?r2))" in text and ":equality" in text
    back = load_pddl(tmp_path / "domain.pddl", [p for p in written if p.name != "domain.pddl"])
    assert back.domain.schemas[0].distinct == {("?r", "?r2")}
    assert all(a.args[0] != a.args[1] for a in instantiate(back.domain, back.tasks[0]).actions)
    plan = solve_classical(back.domain, back.tasks[0], "fast-downward").plan
    assert plan and all(a.args[0] != a.args[1] for a in plan)
    bad = text.replace("(not (= ?r ?r2))", "(= ?r ?r2)")
    with pytest.raises(UnsupportedError, match="equality"):
        parse_domain(bad)


def test_two_fast_downward_runs_at_once_from_one_folder_do_not_mix_their_tasks(tmp_path, monkeypatch):
    """The Fast Downward driver writes output.sas to the working directory; cabto's engine keeps it in
    each call's own temporary directory, so runs at once (two processes in one folder) plan their own
    tasks: each plan uses its own domain's actions, and nothing is left in the folder."""
    from concurrent.futures import ProcessPoolExecutor

    from cabto.io.pddl import up_env

    engine = up_env().factory.engine("fast-downward")()
    cmd = engine._base_cmd(str(tmp_path / "call" / "plan.txt"))
    assert cmd[cmd.index("--sas-file") + 1] == str(tmp_path / "call" / "output.sas")
    monkeypatch.chdir(tmp_path)
    with ProcessPoolExecutor(2) as pool:
        results = list(pool.map(_plan_names, ["cover", "blocks", "cover", "blocks", "tidy_home", "cover"]))
    for name, actions, schemas in results:
        assert actions and set(actions) <= schemas, name
    assert not list(tmp_path.iterdir())


def _plan_names(name):
    from cabto.planning.compile import solve_classical

    ts, dom = reference(name)
    res = solve_classical(dom, ts.tasks()[-1])
    return name, [a.schema for a in res.plan], {s.name for s in dom.schemas}


def test_a_domain_with_constants_is_written_byte_for_byte_alike_in_every_process():
    """UP's writer keeps constants in a set; their order followed the process's string hashing."""
    import os
    import subprocess
    import sys

    code = ("from cabto.io.taskset import load_taskset, builtin_taskset_dir\n"
            "from cabto.io.pddl import bind_to_taskset, load_domain\n"
            "from cabto.io.pddl.writing import domain_to_pddl\n"
            "from cabto.io.taskset import reference_domain_path\n"
            "ts = load_taskset(builtin_taskset_dir() / 'storage.yaml')\n"
            "print(domain_to_pddl(ts.domain(bind_to_taskset(load_domain(reference_domain_path('storage')), ts).schemas)))\n")
    texts = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                            env={**os.environ, "PYTHONHASHSEED": str(seed)}).stdout for seed in (1, 2, 3, 4)}
    assert len(texts) == 1
    assert "box_board center_table - surface" in texts.pop()  # the task set's order of objects
