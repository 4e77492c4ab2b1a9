"""The mobile platform: driving to the station (a table or fixture) where something is."""

from __future__ import annotations

import math
from collections.abc import Iterator

from cabto.plugins.interfaces import PolicyFailure
from cabto.scene import Kind
from cabto.sim.pybullet.panda import line_path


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
    if arm.held is not None and _holds_vessel(sim, arm):
        yield from _carry_pose(arm)
    else:
        yield from arm.home()
    yield from arm.drive_to(x, y, yaw)


#: Where a held vessel is carried while the base drives: this far (m) out from the base, at
#: least this high above it, hand orientation unchanged.
CARRY_REACH = 0.42
CARRY_HEIGHT = 0.35


def _holds_vessel(sim, arm) -> bool:
    return any(o.kind == Kind.VESSEL and sim.body(o.name) == arm.held for o in sim.spec.objects.values())


def _carry_pose(arm) -> Iterator[int]:
    """Bring a held vessel in towards the base (and up, as far as the wrist allows) along one
    Cartesian line, upright: the joint-space move home tilts it on the way and spills what it
    holds (measured: a full jug arrived empty). A side grasp far out often leaves the wrist near
    a limit that allows no lift at all; then it only comes in."""
    pos, orn = arm.ee_pose()
    dx, dy = pos[0] - arm.base[0], pos[1] - arm.base[1]
    r = math.hypot(dx, dy)
    f = min(1.0, CARRY_REACH / r) if r > 1e-6 else 1.0
    inward = (arm.base[0] + dx * f, arm.base[1] + dy * f)
    high = max(pos[2], arm.base[2] + CARRY_HEIGHT)
    for xy, z in ((inward, high), (inward, pos[2] + 0.05), (inward, pos[2]), (pos[:2], pos[2] + 0.05)):
        target = (xy[0], xy[1], z)
        if math.dist(target, pos) < 0.005:
            return
        try:
            path = line_path(arm, target, orn)
        except PolicyFailure:
            continue
        yield from arm.move_path(path, 1.2)
        return
