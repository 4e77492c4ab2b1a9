"""BT exporters: ASCII, BehaviorTree.CPP v4 XML (Groot2-compatible), Graphviz dot.

BehaviorTree.CPP's plain Sequence/Fallback remember their running child; BT
Expansion's trees are reactive, so they are written as ReactiveSequence and
ReactiveFallback. Each predicate becomes a Condition node and each action
schema an Action node, declared with typed input ports in ``TreeNodesModel``
so that Groot2 can show and edit the tree.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Mapping

from cabto.bt.nodes import Action, Condition, Fallback, Node, Sequence, walk
from cabto.core import Atom, Domain

_PORT_RE = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
_RESERVED = {"ID", "name", "_autoremap", "_description"}


def to_ascii(node: Node, max_lines: int | None = None) -> str:
    """An indented text tree: '?' Fallback, '->' Sequence, '[c]' Condition, '(a)' Action."""
    lines: list[str] = []

    def rec(n: Node, depth: int) -> None:
        if max_lines is not None and len(lines) > max_lines:
            return
        pad = "  " * depth
        if isinstance(n, Condition):
            lines.append(f"{pad}[{n}]")
        elif isinstance(n, Action):
            lines.append(f"{pad}({n})")
        else:
            lines.append(f"{pad}{'?' if isinstance(n, Fallback) else '->'}")
            for c in n.children:
                rec(c, depth + 1)

    rec(node, 0)
    if max_lines is not None and len(lines) > max_lines:
        lines = lines[:max_lines] + ["  ... (truncated)"]
    return "\n".join(lines)


def _port(name: str, i: int) -> str:
    p = name.lstrip("?").replace("-", "_")
    return p if _PORT_RE.match(p) and p not in _RESERVED else f"arg{i + 1}"


class _Names:
    """Node IDs and port names for a domain (unique IDs across conditions and actions)."""

    def __init__(self, domain: Domain):
        self.cond_ports = {p.name: [_port(x.name, i) for i, x in enumerate(p.params)] for p in domain.predicates}
        self.cond_types = {p.name: list(p.types) for p in domain.predicates}
        self.act_ports = {s.name: [_port(x.name, i) for i, x in enumerate(s.parameters)] for s in domain.schemas}
        self.act_types = {s.name: [x.type for x in s.parameters] for s in domain.schemas}
        preds = {p.name for p in domain.predicates}
        self.act_id = {s.name: (f"{s.name}_action" if s.name in preds else s.name) for s in domain.schemas}
        for ports in list(self.cond_ports.values()) + list(self.act_ports.values()):
            seen: set[str] = set()
            for i, p in enumerate(ports):
                if p in seen:
                    ports[i] = f"arg{i + 1}"
                seen.add(ports[i])


def _atom_el(parent: ET.Element, atom: Atom, names: _Names) -> None:
    ports = names.cond_ports[atom.predicate]
    ET.SubElement(parent, atom.predicate, {p: v for p, v in zip(ports, atom.args)})


def _build(parent: ET.Element, node: Node, names: _Names) -> None:
    if isinstance(node, Condition):
        atoms = sorted(node.atoms)
        if not atoms:
            ET.SubElement(parent, "AlwaysSuccess")
        elif len(atoms) == 1:
            _atom_el(parent, atoms[0], names)
        else:
            seq = ET.SubElement(parent, "ReactiveSequence")
            for a in atoms:
                _atom_el(seq, a, names)
    elif isinstance(node, Action):
        ga = node.action
        ports = names.act_ports[ga.schema]
        ET.SubElement(parent, names.act_id[ga.schema], {p: v for p, v in zip(ports, ga.args)})
    else:
        el = ET.SubElement(parent, "ReactiveSequence" if isinstance(node, Sequence) else "ReactiveFallback")
        for c in node.children:
            _build(el, c, names)


def to_btcpp_xml(trees: Mapping[str, Node], domain: Domain, main: str | None = None) -> str:
    """BehaviorTree.CPP v4 XML with one BehaviorTree per entry of ``trees``."""
    names = _Names(domain)
    root = ET.Element("root", {"BTCPP_format": "4"})
    if trees:
        root.set("main_tree_to_execute", main or next(iter(trees)))
    used_preds: set[str] = set()
    used_acts: set[str] = set()
    for tid, tree in trees.items():
        bt = ET.SubElement(root, "BehaviorTree", {"ID": tid})
        _build(bt, tree, names)
        for n in walk(tree):
            if isinstance(n, Condition):
                used_preds.update(a.predicate for a in n.atoms)
            elif isinstance(n, Action):
                used_acts.add(n.action.schema)
    model = ET.SubElement(root, "TreeNodesModel")
    for p in domain.predicates:
        if p.name in used_preds:
            el = ET.SubElement(model, "Condition", {"ID": p.name})
            for port, t in zip(names.cond_ports[p.name], names.cond_types[p.name]):
                ET.SubElement(el, "input_port", {"name": port, "type": "std::string"}).text = f"a {t}"
    for s in domain.schemas:
        if s.name in used_acts:
            el = ET.SubElement(model, "Action", {"ID": names.act_id[s.name]})
            for port, t in zip(names.act_ports[s.name], names.act_types[s.name]):
                ET.SubElement(el, "input_port", {"name": port, "type": "std::string"}).text = f"a {t}"
    ET.indent(root, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def node_ids(domain: Domain) -> tuple[list[str], list[str]]:
    """(condition IDs, action IDs) that :func:`to_btcpp_xml` uses for ``domain``."""
    names = _Names(domain)
    return [p.name for p in domain.predicates], [names.act_id[s.name] for s in domain.schemas]


def to_dot(tree: Node, name: str = "bt") -> str:
    """Graphviz dot text (through py_trees' renderer; no Graphviz binary needed)."""
    import py_trees

    from cabto.bt.runtime import to_py_trees

    return py_trees.display.dot_tree(to_py_trees(tree, world=None)).to_string()
