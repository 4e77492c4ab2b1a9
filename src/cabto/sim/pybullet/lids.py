"""Fixtures: opening and closing a lid, door or drawer by its handle, pressing a device's button."""

from __future__ import annotations

import math
from collections.abc import Iterator

import pybullet as p

from cabto.plugins.interfaces import PolicyFailure
from cabto.scene import Kind
from cabto.sim.pybullet import fixtures as FX
from cabto.sim.pybullet.navigation import navigate
from cabto.sim.pybullet.panda import down


def _chest_point(sim, name: str, local) -> tuple[float, float, float]:
    pos, orn = p.getBasePositionAndOrientation(sim.chests[name], physicsClientId=sim.world.cid)
    return p.multiplyTransforms(pos, orn, local, (0, 0, 0, 1))[0]


def _handle_at(sim, name: str, angle: float) -> tuple[float, float, float]:
    """The handle bar's centre when the lid stands at ``angle``."""
    hx, hy, hz = sim.spec.objects[name].half
    u, w = 2 * hx + FX.HANDLE_RISE, FX.LID_T / 2
    local = (-hx + u * math.cos(angle) - w * math.sin(angle), 0.0, 2 * hz + u * math.sin(angle) + w * math.cos(angle))
    return _chest_point(sim, name, local)


def _drawer_handle_at(sim, name: str, out: float) -> tuple[float, float, float]:
    """The handle bar's centre when the drawer is ``out`` metres out."""
    hx, _, hz = FX.DrawerGeometry(sim.spec.objects[name].half).handle
    return _chest_point(sim, name, (hx + out, 0.0, hz))


def _move_lid(sim, arm, c: str, goal: float, hp) -> Iterator[int]:
    if c not in sim.chests:
        raise PolicyFailure(f"{c} has no lid or door")
    if arm.held is not None:
        raise PolicyFailure(f"{arm.name} holds {sim.world.name_of(arm.held)}; a hand is needed for the lid")
    yield from navigate(sim, arm, c)
    start = sim.lid_angle(c)
    o = sim.spec.objects[c]
    # Grasp the lip handle from above, fingers closing across the bar; the bar then turns inside
    # the fingers (a point grasp) while the hand keeps pointing down, the arm's easiest pose. The
    # bar stands off the lid's edge, so the fingers stay clear of the lid as it turns.
    orient = down(o.yaw + math.pi / 2)

    drawer = o.kind == Kind.DRAWER
    at = (lambda q: _drawer_handle_at(sim, c, q)) if drawer else (lambda q: _handle_at(sim, c, q))

    def hand(q: float):
        return at(q), orient

    h = at(start)
    yield from arm.open_gripper()
    arm.finger_target = 0.022  # half open: the back finger must fit between the bar and the lid
    yield from arm.move_joints(_above(arm, h, orient, hp["approach"]), hp["speed"])
    yield from arm.move_line((h[0], h[1], h[2] + hp["grasp_offset"]), orient)
    arm.finger_target = 0.0
    for _ in range(30):
        yield from sim.world.run(4)
        if arm.touching(sim.chests[c], link=0) and arm.finger_width() > 0.015:
            break
    else:
        raise PolicyFailure(f"{arm.name}: the gripper closed without grasping the handle of {c}")
    try:
        arm.attach_point(sim.chests[c], 0)
        yield from _turn_lid(sim, arm, hand, start, goal, 0.02 if drawer else math.radians(8))
    finally:
        arm.release()
        arm.finger_target = 0.025  # open, but not so wide that the back finger touches the lid
    for _ in range(12):  # let the fingers leave the bar before lifting off it
        yield from sim.world.run(4)
        if arm.finger_width() > 0.045:
            break
    here = arm.ee_pose()[0]
    with arm.trial():  # as high as it reaches (the handle of a lid open wide is near the limit)
        arm.put(_above(arm, here, orient, hp["approach"]))
        top = arm.ee_pose()[0]
    yield from arm.move_line((here[0], here[1], top[2]), orient)
    yield from arm.home()


def _above(arm, point, orient, up: float) -> list[float]:
    """Joint angles with the hand ``up`` above ``point``, or less high where that is out of reach: a
    lid opened wide, and nudged wider by a put-in, lifts its handle to the edge of the arm's reach
    (measured: 2 cm beyond it, 10 cm above the handle of a door 62 cm from the base)."""
    for k in (1.0, 0.6):
        try:
            return arm.ik((point[0], point[1], point[2] + up * k), orient)
        except PolicyFailure:
            pass
    return arm.ik((point[0], point[1], point[2] + up * 0.3), orient)


def _turn_lid(sim, arm, hand, start: float, goal: float, step: float) -> Iterator[int]:
    """Move the grasped handle from joint position ``start`` to ``goal`` (a lid's angle or a
    drawer's travel), through IK waypoints ``step`` apart."""
    n = max(2, int(abs(goal - start) / step))
    path = []
    with arm.trial():
        for k in range(1, n + 1):
            q = arm.ik(*hand(start + (goal - start) * k / n))
            path.append(q)
            arm.put(q)
    yield from arm.move_path(path, 0.8)
    yield from sim.world.run(16)


def open_(sim, arm, c: str, hp) -> Iterator[int]:
    # as far as a reset opens it: a lid well past "open" (its friction holds it there), a drawer all
    # the way out (its joint's limit stops it)
    yield from _move_lid(sim, arm, c, sim.open_position(c), hp)


def close(sim, arm, c: str, hp) -> Iterator[int]:
    yield from _move_lid(sim, arm, c, 0.0, hp)


def press(sim, arm, d: str, hp) -> Iterator[int]:
    """Push the device's button down with the closed fingers and let it spring back."""
    if d not in sim.buttons:
        raise PolicyFailure(f"{d} has no button")
    if arm.held is not None:  # the closed fingers are the tip that pushes; a held thing is in the way
        raise PolicyFailure(f"{arm.name or 'the arm'} holds {sim.world.name_of(arm.held)}: pressing a button "
                            "needs an empty gripper")
    yield from navigate(sim, arm, d)
    body, joint = sim.buttons[d]
    top = p.getLinkState(body, joint, computeForwardKinematics=True, physicsClientId=sim.world.cid)[4]
    z_top = top[2] + FX.BUTTON_HALF[2]
    orient = down(sim.spec.objects[d].yaw + math.pi / 2)  # the hand's width along the fixture's side
    arm.finger_target = 0.0
    yield from arm.move_to((top[0], top[1], z_top + hp["approach"]), orient, hp["speed"])
    # the grasp target is ~1 cm above the fingertips: go down by the button's travel
    yield from arm.move_line((top[0], top[1], z_top + 0.01 - FX.BUTTON_TRAVEL), orient, speed=0.6)
    yield from sim.world.run(8)
    yield from arm.move_line((top[0], top[1], z_top + hp["approach"]), orient)
    arm.finger_target = 0.04
    yield from arm.home()
