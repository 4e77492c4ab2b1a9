"""Ticking an exported BehaviorTree.CPP v4 XML in the real BehaviorTree.CPP (behaviortreepy), with
conditions that read a STRIPS state and actions that apply their effects to it.

behaviortreepy's simple registration declares no ports, so each leaf's ports are moved into its
``name`` attribute (``On(a, place_a)``, in the order of its ``TreeNodesModel`` entry), which
BehaviorTree.CPP accepts on any node; the callbacks read the leaf's atom or action from its name."""

from __future__ import annotations

import xml.etree.ElementTree as ET

from cabto.core.atoms import parse_atom


def tick_in_btcpp(xml: str, goal: str, domain, state: frozenset, max_ticks: int = 1000):
    """Tick tree ``goal`` of ``xml`` until it ends; return (final status name, the actions it ran in
    order, as ``Name(arg, ...)``, the final state)."""
    import behaviortreepy as btpy

    root = ET.fromstring(xml)
    model = {el.get("ID"): (el.tag, [p.get("name") for p in el]) for el in root.find("TreeNodesModel")}
    for bt in root.findall("BehaviorTree"):
        for el in bt.iter():
            if el.tag in model:
                args = [el.attrib[p] for p in model[el.tag][1]]
                el.attrib.clear()
                el.set("name", f"{el.tag}({', '.join(args)})")
    root.remove(root.find("TreeNodesModel"))
    world = {"state": frozenset(state), "calls": []}
    schemas = {s.name: s for s in domain.schemas}

    def condition(node):
        return btpy.NodeStatus.SUCCESS if parse_atom(node.name()) in world["state"] else btpy.NodeStatus.FAILURE

    def action(node):
        call = parse_atom(node.name())  # an action call reads like an atom: Name(arg, ...)
        ground = schemas[call.predicate].ground(list(call.args))
        if not ground.applicable(world["state"]):
            return btpy.NodeStatus.FAILURE
        world["state"] = ground.apply(world["state"])
        world["calls"].append(str(call))
        return btpy.NodeStatus.SUCCESS

    factory = btpy.BehaviorTreeFactory()
    for nid, (kind, _) in model.items():
        (factory.register_simple_condition if kind == "Condition" else factory.register_simple_action)(
            nid, condition if kind == "Condition" else action)
    factory.register_behavior_tree_from_text(ET.tostring(root, encoding="unicode"))
    tree = factory.create_tree(goal)
    status = None
    for _ in range(max_ticks):
        status = tree.tick_once()
        if status in (btpy.NodeStatus.SUCCESS, btpy.NodeStatus.FAILURE):
            break
    return btpy.to_string(status) if hasattr(btpy, "to_string") else str(status), world["calls"], world["state"]
