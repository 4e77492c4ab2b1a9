"""cabto's built-in planners and exporters, registered through the same hooks as any plugin.

The hook implementations are ``trylast``, so an installed plugin that
registers the same name takes precedence. Nothing heavy is imported here:
each planner imports its engine when it plans.
"""

from __future__ import annotations

from types import SimpleNamespace
from typing import TYPE_CHECKING

from cabto.plugins.interfaces import Exporter, PlanOutcome, Planner
from cabto.plugins.registry import Registration, hookimpl

if TYPE_CHECKING:  # pragma: no cover - typing only
    from cabto.bt.nodes import Node
    from cabto.core.tasks import Domain, Task


class BTExpansionPlanner(Planner):
    """BT Expansion (Cai et al., AAAI 2021): sound and complete backward BT planning."""

    def plan(self, domain: Domain, task: Task, *, time_limit: float | None = None, max_expanded: int | None = None,
             full_tree: bool = False) -> PlanOutcome:
        from cabto.planning.expansion import bt_expansion
        from cabto.planning.instantiate import instantiate

        res = bt_expansion(instantiate(domain, task), max_expanded=max_expanded, time_limit=time_limit,
                           output="full" if full_tree else "chain")
        return PlanOutcome(res.status.value, res.tree, res.expanded, None if res.solved else res.context)


class AutoPlanner(Planner):
    """The default: BT Expansion when it finishes quickly, else a Fast Downward plan regressed into a
    sound BT and grown by BT Expansion around its path; unsolvable only with a proof."""

    def plan(self, domain: Domain, task: Task, *, time_limit: float | None = None, max_expanded: int | None = None,
             full_tree: bool = False) -> PlanOutcome:
        from cabto.planning.auto import plan_auto

        res = plan_auto(domain, task, time_limit=time_limit, max_expanded=max_expanded,
                        output="full" if full_tree else "chain")
        return PlanOutcome(res.status.value, res.tree, res.expanded, None if res.solved else res.context,
                           method=res.method, note=res.note)


class ClassicalPlanner(Planner):
    """A unified-planning engine's plan compiled into a reactive backchaining BT."""

    def __init__(self, engine: str = "fast-downward"):
        self.engine = engine

    def plan(self, domain: Domain, task: Task, *, time_limit: float | None = None, max_expanded: int | None = None,
             full_tree: bool = False) -> PlanOutcome:
        from cabto.planning.compile import compile_plan, solve_classical

        res = solve_classical(domain, task, self.engine, timeout=time_limit)
        if not res.solved:
            return PlanOutcome(res.status)
        return PlanOutcome("solved", compile_plan(res.plan, task.goal))


def _fast_downward() -> ClassicalPlanner:
    return ClassicalPlanner("fast-downward")


def _pyperplan() -> ClassicalPlanner:
    return ClassicalPlanner("pyperplan")


class BTCPPExporter(Exporter):
    """BehaviorTree.CPP v4 XML with a TreeNodesModel (loads in BT.CPP and Groot2)."""

    suffix = ".xml"

    def export(self, name: str, tree: Node, domain: Domain) -> str:
        from cabto.bt.export import to_btcpp_xml

        return to_btcpp_xml({name: tree}, domain)


class DotExporter(Exporter):
    """Graphviz dot, drawn by py_trees."""

    suffix = ".dot"

    def export(self, name: str, tree: Node, domain: Domain) -> str:
        from cabto.bt.export import to_dot

        return to_dot(tree, name)


class AsciiExporter(Exporter):
    """An indented text tree."""

    suffix = ".txt"

    def export(self, name: str, tree: Node, domain: Domain) -> str:
        from cabto.bt.export import to_ascii

        return to_ascii(tree) + "\n"


@hookimpl(trylast=True)
def _planners() -> list[Registration]:
    return [
        Registration("planner", "auto", AutoPlanner,
                     "the default: BT Expansion, or at scale a Fast Downward plan regressed into a sound BT "
                     "and grown by BT Expansion; unsolvable only with a proof", frozenset({"complete"})),
        Registration("planner", "bt-expansion", BTExpansionPlanner,
                     "BT Expansion: sound and complete; proves unsolvability", frozenset({"complete"})),
        Registration("planner", "fast-downward", _fast_downward,
                     "Fast Downward (unified-planning) plan compiled to a reactive BT"),
        Registration("planner", "pyperplan", _pyperplan,
                     "pyperplan (unified-planning) plan compiled to a reactive BT"),
    ]


@hookimpl(trylast=True)
def _exporters() -> list[Registration]:
    return [
        Registration("exporter", "xml", BTCPPExporter, "BehaviorTree.CPP v4 XML for BT.CPP and Groot2"),
        Registration("exporter", "dot", DotExporter, "Graphviz dot"),
        Registration("exporter", "ascii", AsciiExporter, "indented text"),
    ]


# pluggy finds hooks by attribute name; each built-in plugin is one namespace.
planners = SimpleNamespace(cabto_planners=_planners)
exporters = SimpleNamespace(cabto_exporters=_exporters)
