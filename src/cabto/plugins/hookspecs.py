"""The hooks a cabto plugin implements (pluggy project ``cabto``).

Every hook takes no arguments and returns a list of
:class:`cabto.plugins.registry.Registration` — what the plugin adds of one
kind. None of them is ``firstresult``: every plugin's registrations are
collected. They are called once, the first time a command needs the plugin
registry, never at import time of ``cabto``.

Order and precedence: pluggy calls third-party implementations before the
built-in ones (the built-ins are marked ``trylast``). When two plugins
register the same name for the same kind, the first one called wins, so an
installed plugin that registers, say, a simulator named ``pybullet`` takes
the built-in's place; the built-in is then listed as *shadowed* by
``cabto plugins``.

A plugin module needs only ``from cabto.plugins import hookimpl`` and one
function per hook it implements::

    @hookimpl
    def cabto_simulators():
        return [Registration(kind="simulator", name="mysim", factory=MySim,
                             description="My simulator")]
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import pluggy

if TYPE_CHECKING:  # pragma: no cover - typing only (registry imports this module)
    from cabto.plugins.registry import Registration

hookspec = pluggy.HookspecMarker("cabto")


@hookspec
def cabto_lm_backends() -> list[Registration]:  # type: ignore[empty-body]  # a spec: pluggy reads it, never calls it
    """Language-model backends (kind ``lm``): propose, sample and refine models.

    Called when the registry is first built. Returns registrations whose
    factory, called with the backend's options as keyword arguments, returns a
    :class:`cabto.plugins.interfaces.LMBackend`. All results are collected;
    for a name registered twice the first plugin called wins.
    """


@hookspec
def cabto_policy_types() -> list[Registration]:  # type: ignore[empty-body]  # a spec: pluggy reads it, never calls it
    """Control-policy types (kind ``policy``): scripted skills, generated code, VLA models.

    Called when the registry is first built. Returns registrations whose
    factory, called with the policy type's options as keyword arguments,
    returns a :class:`cabto.plugins.interfaces.PolicyType`. All results are
    collected; for a name registered twice the first plugin called wins.
    """


@hookspec
def cabto_simulators() -> list[Registration]:  # type: ignore[empty-body]  # a spec: pluggy reads it, never calls it
    """Simulators (kind ``simulator``) in which consistency is checked.

    Called when the registry is first built. Returns registrations whose
    factory, called with the simulator's options as keyword arguments, returns
    an unloaded :class:`cabto.plugins.interfaces.Simulator`. All results are
    collected; for a name registered twice the first plugin called wins.
    """


@hookspec
def cabto_planners() -> list[Registration]:  # type: ignore[empty-body]  # a spec: pluggy reads it, never calls it
    """BT planners (kind ``planner``), selected by ``cabto plan --planner NAME``.

    Called when the registry is first built. Returns registrations whose
    factory, called with no arguments, returns a
    :class:`cabto.plugins.interfaces.Planner`. All results are collected; for
    a name registered twice the first plugin called wins.
    """


@hookspec
def cabto_exporters() -> list[Registration]:  # type: ignore[empty-body]  # a spec: pluggy reads it, never calls it
    """BT exporters (kind ``exporter``), selected by ``cabto plan --export NAME,...``.

    Called when the registry is first built. Returns registrations whose
    factory, called with no arguments, returns a
    :class:`cabto.plugins.interfaces.Exporter`. All results are collected; for
    a name registered twice the first plugin called wins.
    """
