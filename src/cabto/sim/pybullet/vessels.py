"""Vessels: grasping one from the side, setting it down upright, pouring from it (closed loop)."""

from __future__ import annotations

import math
from collections.abc import Iterator

import pybullet as p

from cabto.plugins.interfaces import PolicyFailure
from cabto.scene import Kind
from cabto.sim.pybullet.approach import corridor_clear, pose, side_yaw, sweeps_clear
from cabto.sim.pybullet.navigation import navigate
from cabto.sim.pybullet.panda import line_paths, side


#: The lowest (m, above the vessel's bottom) a side grasp closes.
VESSEL_GRASP_MIN = 0.05


def pick_vessel(sim, arm, x: str, hp) -> Iterator[int]:
    """Grasp a vessel from the side at mid-height and lift it upright (no liquid spilled)."""
    body = sim.body(x)
    (px, py, pz), _ = pose(sim, x)
    # At mid-height, but not so low that the wrist (wider than the fingers) scrapes what the vessel
    # stands on: a short cup grasped at 3.6 cm dragged the forearm over the table and missed.
    bottom = p.getAABB(body, physicsClientId=sim.world.cid)[0][2]
    z = max(pz + hp["grasp_offset"], min(bottom + VESSEL_GRASP_MIN, pz + sim.spec.objects[x].half[2] * 0.6))
    first = side_yaw(arm, (px, py), sim, (x,))
    yield from arm.open_gripper()
    others = _obstacles(sim, x)
    plans, failure = [], None
    # The whole way in (to beside the vessel, then the last lines to it) must keep clear of the
    # neighbours; where it does not, the hand comes in from a little to either side (the corridor
    # test of side_yaw looks 20 cm back, but the wrist swept off a box 22 cm back and 16 cm aside,
    # measured on a crowded lab bench).
    for yaw in (first, first + 0.4, first - 0.4, first + 0.8, first - 0.8):
        try:
            plan = _vessel_approach(sim, arm, (px, py, z), yaw, hp, others)
        except PolicyFailure as e:
            failure = failure or e
            continue
        plans.append(plan)
        if plan[2]:
            break
    if not plans:
        raise failure
    yaw, way, _ = next((pl for pl in plans if pl[2]), plans[0])
    orient = side(yaw)
    back = (math.cos(yaw) * hp["approach"], math.sin(yaw) * hp["approach"])
    yield from arm.move_path(way, hp["speed"] if len(way) == 1 else 1.2)
    yield from arm.move_line((px - back[0], py - back[1], z), orient)
    yield from arm.move_line((px, py, z), orient)
    yield from arm.close_gripper(body)
    yield from arm.move_line((px, py, z + hp["lift"]), orient)


def _vessel_approach(sim, arm, at, yaw: float, hp, others) -> tuple[float, list, bool]:
    """(yaw, the joint path to the pose above and behind ``at``, whether the whole way in keeps
    clear of ``others``) for a side grasp along ``yaw``; PolicyFailure where it is out of reach."""
    px, py, z = at
    orient = side(yaw)
    back = (math.cos(yaw) * hp["approach"], math.sin(yaw) * hp["approach"])
    pre = (px - back[0], py - back[1], z + 0.12)
    # The joint-space swing to the pose beside the vessel can sweep the hand through a neighbour
    # standing close by (measured: a mug's pick knocked over the full jug beside it); then the hand
    # turns sideways and goes over to the pose high above along lines, and comes down.
    ways = [[arm.ik(pre, orient)]]
    if others and not sweeps_clear(arm, _swept(arm.joints(), ways[0]), others, margin=0.01):
        top = max(p.getAABB(b, physicsClientId=sim.world.cid)[1][2] for b in others)
        try:
            lines = line_paths(arm, [((pre[0], pre[1], max(pre[2], top + 0.12)), orient), (pre, orient)])
            ways.insert(0, lines[0] + lines[1])
        except PolicyFailure:
            pass
    way, clear = next(((w, True) for w in ways if sweeps_clear(arm, _swept(arm.joints(), w), others, margin=0.01)),
                      (ways[-1], False))
    if clear and others:
        with arm.trial(way[-1]):
            last = line_paths(arm, [((px - back[0], py - back[1], z), orient), ((px, py, z), orient)])
        clear = sweeps_clear(arm, _swept(way[-1], last[0] + last[1]), others, margin=0.005)
    return yaw, way, clear


def _obstacles(sim, x: str) -> list[int]:
    """What an arm carrying or reaching for the vessel ``x`` must not touch: the other movables and
    the fixtures (a lid, a button: a side grasp turned aside once opened a centrifuge's door)."""
    return [sim.body(m.name) for m in sim.movables() if m.name != x] + sorted(sim.chests.values()) + \
        sorted({b for b, _ in sim.buttons.values()} - set(sim.chests.values()))


def _swept(q0, path, step: float = 0.1) -> list[list[float]]:
    """The configurations a joint-space move from ``q0`` along ``path`` passes through, no joint
    turning more than ``step`` (rad) between two of them (what :func:`sweeps_clear` must see)."""
    out, prev = [], list(q0)
    for q in path:
        n = max(1, int(math.ceil(max(abs(a - b) for a, b in zip(prev, q)) / step)))
        out += [[a + (b - a) * k / n for a, b in zip(prev, q)] for k in range(1, n + 1)]
        prev = list(q)
    return out


def _backs_off_clear(arm, q, yaw: float, hp, others) -> bool:
    """Whether the hand, having let go at configuration ``q``, backs off along ``yaw`` and up (as
    :func:`drop_vessel` does) clear of ``others``: the way back is as low as the way in, and swept a
    box standing behind the vessel off a crowded bench (measured)."""
    with arm.trial(q):
        here = arm.ee_pose()[0]
        out = (here[0] - math.cos(yaw) * hp["approach"], here[1] - math.sin(yaw) * hp["approach"])
        try:
            back = line_paths(arm, [((out[0], out[1], here[2]), side(yaw)), ((out[0], out[1], here[2] + 0.1), side(yaw))])
        except PolicyFailure:
            return True  # nothing to judge by: as before
        return sweeps_clear(arm, back[0] + back[1], others)


def drop_vessel(sim, arm, x: str, spots, z_bottom: float, hp) -> Iterator[int]:
    """Set a held vessel down upright at the first of ``spots`` it can be carried to, let go,
    back off sideways."""
    if arm.held != sim.body(x):
        raise PolicyFailure(f"{arm.name} does not hold {x}")
    o = sim.spec.objects[x]
    # Carried upright along Cartesian lines: a joint-space move would tilt it on the way and spill.
    here = arm.ee_pose()[0]
    high = max(here[2], z_bottom + 2 * o.half[2] + hp["approach"])
    yield from arm.move_line((here[0], here[1], high), arm.ee_pose()[1])
    point = p.multiplyTransforms((0, 0, 0), arm.ee_pose()[1], (0, 0, 1), (0, 0, 0, 1))[0]
    current = math.atan2(point[1], point[0])
    # The wrist stays as it is when the way in is clear (turning it while carrying can run into a
    # joint limit); else the clearest direction; else any clear one whose path is continuous; and
    # if no direction works for a spot, the next spot. A way along which the arm itself (forearm,
    # hand, fingers) would sweep into something standing there is taken only if there is no other.
    gap = arm.ee_pose()[0][2] - p.getAABB(sim.body(x), physicsClientId=sim.world.cid)[0][2]  # grasp above bottom
    others = _obstacles(sim, x)
    failure: PolicyFailure | None = None
    chosen = fallback = None
    for xy in spots:
        best = side_yaw(arm, xy, sim, (x,))
        candidates = [current] if corridor_clear(sim, arm, xy, current, (x,)) else []
        candidates += [best] + [best + d for d in (0.4, -0.4, 0.8, -0.8)
                                if corridor_clear(sim, arm, xy, best + d, (x,))]
        for yaw in candidates:
            try:
                plan = line_paths(arm, [((xy[0], xy[1], high), side(yaw)),
                                        ((xy[0], xy[1], z_bottom + hp["clearance"] + gap), side(yaw))])
            except PolicyFailure as e:
                failure = e
                continue
            if sweeps_clear(arm, plan[0] + plan[1], others) and _backs_off_clear(arm, plan[1][-1], yaw, hp, others):
                chosen = (yaw, plan)
                break
            fallback = fallback or (yaw, plan)
        if chosen is not None:
            break
    chosen = chosen or fallback
    if chosen is None:
        raise failure or PolicyFailure(f"no way to set {x} down")
    yaw, (path, descent) = chosen
    orient = side(yaw)
    yield from arm.move_path(path, 1.2)
    yield from arm.move_path(descent, 1.2)
    yield from arm.open_gripper()
    for _ in range(10):  # the fingers must be clear of the vessel before the hand backs off
        if arm.finger_width() > 2 * min(o.half[0], o.half[1]) + 0.015:
            break
        yield from sim.world.run(4)
    here = arm.ee_pose()[0]
    yield from arm.move_line((here[0] - math.cos(yaw) * hp["approach"], here[1] - math.sin(yaw) * hp["approach"],
                              here[2]), orient)
    yield from arm.move_line((here[0] - math.cos(yaw) * hp["approach"], here[1] - math.sin(yaw) * hp["approach"],
                              here[2] + 0.1), orient)
    yield from arm.home()


#: How far (m) the tilted source's centre stands back from where its spout would be over the cup's
#: centre: the liquid leaves the spout moving and lands downstream of it.
POUR_SETBACK = 0.03
#: Particles short of the amount at which the tilting stops: the ones in the spout still come out
#: while it turns back.
POUR_LEAD = 3
#: Degrees the source turns back when the liquid starts to flow, or flows fast.
POUR_BACK_OFF = 4.0
#: Below this tilt (rad) nothing flows out of a half-full source: the turn back about the spout's
#: lip goes this far.
POUR_STOP = math.radians(85.0)


def pour(sim, arm, x: str, to: str, surface: str, hp) -> Iterator[int]:
    """Tilt the held vessel ``x`` over the cup ``to`` until ``to`` is half full (or ``x`` is empty)."""
    if arm.held != sim.body(x):
        raise PolicyFailure(f"{arm.name} does not hold {x}")
    src, dst = sim.spec.objects[x], sim.spec.objects[to]
    if src.kind != Kind.VESSEL or dst.kind != Kind.VESSEL:
        raise PolicyFailure(f"pouring needs two vessels ({x} into {to})")
    # The skill pours into ?to standing on ?s: a cup elsewhere (in a drawer, held, on another table)
    # is refused before anything moves, so what the skill does is what its intent says (a pour into
    # a tube in a cold-store drawer failed out of reach, and taught a model without On(?to, ?s))
    under = sim.facts().support.get(to)
    seen = set()
    while under is not None and under != surface and under not in seen:
        seen.add(under)
        o = sim.spec.objects.get(under)
        under = o.support if o is not None and o.kind in (Kind.PLACE, Kind.SURFACE) else None
    if under != surface:
        raise PolicyFailure(f"{to} does not stand on {surface}")
    yield from navigate(sim, arm, to)  # the mobile robot carries the source to the cup's station
    cap = sim.spec.capacity
    target = int(hp["amount"] * cap)
    (cx, cy, cz), _ = pose(sim, to)
    rim = p.getAABB(sim.body(to), physicsClientId=sim.world.cid)[1][2]
    here, here_orn = arm.ee_pose()
    (sx, sy, sz), _ = pose(sim, x)
    # where the source's centre sits in the hand (a wide vessel ends up deeper in the fingers than
    # the grasp point): the hand is placed so that the centre, not the grasp point, is where the
    # pour wants it (about the hand's pointing axis, along which the tilt turns, it stays put)
    inv_p, inv_o = p.invertTransform(here, here_orn)
    in_hand = p.multiplyTransforms(inv_p, inv_o, (sx, sy, sz), (0, 0, 0, 1))[0]
    tilt = math.radians(hp["tilt"])
    # the quick first tilt stops short of where the liquid reaches the lip: a short, full vessel (a
    # beaker) flows much earlier than a bottle, and flowing while turning fast flings it past the cup
    first = min(math.radians(60.0), tilt, _flow_angle(sim, x) - math.radians(8.0))
    # The source's centre stays put while it tilts towards the cup about the arm's pointing
    # direction: beside the cup, high enough that the tilted source clears the rim. The whole way
    # there is planned before moving (carried upright along Cartesian lines, then the first tilt);
    # where a joint limit breaks it, the source goes to another side of the cup.
    failure: PolicyFailure | None = None
    for turn in (0.0, 0.3, -0.3, 0.6, -0.6):
        yaw = side_yaw(arm, (cx, cy)) + turn
        normal = (-math.sin(yaw), math.cos(yaw))
        # The source stands on the side of the cup it is carried from (it is not carried over the
        # cup); it tilts towards the cup.
        sign = 1.0 if (sx - cx) * normal[0] + (sy - cy) * normal[1] <= 0 else -1.0
        reach_out = src.half[2] * math.sin(tilt) + POUR_SETBACK
        lowest = src.half[2] * abs(math.cos(tilt)) + src.half[0] * math.sin(tilt)
        centre = (cx - sign * normal[0] * reach_out, cy - sign * normal[1] * reach_out,
                  rim + hp["pour_height"] + lowest)
        off = p.multiplyTransforms((0, 0, 0), side(yaw), in_hand, (0, 0, 0, 1))[0]
        hold = (centre[0] - off[0], centre[1] - off[1], centre[2] - off[2])
        high = max(here[2], hold[2] + 0.08)
        try:
            paths = line_paths(arm, [((here[0], here[1], high), here_orn),
                                     ((hold[0], hold[1], high), side(yaw)), (hold, side(yaw))])
            # the first tilt turns the source about the hand in steps, each solved next to the last:
            # a single IK solution for the tilted pose may be another arm configuration, and the
            # joint-space move there swung a full can down through the cup beside it
            with arm.trial(paths[-1][-1]):
                tilt_in = _turn(arm, hold, yaw, sign, 0.0, first, strict=True)
            break
        except PolicyFailure as e:
            failure = failure or e
    else:
        raise failure
    for path in paths:
        yield from arm.move_path(path, 1.2)
    before = sim.fill_counts()
    # Closed loop, like a person watching the stream: tilt quickly to where a full vessel is about
    # to flow, then a few degrees at a time, holding the angle while liquid flows, until enough left.
    angle = first
    yield from arm.move_path(tilt_in, 1.5, settle=4)
    last, still, waited, flowed = before[x], 0, 0, False
    drain = target >= before[x] - 1  # the amount is all there is: pour until nothing is left
    while waited < 1600:
        yield from sim.world.run(8)
        waited += 8
        now = sim.fill_counts()[x]
        rate = last - now  # particles that left in this chunk: about as many are on their way
        if now == 0 or not drain and (before[x] - now + rate >= target - POUR_LEAD or now <= 1):
            break
        if now < last:
            if not drain and (last == before[x] or rate >= 2) and angle > first:
                # The liquid has just started to flow (or flows fast): what is at the lip follows
                # in a rush (a tall full jug emptied 7 more into a mug after the first 3), so back
                # off a little and let it come out slowly
                angle = max(first, angle - math.radians(POUR_BACK_OFF))
                yield from arm.move_joints(arm.ik(hold, side(yaw, -sign * angle), near=True), 1.5, settle=0)
            last, still = now, 0
            flowed = True
            continue
        still += 8
        if still >= 32 and angle < tilt:
            angle = min(tilt, angle + math.radians(2.5 if flowed else 5.0))
            yield from arm.move_joints(arm.ik(hold, side(yaw, -sign * angle), near=True), 1.0, settle=0)
            still = 0
    # Turn back about the spout's lip first: it stays where it is, so what is in the spout drops
    # into the cup instead of being flung past it (turning about the centre swung it away at
    # speed). Then upright at the centre.
    if angle > POUR_STOP:
        turn = _lip_turn(sim, arm, x, yaw, sign, angle, POUR_STOP)
        if turn:
            yield from arm.move_path(turn, 2.0, settle=0)
        angle = POUR_STOP
    back = _upright(arm, hold, yaw, sign, angle)
    if back:
        yield from arm.move_path(back, 2.5, settle=0)
    else:
        yield from arm.move_joints(arm.ik(hold, side(yaw, 0.0)), 2.0, settle=0)
    yield from sim.world.run(40)  # let the last drops land


#: The most a joint may turn (rad) between two waypoints of a turn of 4 degrees: more is a flip.
MAX_STEP_JOINT = 0.6


def _upright(arm, hold, yaw: float, sign: float, angle: float) -> list[list[float]]:
    """Joint waypoints that turn the held vessel from ``angle`` back to upright about the hand (as
    far as they go without a flip: a single IK solution for the end pose may lie across a joint limit)."""
    return _turn(arm, hold, yaw, sign, angle, 0.0)


def _turn(arm, hold, yaw: float, sign: float, start: float, end: float, strict: bool = False) -> list[list[float]]:
    """Joint waypoints that turn the held vessel about the hand from tilt ``start`` to ``end`` (rad),
    every 6 degrees, each solved near the last; they stop before a flip, or raise (``strict``)."""
    n = max(2, int(math.ceil(abs(end - start) / math.radians(6.0))))
    path: list[list[float]] = []
    with arm.trial():
        prev = arm.joints()
        for k in range(1, n + 1):
            q = arm.ik(hold, side(yaw, -sign * (start + (end - start) * k / n)), near=True)
            if max(abs(a - b) for a, b in zip(q, prev)) > 2 * MAX_STEP_JOINT:
                if strict:
                    raise PolicyFailure(f"{arm.name}: the tilt meets a joint limit (no continuous turn)")
                break
            path.append(q)
            arm.put(q)
            prev = q
    return path


def _flow_angle(sim, x: str) -> float:
    """About the tilt (rad) at which the liquid in the upright vessel ``x`` reaches its lip: the
    surface rises by the inner half-width times the tangent of the tilt at the lip's side."""
    from cabto.sim.pybullet.scene import PARTICLE_RADIUS, VESSEL_WALL

    o = sim.spec.objects[x]
    cid = sim.world.cid
    pos, orn = p.getBasePositionAndOrientation(sim.body(x), physicsClientId=cid)
    inv_p, inv_o = p.invertTransform(pos, orn)
    tops = [p.multiplyTransforms(inv_p, inv_o, p.getBasePositionAndOrientation(b, physicsClientId=cid)[0],
                                 (0, 0, 0, 1))[0][2] for b in sim._particles_inside().get(x, [])]
    if not tops:
        return math.radians(90.0)
    free = o.half[2] - (max(tops) + PARTICLE_RADIUS)
    return max(math.radians(18.0), math.atan2(max(free, 0.0), min(o.half[0], o.half[1]) - VESSEL_WALL))


def _lip_turn(sim, arm, x: str, yaw: float, sign: float, start: float, goal: float,
              step: float = math.radians(4.0)) -> list[list[float]]:
    """Joint waypoints that turn the held ``x`` from tilt ``start`` to ``goal`` about the lowest
    edge of its mouth (the lip the liquid leaves over)."""
    hx, hy, hz = sim.spec.objects[x].half
    cid = sim.world.cid
    hpos, horn = arm.ee_pose()
    spos, sorn = p.getBasePositionAndOrientation(sim.body(x), physicsClientId=cid)
    edges = [(hx, 0, hz), (-hx, 0, hz), (0, hy, hz), (0, -hy, hz)]  # the mouth's edges (midpoints)
    lip = min((p.multiplyTransforms(spos, sorn, e, (0, 0, 0, 1))[0] for e in edges), key=lambda w: w[2])
    inv_pos, inv_orn = p.invertTransform(hpos, horn)
    lip_in_hand = p.multiplyTransforms(inv_pos, inv_orn, lip, (0, 0, 0, 1))[0]
    n = max(1, int(math.ceil(abs(goal - start) / step)))
    path: list[list[float]] = []
    with arm.trial():
        prev = arm.joints()
        for k in range(1, n + 1):
            orn = side(yaw, -sign * (start + (goal - start) * k / n))
            off = p.multiplyTransforms((0, 0, 0), orn, lip_in_hand, (0, 0, 0, 1))[0]
            q = arm.ik((lip[0] - off[0], lip[1] - off[1], lip[2] - off[2]), orn, near=True)
            if max(abs(a - b) for a, b in zip(q, prev)) > MAX_STEP_JOINT:
                break  # the IK flipped a joint (a wrist at its limit): moving there swings the vessel round
            path.append(q)
            arm.put(q)
            prev = q
    return path
