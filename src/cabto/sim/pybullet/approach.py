"""Where the gripper goes: poses, approach directions clear of other objects, grasp and drop points."""

from __future__ import annotations

import math

import pybullet as p

from cabto.plugins.interfaces import PolicyFailure
from cabto.scene import Kind
from cabto.sim.pybullet.scene import yaw_of


def pose(sim, name):
    """(position, orientation) of ``name``'s body."""
    return p.getBasePositionAndOrientation(sim.body(name), physicsClientId=sim.world.cid)


def grasp_yaw(orn) -> float:
    """Align the fingers with the object's faces: its yaw, folded into [-pi/4, pi/4]."""
    y = yaw_of(orn)
    return (y + math.pi / 4) % (math.pi / 2) - math.pi / 4


def side_yaw(arm, xy, sim=None, exclude: tuple[str, ...] = (), reach: float = 0.16) -> float:
    """The direction to approach ``xy`` from the side: from the arm's base, or turned up to ±0.8 rad
    when other objects stand in that corridor (the hand and fingers need about 5 cm each side)."""
    base = math.atan2(xy[1] - arm.base[1], xy[0] - arm.base[0])
    if sim is None:
        return base
    others = [(p.getBasePositionAndOrientation(sim.body(o.name), physicsClientId=sim.world.cid)[0], o)
              for o in sim.movables() if o.name not in exclude]
    for dyaw in (0.0, 0.4, -0.4, 0.8, -0.8):
        yaw = base + dyaw
        ux, uy = math.cos(yaw), math.sin(yaw)
        clear = True
        if math.hypot(xy[0] - ux * reach - arm.base[0], xy[1] - uy * reach - arm.base[1]) < 0.35:
            continue  # the hand would have to start too close to the arm's own base
        for (ox, oy, _), o in others:
            rx, ry = ox - xy[0], oy - xy[1]
            along = -(rx * ux + ry * uy)  # distance behind the target, towards the arm
            across = abs(-rx * uy + ry * ux)
            # the hand is about 20 cm wide across its fingers, and reaches in from behind
            if -0.04 < along < reach + 0.04 and across < 0.11 + max(o.half[0], o.half[1]):
                clear = False
                break
        if clear:
            return yaw
    return base


def corridor_clear(sim, arm, xy, yaw: float, exclude: tuple[str, ...], reach: float = 0.16) -> bool:
    """Whether nothing stands where the side-grasping hand comes in along ``yaw`` to ``xy``."""
    if abs((yaw - math.atan2(xy[1] - arm.base[1], xy[0] - arm.base[0]) + math.pi) % (2 * math.pi) - math.pi) > 1.0:
        return False  # not from the arm's side
    ux, uy = math.cos(yaw), math.sin(yaw)
    for o in sim.movables():
        if o.name in exclude:
            continue
        (ox, oy, _), _ = p.getBasePositionAndOrientation(sim.body(o.name), physicsClientId=sim.world.cid)
        rx, ry = ox - xy[0], oy - xy[1]
        along = -(rx * ux + ry * uy)
        across = abs(-rx * uy + ry * ux)
        if -0.04 < along < reach + 0.04 and across < 0.11 + max(o.half[0], o.half[1]):
            return False
    return True


def sweeps_clear(arm, waypoints, bodies, margin: float = 0.005) -> bool:
    """Whether the arm, put at each of ``waypoints`` in turn, stays ``margin`` away from ``bodies``."""
    with arm.trial():
        for q in waypoints:
            arm.put(q)
            if any(p.getClosestPoints(arm.body, b, margin, physicsClientId=arm.cid) for b in bodies):
                return False
    return True


def grasp_height(sim, x: str, offset: float = 0.0) -> float:
    """Where a top-down grasp of ``x`` closes: its centre (a box near its top), ``offset`` higher, and
    never so low that the fingertips touch what it stands on (flat things)."""
    o = sim.spec.objects[x]
    (_, _, pz), _ = pose(sim, x)
    z = pz + offset + (o.half[2] - 0.02 if o.kind == Kind.BOX else 0.0)
    bottom = p.getAABB(sim.body(x), physicsClientId=sim.world.cid)[0][2]
    return max(z, bottom + 0.014)


def drop_point(sim, s: str) -> tuple[float, float, float]:
    """Where something put into the container ``s`` is let go: above the free slot farthest from what
    is already inside a chest, or above an open box's rim (x, y, the height its bottom clears)."""
    if s in sim.chests:
        used = [y for y, cc in sim.facts().inside.items() if cc == s]
        slots = sim.chest_slots(s)
        if len(used) >= len(slots):
            raise PolicyFailure(f"{s} is full")

        def clearance(xyz):
            return min((math.dist(xyz[:2], pose(sim, y)[0][:2]) for y in used), default=1.0)
        sx, sy, sz = max(slots, key=clearance)
        return sx, sy, sz + 0.01
    if sim.spec.objects[s].kind != Kind.BOX:
        raise PolicyFailure(f"{s} is not an open container")
    (cx, cy, _), _ = pose(sim, s)
    return cx, cy, p.getAABB(sim.body(s), physicsClientId=sim.world.cid)[1][2] + 0.01
