"""Registers the PyBullet simulator and the scripted skills, as any plugin would.

The factories import PyBullet only when called, so listing plugins stays fast.
"""

from __future__ import annotations

from types import SimpleNamespace

from cabto.plugins.registry import Registration, hookimpl


def _simulator(**options):
    from cabto.sim.pybullet.sim import PyBulletSimulator

    return PyBulletSimulator(**options)


def _scripted(**options):
    from cabto.sim.pybullet.skills import ScriptedPolicyType

    return ScriptedPolicyType(**options)


@hookimpl(trylast=True)
def _simulators() -> list[Registration]:
    return [Registration("simulator", "pybullet", _simulator,
                         "PyBullet physics, Franka Panda scenes built from the task set (DIRECT mode)",
                         frozenset({"physics", "vision", "single-arm", "dual-arm"}))]


@hookimpl(trylast=True)
def _policy_types() -> list[Registration]:
    return [Registration("policy", "scripted", _scripted,
                         "scripted pick / place / stack / put-in skills with tunable hyperparameters",
                         frozenset({"physics"}))]


pybullet = SimpleNamespace(cabto_simulators=_simulators)
scripted = SimpleNamespace(cabto_policy_types=_policy_types)
