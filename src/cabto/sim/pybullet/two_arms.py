"""Two-arm programs: handing an object over, lifting and setting down a big box together."""

from __future__ import annotations

import math
from collections.abc import Iterator

import pybullet as p

from cabto.plugins.interfaces import PolicyFailure
from cabto.scene import Kind
from cabto.sim.pybullet.approach import pose
from cabto.sim.pybullet.grasping import require_graspable
from cabto.sim.pybullet.panda import down, line_path, move_together


def handover(sim, arms, x: str, hp) -> Iterator[int]:
    """The giver presents ``x`` sideways between the arms; the receiver grasps it from the other side."""
    giver, receiver = arms
    if giver.held != sim.body(x):
        raise PolicyFailure(f"{giver.name} does not hold {x}")
    if receiver.held is not None:
        raise PolicyFailure(f"{receiver.name} already holds {sim.world.name_of(receiver.held)}")
    require_graspable(sim, receiver, x)
    side = 1.0 if giver.base[1] > receiver.base[1] else -1.0  # +1: the giver is on the left (+y)
    mid = ((giver.base[0] + receiver.base[0]) / 2 + 0.5, (giver.base[1] + receiver.base[1]) / 2, sim.spec.table_z + 0.3)
    # Giver: gripper pointing at the receiver, fingers closing vertically (on what was the top and bottom).
    give = p.getQuaternionFromEuler((side * math.pi / 2, 0.0, 0.0))
    # Receiver: pointing back at the giver, rotated about its approach axis so its fingers close horizontally.
    take = p.multiplyTransforms((0, 0, 0), p.getQuaternionFromEuler((-side * math.pi / 2, 0.0, 0.0)),
                                (0, 0, 0), p.getQuaternionFromEuler((0.0, 0.0, math.pi / 2)))[1]
    yield from giver.move_to(mid, give, hp["speed"])
    (cx, cy, cz), _ = pose(sim, x)
    o = sim.spec.objects[x]
    standoff = max(o.half) + hp["approach"]
    yield from receiver.open_gripper()
    yield from receiver.move_to((cx, cy - side * standoff, cz), take, hp["speed"])
    yield from receiver.move_line((cx, cy + side * hp["grasp_offset"], cz), take)
    yield from receiver.close_gripper(sim.body(x))
    yield from giver.open_gripper()
    yield from giver.move_line((mid[0], mid[1] + side * standoff, mid[2]), give)
    yield from giver.home()
    yield from receiver.move_line((cx, cy - side * standoff, cz), take)
    yield from receiver.home()


def lift_together(sim, arms, x: str, s: str, hp) -> Iterator[int]:
    """Both arms grasp the side walls facing them and lift the object in lockstep."""
    left, right = arms
    body = sim.body(x)
    for arm in arms:
        if arm.held is not None:
            raise PolicyFailure(f"{arm.name} already holds {sim.world.name_of(arm.held)}")
    grasps = sim.wall_grasps(x)
    orient = down(0.0)
    for arm in arms:
        arm.release()
        arm.finger_target = 0.04
    yield from sim.world.run(16)
    above = {a.name: (g[0], g[1], g[2] + hp["approach"]) for a in arms for g in [grasps[a.name]]}
    yield from move_together([(a, [a.ik(above[a.name], orient)]) for a in arms], hp["speed"])
    yield from move_together([(a, line_path(a, (grasps[a.name][0], grasps[a.name][1],
                                                grasps[a.name][2] + hp["grasp_offset"]), orient)) for a in arms])
    for arm in arms:
        arm.finger_target = 0.0
    for _ in range(30):
        yield from sim.world.run(4)
        if all(arm.touching(body) for arm in arms):
            break
    else:
        raise PolicyFailure(f"the grippers closed without both grasping {x}")
    yield from sim.world.run(8)
    for arm in arms:
        arm.attach(body)
    yield from move_together([(a, line_path(a, tuple(c + (0, 0, hp["lift"])[i] for i, c in
                                                     enumerate(a.ee_pose()[0])), orient)) for a in arms])


def place_together(sim, arms, x: str, s: str, hp) -> Iterator[int]:
    """Both arms carry the object over ``s``, lower it in lockstep, let go and go home."""
    body = sim.body(x)
    for arm in arms:
        if arm.held != body:
            raise PolicyFailure(f"{arm.name} does not hold {x}")
    t = sim.spec.objects[s]
    if t.kind != Kind.SURFACE:
        raise PolicyFailure(f"{s} is not a surface")
    o = sim.spec.objects[x]
    xy = t.xy if o.half[0] >= t.half[0] or o.half[1] >= t.half[1] else sim.free_spot(s, o)
    if xy is None:
        raise PolicyFailure(f"there is no room on {s} for {x}")
    (bx, by, bz), _ = pose(sim, x)
    bottom = p.getAABB(body, physicsClientId=sim.world.cid)[0][2]
    dz = sim.top(s) + hp["clearance"] - bottom
    orient = down(0.0)
    lift = hp["approach"]
    goals = {}
    for a in arms:
        e = a.ee_pose()[0]
        goals[a.name] = (e[0] + xy[0] - bx, e[1] + xy[1] - by, e[2] + dz)
    yield from move_together([(a, line_path(a, (goals[a.name][0], goals[a.name][1], max(goals[a.name][2] + lift,
                                                a.ee_pose()[0][2])), orient)) for a in arms], hp["speed"] / 2)
    yield from move_together([(a, line_path(a, goals[a.name], orient)) for a in arms])
    for arm in arms:
        arm.release()
        arm.finger_target = 0.04
    yield from sim.world.run(16)
    yield from move_together([(a, line_path(a, tuple(c + (0, 0, lift)[i] for i, c in enumerate(a.ee_pose()[0])),
                                            orient)) for a in arms])
    for arm in arms:
        yield from arm.home()
