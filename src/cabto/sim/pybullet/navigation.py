"""The mobile platform: driving to the station (a table or fixture) where something is."""

from __future__ import annotations

import math
from typing import Iterator

from cabto.plugins.interfaces import PolicyFailure


def station_of(sim, name: str) -> str | None:
    """The station (a table or fixture) where ``name`` is: itself, or what it rests on or lies in."""
    seen = set()
    while name not in sim.spec.stands:
        if name in seen:
            return None
        seen.add(name)
        f = sim.facts()
        nxt = f.support.get(name) or f.inside.get(name)
        if nxt is None:
            return None
        name = nxt
    return name


def navigate(sim, arm, target: str) -> Iterator[int]:
    """On a mobile platform, drive to the stand pose in front of ``target``'s station."""
    if sim.spec.platform.value != "mobile":
        return
    station = station_of(sim, target)
    if station is None:
        raise PolicyFailure(f"cannot tell where {target} is to drive there")
    x, y, yaw = sim.spec.stands[station]
    if math.hypot(arm.base[0] - x, arm.base[1] - y) < 0.01 and abs(arm.yaw - yaw) < 0.01:
        return
    yield from arm.home()
    yield from arm.drive_to(x, y, yaw)
