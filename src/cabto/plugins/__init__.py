"""cabto's plugin system (pluggy project and entry-point group ``cabto``).

Third parties add LM backends, policy types, simulators, planners and BT
exporters without touching cabto; the built-ins register through the same
hooks. See ``docs/plugins.md`` for a tutorial, :mod:`cabto.plugins.hookspecs`
for the hooks and :mod:`cabto.plugins.interfaces` for what a plugin implements.
"""

from cabto.plugins.interfaces import (
    Exporter,
    HyperParameter,
    LMBackend,
    Planner,
    PlanOutcome,
    PolicyFailure,
    PolicyRequest,
    PolicyType,
    Probe,
    ProposalRequest,
    RefinementRequest,
    Simulator,
    Skill,
    Transition,
    UnrealizableState,
    Usage,
)
from cabto.plugins.registry import (
    PluginError,
    PluginRegistry,
    Registration,
    get_registry,
    hookimpl,
)

__all__ = [
    "Exporter", "HyperParameter", "LMBackend", "Planner", "PlanOutcome", "PluginError",
    "PluginRegistry", "PolicyFailure", "PolicyRequest", "PolicyType", "Probe", "ProposalRequest",
    "RefinementRequest", "Registration", "Simulator", "Skill", "Transition", "UnrealizableState", "Usage",
    "get_registry", "hookimpl",
]
