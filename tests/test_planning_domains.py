"""Both planners on every reference goal and on small IPC instances; plans validated by unified-planning."""

import pytest

from cabto.bt.export import node_ids, to_btcpp_xml
from cabto.bt.nodes import Status, execute
from cabto.io.pddl import bind_to_taskset, load_domain, load_pddl, to_up_problem
from cabto.io.taskset import builtin_taskset_dir, builtin_taskset_names, load_taskset, reference_domain_path
from cabto.planning.compile import compile_plan, solve_classical
from cabto.planning.expansion import bt_expansion
from cabto.planning.instantiate import instantiate

from conftest import IPC


def validate_with_up(domain, task, actions):
    from unified_planning.plans import ActionInstance, SequentialPlan
    from unified_planning.shortcuts import PlanValidator

    pb = to_up_problem(domain, task)
    plan = SequentialPlan([ActionInstance(pb.action(a.schema), [pb.object(x) for x in a.args]) for a in actions])
    with PlanValidator(name="sequential_plan_validator") as v:
        return v.validate(pb, plan).status.name == "VALID"


def reference_tasks():
    out = []
    for name in builtin_taskset_names():
        ts = load_taskset(builtin_taskset_dir() / f"{name}.yaml")
        dom = bind_to_taskset(load_domain(reference_domain_path(name)), ts)
        out += [(name, dom, t) for t in ts.tasks()]
    return out


@pytest.mark.parametrize("name, dom, task", reference_tasks(), ids=lambda x: x if isinstance(x, str) else getattr(x, "name", ""))
def test_reference_goal_solved_by_both_planners_and_validated(name, dom, task):
    result = bt_expansion(instantiate(dom, task))
    assert result.solved, result.context.to_text()
    run = execute(result.tree, task.init)
    assert run.status is Status.SUCCESS and task.goal <= run.state
    assert validate_with_up(dom, task, run.actions)
    cres = solve_classical(dom, task, "fast-downward")
    assert cres.solved
    crun = execute(compile_plan(cres.plan, task.goal), task.init)
    assert crun.status is Status.SUCCESS and validate_with_up(dom, task, crun.actions)


SMALL_IPC = [("blocks", "probBLOCKS-4-0"), ("blocks", "probBLOCKS-5-0"), ("blocks", "probBLOCKS-6-0"),
             ("gripper", "prob01"), ("hanoi", "pfile1"), ("hanoi", "pfile2"), ("depot", "pfile1"),
             pytest.param("logistics00", "problogistics-4-0", marks=pytest.mark.slow)]  # 20 s of BT Expansion
CLASSICAL_IPC = SMALL_IPC


@pytest.mark.parametrize("folder, prob", SMALL_IPC)
def test_ipc_bt_expansion(folder, prob):
    m = load_pddl(IPC / folder / "domain.pddl", [IPC / folder / f"{prob}.pddl"])
    task = m.tasks[0]
    result = bt_expansion(instantiate(m.domain, task), time_limit=60)
    assert result.solved
    run = execute(result.tree, task.init)
    assert task.goal <= run.state and validate_with_up(m.domain, task, run.actions)


@pytest.mark.parametrize("folder, prob", CLASSICAL_IPC)
def test_ipc_fast_downward_compiled(folder, prob):
    m = load_pddl(IPC / folder / "domain.pddl", [IPC / folder / f"{prob}.pddl"])
    task = m.tasks[0]
    cres = solve_classical(m.domain, task)
    assert cres.solved
    run = execute(compile_plan(cres.plan, task.goal), task.init)
    assert task.goal <= run.state and validate_with_up(m.domain, task, run.actions)


def test_pyperplan_engine_by_name():
    m = load_pddl(IPC / "blocks" / "domain.pddl", [IPC / "blocks" / "probBLOCKS-4-0.pddl"])
    assert solve_classical(m.domain, m.tasks[0], "pyperplan").solved


@pytest.mark.parametrize("name", builtin_taskset_names())
def test_exported_xml_loads_in_behaviortree_cpp(name):
    import xml.etree.ElementTree as ET

    import behaviortreepy as btpy

    ts = load_taskset(builtin_taskset_dir() / f"{name}.yaml")
    dom = bind_to_taskset(load_domain(reference_domain_path(name)), ts)
    trees = {t.name: bt_expansion(instantiate(dom, t)).tree for t in ts.tasks()}
    xml = to_btcpp_xml(trees, dom)
    root = ET.fromstring(xml)
    assert root.get("BTCPP_format") == "4"
    # ports are declared in TreeNodesModel; every attribute used must be a declared port
    model = {el.get("ID"): {p.get("name") for p in el} for el in root.find("TreeNodesModel")}
    conds, acts = node_ids(dom)
    for bt in root.findall("BehaviorTree"):
        for el in bt.iter():
            if el.tag in model:
                assert set(el.attrib) <= model[el.tag], (el.tag, el.attrib)
    # the real BehaviorTree.CPP parser: register every node, load the structure (ports stripped,
    # since behaviortreepy's simple registration cannot declare ports)
    for bt in root.findall("BehaviorTree"):
        for el in bt.iter():
            if el.tag in model:
                el.attrib.clear()
    root.remove(root.find("TreeNodesModel"))
    stripped = ET.tostring(root, encoding="unicode")
    factory = btpy.BehaviorTreeFactory()
    for cid in conds:
        factory.register_simple_condition(cid, lambda node: btpy.NodeStatus.SUCCESS)
    for aid in acts:
        factory.register_simple_action(aid, lambda node: btpy.NodeStatus.SUCCESS)
    factory.register_behavior_tree_from_text(stripped)
    for goal in trees:
        tree = factory.create_tree(goal)
        assert tree is not None


@pytest.mark.parametrize("name", builtin_taskset_names())
def test_exported_xml_ticked_in_behaviortree_cpp_runs_the_actions_cabto_runs(name):
    """The exported XML, ticked by the real BehaviorTree.CPP with conditions that read a STRIPS state
    and actions that apply their effects (tests/btcpp.py), from the initial state and from every
    state along the way: it reaches the goal with the same actions in the same order as cabto's own
    ticking. (Nodes stubbed to SUCCESS would pass a tree whose leaves name the wrong atoms: the
    mutation below, arguments swapped, is caught.)"""
    from btcpp import tick_in_btcpp
    from cabto.bt.nodes import execute

    ts = load_taskset(builtin_taskset_dir() / f"{name}.yaml")
    dom = bind_to_taskset(load_domain(reference_domain_path(name)), ts)
    caught = swappable = 0
    for t in ts.tasks():
        tree = bt_expansion(instantiate(dom, t)).tree
        xml = to_btcpp_xml({t.name: tree}, dom)
        states = [ts.init]
        for a in execute(tree, ts.init).actions:
            states.append(a.apply(states[-1]))
        for s in states:
            status, calls, final = tick_in_btcpp(xml, t.name, dom, s)
            assert status == "SUCCESS" and t.goal <= final, (t.name, status)
            assert calls == [str(a) for a in execute(tree, s).actions], t.name
        mutant, n = _swap_ports(xml)
        if n:
            swappable += 1
            caught += any(tick_in_btcpp(mutant, t.name, dom, s)[1] != tick_in_btcpp(xml, t.name, dom, s)[1]
                          for s in states)
    assert caught == swappable


def _swap_ports(xml: str) -> tuple[str, int]:
    """``xml`` with the two arguments of every two-argument leaf swapped, and how many were."""
    import xml.etree.ElementTree as ET

    root = ET.fromstring(xml)
    n = 0
    for bt in root.findall("BehaviorTree"):
        for el in bt.iter():
            if "x1" in el.attrib and "x2" in el.attrib and el.attrib["x1"] != el.attrib["x2"]:
                el.attrib["x1"], el.attrib["x2"] = el.attrib["x2"], el.attrib["x1"]
                n += 1
    return ET.tostring(root, encoding="unicode"), n
