"""Single-arm pick and place: picking, placing on a surface or place, stacking, putting into a container.

A program does what its motion does and nothing more: ``pick`` closes the gripper on its object
wherever that object is, ``place`` lets go above its target. Whether the world then matches an
action model is for the consistency check to observe.
"""

from __future__ import annotations

import math
from collections.abc import Iterator

import pybullet as p

from cabto.plugins.interfaces import PolicyFailure
from cabto.scene import Kind
from cabto.sim.pybullet.approach import drop_point, grasp_height, grasp_yaw, pose
from cabto.sim.pybullet.navigation import navigate
from cabto.sim.pybullet.panda import down
from cabto.sim.pybullet.vessels import drop_vessel, pick_vessel


def require_graspable(sim, arm, x: str) -> None:
    """The task set's own word on what an arm can grasp (a static ``CanGrasp``-like predicate), which
    the state sampler honours too: an arm does not take hold of what the task set says it cannot."""
    if arm.name in sim.kinds and not sim.semantics.graspable(arm.name, x):
        raise PolicyFailure(f"the task set says {arm.name} cannot grasp {x}")


def pick(sim, arm, x: str, s: str, hp) -> Iterator[int]:
    if arm.held is not None:
        raise PolicyFailure(f"{arm.name} already holds {sim.world.name_of(arm.held)}")
    require_graspable(sim, arm, x)
    yield from navigate(sim, arm, s)
    body = sim.body(x)
    (px, py, pz), orn = pose(sim, x)
    o = sim.spec.objects[x]
    if o.kind == Kind.VESSEL:
        yield from pick_vessel(sim, arm, x, hp)
        return
    yaw = grasp_yaw(orn)
    if sim.spec.objects.get(s) is not None and sim.spec.objects[s].kind == Kind.DRAWER:
        # In a drawer, of the two grasps along the object's faces the one whose fingers open along
        # the drawer's axis (``down(a)`` opens them along ``a + pi/2``): turned the other way the
        # hand came down on the carcass's front edge (measured on the mobile base)
        def off(a: float) -> float:
            return abs((a - sim.spec.objects[s].yaw) % math.pi - math.pi / 2)
        yaw = min((yaw, yaw + math.pi / 2), key=off)
    grasp_z = grasp_height(sim, x, hp["grasp_offset"])
    yaw = _clear_grasp(sim, x, (px, py), grasp_z, yaw)
    orient = down(yaw)
    yield from arm.open_gripper()
    yield from arm.move_to((px, py, grasp_z + hp["approach"]), orient, hp["speed"])
    yield from arm.move_line((px, py, grasp_z), orient)
    yield from arm.close_gripper(body)
    yield from arm.move_line((px, py, grasp_z + hp["lift"]), orient)
    yield from arm.home()


#: How far (m) from the grasp point an open finger reaches (the Panda opens 8 cm; a finger is 1 cm thick).
FINGER_REACH = 0.05


def _clear_grasp(sim, x: str, xy, z: float, yaw: float) -> float:
    """Of the two top-down grasps along ``x``'s faces, ``yaw`` unless its open fingers come down on a
    neighbour and the other one's do not (a pick on a crowded table pushed the next box over):
    ``down(a)`` opens the fingers along ``a + pi/2``."""
    def clearance(a: float) -> float:
        d = (math.cos(a + math.pi / 2), math.sin(a + math.pi / 2))
        tips = [(xy[0] + s * FINGER_REACH * d[0], xy[1] + s * FINGER_REACH * d[1]) for s in (1, -1)]
        gap = float("inf")
        for m in sim.movables():
            if m.name == x:
                continue
            lo, hi = p.getAABB(sim.body(m.name), physicsClientId=sim.world.cid)
            if hi[2] < z - 0.005:  # below the fingertips (what x stands on)
                continue
            for tx, ty in tips:
                gap = min(gap, math.hypot(max(lo[0] - tx, 0.0, tx - hi[0]), max(lo[1] - ty, 0.0, ty - hi[1])))
        return gap
    here = clearance(yaw)
    if here >= 0.01:
        return yaw
    other = yaw + math.pi / 2
    return other if clearance(other) > here else yaw


def _drop(sim, arm, x: str, xy, z_bottom: float, hp, above: float | None = None, yaw: float = 0.0) -> Iterator[int]:
    """Lower the held ``x`` until its bottom is ``clearance`` above ``z_bottom`` at ``xy``, let go;
    with ``above``, it comes there with its bottom 3 cm above that height (a chest's rim and button),
    the hand turned by ``yaw``."""
    if arm.held != sim.body(x):
        raise PolicyFailure(f"{arm.name} does not hold {x}")
    orient = down(yaw)
    o = sim.spec.objects[x]
    # How far the grasp target is above the object's bottom in this grasp.
    gap = arm.ee_pose()[0][2] - p.getAABB(sim.body(x), physicsClientId=sim.world.cid)[0][2]
    high = z_bottom + 2 * max(o.half) + hp["approach"]
    if above is None:
        yield from arm.move_to((xy[0], xy[1], high), orient, hp["speed"])
    else:
        # Up, then across at that height, where straight lines reach: a joint-space swing from where
        # the hand is dips on the way (a vial pressed an appliance's button beside the opening,
        # measured). Where they do not (a drawer behind the arm), a swing to well above the opening.
        high = max(high, above + 0.03 + gap)
        try:
            here = arm.ee_pose()[0]
            if here[2] < high:
                yield from arm.move_line((here[0], here[1], high), orient)
            yield from arm.move_line((xy[0], xy[1], high), orient)
        except PolicyFailure:
            yield from arm.move_to((xy[0], xy[1], high + 0.1), orient, hp["speed"])
    gap = arm.ee_pose()[0][2] - p.getAABB(sim.body(x), physicsClientId=sim.world.cid)[0][2]
    z = z_bottom + hp["clearance"] + gap
    yield from arm.move_line((xy[0], xy[1], z), orient)
    yield from arm.open_gripper()
    yield from arm.move_line((xy[0], xy[1], z + hp["approach"]), orient)
    yield from arm.home()


def place(sim, arm, x: str, s: str, hp) -> Iterator[int]:
    t = sim.spec.objects[s]
    o = sim.spec.objects[x]
    if arm.held == sim.body(x):
        yield from navigate(sim, arm, s)
    if t.kind == Kind.PLACE:
        xy = t.xy
    elif t.kind == Kind.SURFACE:
        xy = sim.free_spot(s, o, arm=arm)  # within this arm's reach (a shared table: not the far side)
        if xy is None:
            raise PolicyFailure(f"there is no free spot on {s}")
    else:
        raise PolicyFailure(f"{s} is not a surface or a place")
    if o.kind == Kind.VESSEL:
        spots = [xy]
        if t.kind == Kind.SURFACE:  # a few other free spots, in case the carry path to one is blocked
            for _ in range(12):
                other = sim.free_spot(s, o, arm=arm)
                if other is not None and all(math.dist(other, q) > 0.03 for q in spots):
                    spots.append(other)
        yield from drop_vessel(sim, arm, x, spots, sim.top(s), hp)
        return
    yield from _drop(sim, arm, x, xy, sim.top(s), hp)


def place_beside(sim, arm, x: str, y: str, s: str, hp) -> Iterator[int]:
    """Put the held ``x`` down on ``s``, beside ``y`` standing there."""
    if sim.spec.objects[s].kind != Kind.SURFACE:
        raise PolicyFailure(f"{s} is not a table")
    if sim.facts().support.get(y) != s:
        raise PolicyFailure(f"{y} does not stand on {s}: there is nothing to put {x} beside there")
    if arm.held == sim.body(x):
        yield from navigate(sim, arm, s)
    xy = sim.beside_spot(s, sim.spec.objects[x], y, arm=arm)
    if xy is None:
        raise PolicyFailure(f"there is no free spot beside {y} on {s}")
    yield from _drop(sim, arm, x, xy, sim.top(s), hp)


def stack(sim, arm, x: str, s: str, hp) -> Iterator[int]:
    if sim.spec.objects[s].kind not in (Kind.ITEM, Kind.BOX):
        raise PolicyFailure(f"{s} is not something to stack on")
    (sx, sy, _), _ = pose(sim, s)
    top = p.getAABB(sim.body(s), physicsClientId=sim.world.cid)[1][2]
    yield from _drop(sim, arm, x, (sx, sy), top, hp)


def put_in(sim, arm, x: str, s: str, hp) -> Iterator[int]:
    if arm.held == sim.body(x):
        yield from navigate(sim, arm, s)
    dx, dy, dz = drop_point(sim, s)
    # Into a chest the held thing comes from above its rim and button: carried in at the rim's
    # height, a vial pressed an appliance's button on the way (a running centrifuge switched off at
    # every put-in, measured)
    above, yaw = None, 0.0
    if s in sim.chests:
        cid = sim.world.cid
        above = p.getAABB(sim.chests[s], -1, physicsClientId=cid)[1][2]
        if s in sim.buttons:
            b, j = sim.buttons[s]
            above = max(above, p.getAABB(b, j, physicsClientId=cid)[1][2])
        if sim.spec.objects[s].kind != Kind.DRAWER:
            # the hand's width along the chest's depth, not across it towards the open lid (turned
            # across, it nudged the lid 7 degrees further open at every put-in, and a lid open that
            # wide is out of reach to close)
            yaw = sim.spec.objects[s].yaw
    yield from _drop(sim, arm, x, (dx, dy), dz, hp, above, yaw)
