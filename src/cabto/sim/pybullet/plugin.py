"""Registers the PyBullet simulator, as any plugin would.

The factories import PyBullet only when called, so listing plugins stays fast.
"""

from __future__ import annotations

from types import SimpleNamespace

from cabto.plugins.registry import Registration, hookimpl


def _simulator(**options):
    from cabto.sim.pybullet.sim import PyBulletSimulator

    return PyBulletSimulator(**options)


@hookimpl(trylast=True)
def _simulators() -> list[Registration]:
    return [Registration("simulator", "pybullet", _simulator,
                         "PyBullet physics, Franka Panda scenes built from the task set (DIRECT mode)",
                         frozenset({"physics", "vision", "single-arm", "dual-arm"}))]


pybullet = SimpleNamespace(cabto_simulators=_simulators)
