"""Scripted skills: the rule-based policy type for the PyBullet simulator.

Each skill is a parameterised motion program with a one-line intent (the
catalogue a model proposer reads) and hyperparameters a policy sampler may
search. The catalogue is built per task set from its predicates' argument
types, so a skill's parameters are typed in the task set's own types; on a
dual-arm platform every skill names the arm first.

A skill does what its motion does and nothing more: ``pick`` closes the
gripper on its object wherever that object is, ``place`` lets go above its
target. Whether the world then matches an action model is for the
consistency check to observe.
"""

from __future__ import annotations

import math
import random
from typing import Iterator

import pybullet as p

from cabto.core.system import PolicyRef
from cabto.core.types import Parameter
from cabto.plugins.interfaces import HyperParameter, PolicyFailure, PolicyType, Skill
from cabto.sim.pybullet.robot import down, line_path, line_paths, move_together, side
from cabto.sim.pybullet.scene import Kind, build_spec, classify, too_big_for_one_gripper
from cabto.sim.pybullet.semantics import Semantics

HYPER = {
    "approach": HyperParameter("approach", 0.10, 0.06, 0.18, "height above the grasp or drop pose (m)"),
    "grasp_offset": HyperParameter("grasp_offset", 0.0, -0.012, 0.012, "grasp height relative to the object's centre (m)"),
    "lift": HyperParameter("lift", 0.14, 0.08, 0.22, "height to lift after grasping (m)"),
    "speed": HyperParameter("speed", 2.5, 1.0, 3.0, "joint speed (rad/s)"),
    "clearance": HyperParameter("clearance", 0.006, 0.0, 0.02, "gap left under an object before letting go (m)"),
}
POUR_HYPER = {
    "tilt": HyperParameter("tilt", 115.0, 80.0, 150.0, "tilt angle when pouring (degrees)"),
    "pour_height": HyperParameter("pour_height", 0.025, 0.0, 0.06, "gap between the tilted source and the rim (m)"),
    "amount": HyperParameter("amount", 0.5, 0.25, 1.0, "fraction of a full vessel to pour"),
}

INTENTS = {
    "pick": "pick up {x} from {s} with the gripper",
    "place": "put the held {x} down on {s}",
    "stack": "put the held {x} on top of {s}",
    "put_in": "drop the held {x} into the open container {s}",
}


def _lca(ts, names: list[str]) -> str | None:
    """The most specific type every object of ``names`` has."""
    if not names:
        return None
    common = None
    for n in names:
        anc = ts.types.ancestors(next(o.type for o in ts.objects if o.name == n))
        common = list(anc) if common is None else [t for t in common if t in anc]
    return common[0] if common else None


def catalogue(ts) -> list[Skill]:
    """The scripted skills that make sense for ``ts`` (typed with its own types)."""
    kinds = {n: k.value for n, k in classify(ts).items()}
    sem = Semantics(ts, kinds)
    arms = sorted(n for n, k in kinds.items() if k == "arm")
    movables = sorted(n for n, k in kinds.items() if k in ("item", "box", "vessel"))
    graspable = [x for x in movables if any(
        sem._fits(sem.preds[n], (x,) if sem.preds[n].arity == 1 else (a, x))
        for n, r in sem.roles.items() if r == "holding" for a in (arms or [""]))] or movables

    def supports(pred_role: str, allowed: set[str]) -> list[str]:
        out = set()
        for n, r in sem.roles.items():
            if r != pred_role:
                continue
            for x in graspable:
                for s, k in kinds.items():
                    if k in allowed and s != x and sem._fits(sem.preds[n], (x, s)):
                        out.add(s)
        return sorted(out)

    arm_param = (Parameter("r", _lca(ts, arms)),) if len(arms) > 1 or (arms and ts.platform.value == "dual-arm") else ()
    x_type = _lca(ts, graspable)
    out: list[Skill] = []
    hyper = tuple(HYPER.values())
    on_any = supports("on", {"surface", "place", "item", "box"})
    place_targets = supports("on", {"surface", "place"})
    stack_targets = supports("on", {"item"})
    box_targets = supports("in", {"box", "door", "appliance"})
    if x_type is None:
        return out
    x = Parameter("x", x_type)

    def skill(name: str, targets: list[str]) -> None:
        t = _lca(ts, targets)
        if t is None:
            return
        params = arm_param + (x, Parameter("s", t))
        intent = INTENTS[name].format(x="?x", s="?s") + (" (?r is the arm)" if arm_param else "")
        out.append(Skill(name, params, intent, hyper, frozenset({"physics"})))

    skill("pick", on_any + box_targets)
    skill("place", place_targets)
    if stack_targets:
        skill("stack", stack_targets)
    if box_targets:
        skill("put_in", box_targets)
    chests = sorted(n for n, k in kinds.items() if k in ("door", "appliance"))
    lid_roles = {r for r in sem.roles.values()} & {"open", "closed"}
    if chests and lid_roles:
        t = _lca(ts, chests)
        out.append(Skill("open", arm_param + (Parameter("c", t),), "open the lid or door of ?c", hyper,
                         frozenset({"physics", "articulated"})))
        out.append(Skill("close", arm_param + (Parameter("c", t),), "close the lid or door of ?c", hyper,
                         frozenset({"physics", "articulated"})))
    devices = sorted(n for n, k in kinds.items() if k in ("appliance", "switch"))
    if devices and {r for r in sem.roles.values()} & {"switchedon", "switchedoff"}:
        out.append(Skill("press", arm_param + (Parameter("d", _lca(ts, devices)),),
                         "press the on/off button of ?d (it toggles)", hyper, frozenset({"physics"})))
    vessels = sorted(n for n, k in kinds.items() if k == "vessel")
    fills = [n for n, r in sem.roles.items() if r in ("full", "halffull")]
    if vessels and fills:
        surf = _lca(ts, sorted(n for n, k in kinds.items() if k == "surface"))
        out.append(Skill("pour", arm_param + (Parameter("x", _lca(ts, vessels)), Parameter("to", _lca(ts, vessels)),
                                              Parameter("s", surf)),
                         "pour from the held ?x into ?to standing on ?s until ?to is half full"
                         + (" (?r is the arm)" if arm_param else ""),
                         hyper + tuple(POUR_HYPER.values()), frozenset({"physics", "liquid"})))
    holding2 = [n for n, r in sem.roles.items() if r == "holding" and sem.preds[n].arity == 2]
    spec = build_spec(ts)
    big = [m for m in movables if too_big_for_one_gripper(spec.objects[m])]
    if len(arms) >= 2 and holding2 and big:
        r = arm_param[0].type if arm_param else _lca(ts, arms)
        surf = _lca(ts, sorted(n for n, k in kinds.items() if k == "surface"))
        for name, intent in (("lift_together", "the arms ?r and ?r2 lift ?x from ?s together"),
                             ("place_together", "the arms ?r and ?r2 put the ?x they hold together down on ?s")):
            out.append(Skill(name, (Parameter("r", r), Parameter("r2", r), Parameter("x", _lca(ts, big)),
                                    Parameter("s", surf)), intent, hyper, frozenset({"physics", "dual-arm"})))
    if len(arms) >= 2 and holding2:
        r = arm_param[0].type if arm_param else _lca(ts, arms)
        out.append(Skill("handover", (Parameter("r", r), Parameter("r2", r), x),
                         "the arm ?r hands the held ?x over to the arm ?r2", hyper, frozenset({"physics", "dual-arm"})))
    return out


class ScriptedPolicyType(PolicyType):
    """Parameterised pick / place / stack / put-in skills for Franka Panda scenes."""

    requires = frozenset({"pybullet"})

    def skills(self, taskset) -> list[Skill]:
        return catalogue(taskset)

    def sample(self, skill: Skill, rng: random.Random, feedback=()) -> PolicyRef:
        if not feedback:
            return PolicyRef("scripted", skill.name, skill.defaults())
        # Near the defaults, further out with every failed attempt: the defaults are tuned, and a
        # draw from the whole range mostly lands where the skill works worse.
        spread = min(1.0, len(feedback) / 4)
        params = []
        for h in skill.hyperparameters:
            lo, hi = (h.low if h.low is not None else h.default), (h.high if h.high is not None else h.default)
            x = rng.gauss(h.default, spread * (hi - lo) / 2)
            params.append((h.name, round(min(hi, max(lo, x)), 4)))
        return PolicyRef("scripted", skill.name, tuple(params))

    def execute(self, sim, policy: PolicyRef, args: tuple[str, ...], max_steps: int) -> Iterator[int]:
        from cabto.sim.pybullet.sim import PyBulletSimulator

        if not isinstance(sim, PyBulletSimulator):
            raise PolicyFailure("scripted skills run only in the PyBullet simulator")
        if policy.skill not in PROGRAMS:
            raise PolicyFailure(f"no scripted skill named {policy.skill!r}")
        program, two_arms, n_objects = PROGRAMS[policy.skill]
        hp = {h.name: h.default for h in (*HYPER.values(), *POUR_HYPER.values())}
        hp.update(dict(policy.params))
        given = ", ".join(args) or "nothing"
        if two_arms:
            if len(args) != 2 + n_objects or args[0] not in sim.arms or args[1] not in sim.arms:
                raise PolicyFailure(f"{policy.skill} takes two arms and {n_objects} object(s), got {given}")
            actor, objects = _two(sim, args[0], args[1]), args[2:]
        else:
            arm_name, objects = (args[0], args[1:]) if args and args[0] in sim.arms else (None, args)
            if len(objects) != n_objects:
                raise PolicyFailure(f"{policy.skill} takes {n_objects} object(s), got {given}")
            actor = sim.arm_for(arm_name)
        for a in objects:
            if a not in sim.world.bodies:
                raise PolicyFailure(f"{policy.skill}: there is no object {a!r} in the scene")
        sim.world.budget = max_steps
        try:
            yield from program(sim, actor, *objects, hp)
        finally:
            sim.world.budget = None


def _pose(sim, name):
    return p.getBasePositionAndOrientation(sim.body(name), physicsClientId=sim.world.cid)


def _grasp_yaw(orn) -> float:
    """Align the fingers with the object's faces: its yaw, folded into [-pi/4, pi/4]."""
    from cabto.sim.pybullet.scene import yaw_of

    y = yaw_of(orn)
    return (y + math.pi / 4) % (math.pi / 2) - math.pi / 4


def _side_yaw(arm, xy, sim=None, exclude: tuple[str, ...] = (), reach: float = 0.16) -> float:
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


def _corridor_clear(sim, arm, xy, yaw: float, exclude: tuple[str, ...], reach: float = 0.16) -> bool:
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


def pick_vessel(sim, arm, x: str, hp) -> Iterator[int]:
    """Grasp a vessel from the side at mid-height and lift it upright (no liquid spilled)."""
    body = sim.body(x)
    (px, py, pz), _ = _pose(sim, x)
    yaw = _side_yaw(arm, (px, py), sim, (x,))
    orient = side(yaw)
    back = (math.cos(yaw) * hp["approach"], math.sin(yaw) * hp["approach"])
    z = pz + hp["grasp_offset"]
    yield from arm.open_gripper()
    yield from arm.move_to((px - back[0], py - back[1], z + 0.12), orient, hp["speed"])
    yield from arm.move_line((px - back[0], py - back[1], z), orient)
    yield from arm.move_line((px, py, z), orient)
    yield from arm.close_gripper(body)
    yield from arm.move_line((px, py, z + hp["lift"]), orient)


def grasp_height(sim, x: str, offset: float = 0.0) -> float:
    """Where a top-down grasp of ``x`` closes: its centre (a box near its top), ``offset`` higher, and
    never so low that the fingertips touch what it stands on (flat things)."""
    o = sim.spec.objects[x]
    (_, _, pz), _ = _pose(sim, x)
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
            return min((math.dist(xyz[:2], _pose(sim, y)[0][:2]) for y in used), default=1.0)
        sx, sy, sz = max(slots, key=clearance)
        return sx, sy, sz + 0.01
    if sim.spec.objects[s].kind != Kind.BOX:
        raise PolicyFailure(f"{s} is not an open container")
    (cx, cy, _), _ = _pose(sim, s)
    return cx, cy, p.getAABB(sim.body(s), physicsClientId=sim.world.cid)[1][2] + 0.01


def pick(sim, arm, x: str, s: str, hp) -> Iterator[int]:
    if arm.held is not None:
        raise PolicyFailure(f"{arm.name} already holds {sim.world.name_of(arm.held)}")
    yield from navigate(sim, arm, s)
    body = sim.body(x)
    (px, py, pz), orn = _pose(sim, x)
    o = sim.spec.objects[x]
    if o.kind == Kind.VESSEL:
        yield from pick_vessel(sim, arm, x, hp)
        return
    orient = down(_grasp_yaw(orn))
    grasp_z = grasp_height(sim, x, hp["grasp_offset"])
    yield from arm.open_gripper()
    yield from arm.move_to((px, py, grasp_z + hp["approach"]), orient, hp["speed"])
    yield from arm.move_line((px, py, grasp_z), orient)
    yield from arm.close_gripper(body)
    yield from arm.move_line((px, py, grasp_z + hp["lift"]), orient)
    yield from arm.home()


def _drop(sim, arm, x: str, xy, z_bottom: float, hp) -> Iterator[int]:
    """Lower the held ``x`` until its bottom is ``clearance`` above ``z_bottom`` at ``xy``, let go."""
    if arm.held != sim.body(x):
        raise PolicyFailure(f"{arm.name} does not hold {x}")
    orient = down(0.0)
    o = sim.spec.objects[x]
    yield from arm.move_to((xy[0], xy[1], z_bottom + 2 * max(o.half) + hp["approach"]), orient, hp["speed"])
    # Measure how far the grasp target is above the object's bottom in this grasp, then descend.
    gap = arm.ee_pose()[0][2] - p.getAABB(sim.body(x), physicsClientId=sim.world.cid)[0][2]
    z = z_bottom + hp["clearance"] + gap
    yield from arm.move_line((xy[0], xy[1], z), orient)
    yield from arm.open_gripper()
    yield from arm.move_line((xy[0], xy[1], z + hp["approach"]), orient)
    yield from arm.home()


def _sweeps_clear(arm, waypoints, bodies, margin: float = 0.005) -> bool:
    """Whether the arm, put at each of ``waypoints`` in turn, stays ``margin`` away from ``bodies``."""
    with arm.trial():
        for q in waypoints:
            arm.put(q)
            if any(p.getClosestPoints(arm.body, b, margin, physicsClientId=arm.cid) for b in bodies):
                return False
    return True


def _drop_vessel(sim, arm, x: str, spots, z_bottom: float, hp) -> Iterator[int]:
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
    others = [sim.body(m.name) for m in sim.movables() if m.name != x]
    failure: PolicyFailure | None = None
    chosen = fallback = None
    for xy in spots:
        best = _side_yaw(arm, xy, sim, (x,))
        candidates = [current] if _corridor_clear(sim, arm, xy, current, (x,)) else []
        candidates += [best] + [best + d for d in (0.4, -0.4, 0.8, -0.8)
                                if _corridor_clear(sim, arm, xy, best + d, (x,))]
        for yaw in candidates:
            try:
                plan = line_paths(arm, [((xy[0], xy[1], high), side(yaw)),
                                        ((xy[0], xy[1], z_bottom + hp["clearance"] + gap), side(yaw))])
            except PolicyFailure as e:
                failure = e
                continue
            if _sweeps_clear(arm, plan[0] + plan[1], others):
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
    cap = sim.spec.capacity
    target = int(hp["amount"] * cap)
    (cx, cy, cz), _ = _pose(sim, to)
    rim = p.getAABB(sim.body(to), physicsClientId=sim.world.cid)[1][2]
    here, here_orn = arm.ee_pose()
    (sx, sy, sz), _ = _pose(sim, x)
    grip_above = here[2] - sz  # the grasp point relative to the source's centre
    tilt = math.radians(hp["tilt"])
    first = min(math.radians(60.0), tilt)
    # The source's centre stays put while it tilts towards the cup about the arm's pointing
    # direction: beside the cup, high enough that the tilted source clears the rim. The whole way
    # there is planned before moving (carried upright along Cartesian lines, then the first tilt);
    # where a joint limit breaks it, the source goes to another side of the cup.
    failure: PolicyFailure | None = None
    for turn in (0.0, 0.3, -0.3, 0.6, -0.6):
        yaw = _side_yaw(arm, (cx, cy)) + turn
        normal = (-math.sin(yaw), math.cos(yaw))
        # The source stands on the side of the cup it is carried from (it is not carried over the
        # cup); it tilts towards the cup.
        sign = 1.0 if (sx - cx) * normal[0] + (sy - cy) * normal[1] <= 0 else -1.0
        reach_out = src.half[2] * math.sin(tilt) + POUR_SETBACK
        lowest = src.half[2] * abs(math.cos(tilt)) + src.half[0] * math.sin(tilt)
        hold = (cx - sign * normal[0] * reach_out, cy - sign * normal[1] * reach_out,
                rim + hp["pour_height"] + lowest + grip_above)
        high = max(here[2], hold[2] + 0.08)
        try:
            paths = line_paths(arm, [((here[0], here[1], high), here_orn),
                                     ((hold[0], hold[1], high), side(yaw)), (hold, side(yaw))])
            with arm.trial(paths[-1][-1]):
                first_q = arm.ik(hold, side(yaw, -sign * first))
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
    yield from arm.move_joints(first_q, 1.5, settle=4)
    last, still, waited = before[x], 0, 0
    drain = target >= before[x] - 1  # the amount is all there is: pour until nothing is left
    while waited < 1600:
        yield from sim.world.run(8)
        waited += 8
        now = sim.fill_counts()[x]
        rate = last - now  # particles that left in this chunk: about as many are on their way
        if now == 0 or not drain and (before[x] - now + rate >= target - POUR_LEAD or now <= 1):
            break
        if now < last:
            last, still = now, 0
            continue
        still += 8
        if still >= 32 and angle < tilt:
            angle = min(tilt, angle + math.radians(5.0))
            yield from arm.move_joints(arm.ik(hold, side(yaw, -sign * angle)), 1.0, settle=0)
            still = 0
    # Turn back about the spout's lip first: it stays where it is, so what is in the spout drops
    # into the cup instead of being flung past it (turning about the centre swung it away at
    # speed). Then upright at the centre.
    if angle > POUR_STOP:
        yield from arm.move_path(_lip_turn(sim, arm, x, yaw, sign, angle, POUR_STOP), 2.0, settle=0)
        angle = POUR_STOP
    yield from arm.move_joints(arm.ik(hold, side(yaw, -sign * angle * 0.45)), 3.0, settle=0)
    yield from arm.move_joints(arm.ik(hold, side(yaw, 0.0)), 2.0, settle=0)
    yield from sim.world.run(40)  # let the last drops land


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
        for k in range(1, n + 1):
            orn = side(yaw, -sign * (start + (goal - start) * k / n))
            off = p.multiplyTransforms((0, 0, 0), orn, lip_in_hand, (0, 0, 0, 1))[0]
            q = arm.ik((lip[0] - off[0], lip[1] - off[1], lip[2] - off[2]), orn, near=True)
            path.append(q)
            arm.put(q)
    return path


def place(sim, arm, x: str, s: str, hp) -> Iterator[int]:
    t = sim.spec.objects[s]
    o = sim.spec.objects[x]
    if arm.held == sim.body(x):
        yield from navigate(sim, arm, s)
    if t.kind == Kind.PLACE:
        xy = t.xy
    elif t.kind == Kind.SURFACE:
        xy = sim.free_spot(s, o)
        if xy is None:
            raise PolicyFailure(f"there is no free spot on {s}")
    else:
        raise PolicyFailure(f"{s} is not a surface or a place")
    if o.kind == Kind.VESSEL:
        spots = [xy]
        if t.kind == Kind.SURFACE:  # a few other free spots, in case the carry path to one is blocked
            for _ in range(12):
                other = sim.free_spot(s, o)
                if other is not None and all(math.dist(other, q) > 0.03 for q in spots):
                    spots.append(other)
        yield from _drop_vessel(sim, arm, x, spots, sim._top(s), hp)
        return
    yield from _drop(sim, arm, x, xy, sim._top(s), hp)


def stack(sim, arm, x: str, s: str, hp) -> Iterator[int]:
    if sim.spec.objects[s].kind not in (Kind.ITEM, Kind.BOX):
        raise PolicyFailure(f"{s} is not something to stack on")
    (sx, sy, _), _ = _pose(sim, s)
    top = p.getAABB(sim.body(s), physicsClientId=sim.world.cid)[1][2]
    yield from _drop(sim, arm, x, (sx, sy), top, hp)


def put_in(sim, arm, x: str, s: str, hp) -> Iterator[int]:
    if arm.held == sim.body(x):
        yield from navigate(sim, arm, s)
    dx, dy, dz = drop_point(sim, s)
    yield from _drop(sim, arm, x, (dx, dy), dz, hp)


def handover(sim, arms, x: str, hp) -> Iterator[int]:
    """The giver presents ``x`` sideways between the arms; the receiver grasps it from the other side."""
    giver, receiver = arms
    if giver.held != sim.body(x):
        raise PolicyFailure(f"{giver.name} does not hold {x}")
    if receiver.held is not None:
        raise PolicyFailure(f"{receiver.name} already holds {sim.world.name_of(receiver.held)}")
    side = 1.0 if giver.base[1] > receiver.base[1] else -1.0  # +1: the giver is on the left (+y)
    mid = ((giver.base[0] + receiver.base[0]) / 2 + 0.5, (giver.base[1] + receiver.base[1]) / 2, sim.spec.table_z + 0.3)
    # Giver: gripper pointing at the receiver, fingers closing vertically (on what was the top and bottom).
    give = p.getQuaternionFromEuler((side * math.pi / 2, 0.0, 0.0))
    # Receiver: pointing back at the giver, rotated about its approach axis so its fingers close horizontally.
    take = p.multiplyTransforms((0, 0, 0), p.getQuaternionFromEuler((-side * math.pi / 2, 0.0, 0.0)),
                                (0, 0, 0), p.getQuaternionFromEuler((0.0, 0.0, math.pi / 2)))[1]
    yield from giver.move_to(mid, give, hp["speed"])
    (cx, cy, cz), _ = _pose(sim, x)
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


def _two(sim, a: str, b: str):
    arms = sim.arm_for(a), sim.arm_for(b)
    if arms[0] is arms[1]:
        raise PolicyFailure(f"{a} and {b} are one arm; this skill needs two different arms")
    return arms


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
    (bx, by, bz), _ = _pose(sim, x)
    bottom = p.getAABB(body, physicsClientId=sim.world.cid)[0][2]
    dz = sim._top(s) + hp["clearance"] - bottom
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




# -- mobile manipulation: driving to stations, lids, buttons ------------------------------------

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


def _chest_point(sim, name: str, local) -> tuple[float, float, float]:
    pos, orn = p.getBasePositionAndOrientation(sim.chests[name], physicsClientId=sim.world.cid)
    return p.multiplyTransforms(pos, orn, local, (0, 0, 0, 1))[0]


def _handle_at(sim, name: str, angle: float) -> tuple[float, float, float]:
    """The handle bar's centre when the lid stands at ``angle``."""
    from cabto.sim.pybullet import fixtures as FX

    hx, hy, hz = sim.spec.objects[name].half
    u, w = 2 * hx + FX.HANDLE_RISE, FX.LID_T / 2
    local = (-hx + u * math.cos(angle) - w * math.sin(angle), 0.0, 2 * hz + u * math.sin(angle) + w * math.cos(angle))
    return _chest_point(sim, name, local)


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

    def hand(a: float):
        return _handle_at(sim, c, a), orient

    h = _handle_at(sim, c, start)
    yield from arm.open_gripper()
    arm.finger_target = 0.022  # half open: the back finger must fit between the bar and the lid
    yield from arm.move_to((h[0], h[1], h[2] + hp["approach"]), orient, hp["speed"])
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
        yield from _turn_lid(sim, arm, hand, start, goal)
    finally:
        arm.release()
        arm.finger_target = 0.025  # open, but not so wide that the back finger touches the lid
    for _ in range(12):  # let the fingers leave the bar before lifting off it
        yield from sim.world.run(4)
        if arm.finger_width() > 0.045:
            break
    here = arm.ee_pose()[0]
    yield from arm.move_line((here[0], here[1], here[2] + hp["approach"]), orient)
    yield from arm.home()


def _quat_from_axes(x, y, z) -> tuple[float, float, float, float]:
    """The quaternion of the rotation whose columns are the unit axes x, y, z."""
    m00, m11, m22 = x[0], y[1], z[2]
    tr = m00 + m11 + m22
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        return ((y[2] - z[1]) / s, (z[0] - x[2]) / s, (x[1] - y[0]) / s, 0.25 * s)
    if m00 > m11 and m00 > m22:
        s = math.sqrt(1.0 + m00 - m11 - m22) * 2
        return (0.25 * s, (y[0] + x[1]) / s, (z[0] + x[2]) / s, (y[2] - z[1]) / s)
    if m11 > m22:
        s = math.sqrt(1.0 + m11 - m00 - m22) * 2
        return ((y[0] + x[1]) / s, 0.25 * s, (z[1] + y[2]) / s, (z[0] - x[2]) / s)
    s = math.sqrt(1.0 + m22 - m00 - m11) * 2
    return ((z[0] + x[2]) / s, (z[1] + y[2]) / s, 0.25 * s, (x[1] - y[0]) / s)


def _lid_hand(sim, c: str, o):
    """angle -> (grasp point, gripper orientation) for the lip handle of ``c``'s lid."""
    rot = p.getQuaternionFromEuler((0, 0, o.yaw))

    def world(v):
        return p.multiplyTransforms((0, 0, 0), rot, v, (0, 0, 0, 1))[0]

    def hand(a: float):
        plane = world((math.cos(a), 0.0, math.sin(a)))     # hinge -> front edge
        normal = world((-math.sin(a), 0.0, math.cos(a)))   # the lid's outer side
        z = tuple(-v for v in plane)                       # point at the hinge
        y = normal                                         # fingers close through the lid's thickness
        x = (y[1] * z[2] - y[2] * z[1], y[2] * z[0] - y[0] * z[2], y[0] * z[1] - y[1] * z[0])
        return _handle_at(sim, c, a), _quat_from_axes(x, y, z)

    return hand


def _turn_lid(sim, arm, hand, start: float, goal: float) -> Iterator[int]:
    n = max(2, int(abs(goal - start) / math.radians(8)))
    path = []
    with arm.trial():
        for k in range(1, n + 1):
            q = arm.ik(*hand(start + (goal - start) * k / n))
            path.append(q)
            arm.put(q)
    yield from arm.move_path(path, 0.8)
    yield from sim.world.run(16)


def open_(sim, arm, c: str, hp) -> Iterator[int]:
    from cabto.sim.pybullet import fixtures as FX

    # 1.35 rad is well past "open" (1 rad); the lid's friction holds it there
    yield from _move_lid(sim, arm, c, min(FX.LID_MAX, 1.35), hp)


def close(sim, arm, c: str, hp) -> Iterator[int]:
    yield from _move_lid(sim, arm, c, 0.0, hp)


def press(sim, arm, d: str, hp) -> Iterator[int]:
    """Push the device's button down with the closed fingers and let it spring back."""
    from cabto.sim.pybullet import fixtures as FX

    if d not in sim.buttons:
        raise PolicyFailure(f"{d} has no button")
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


#: skill -> (program, whether it takes two arms, how many objects). A program is called as
#: program(sim, arm or (arm, arm), *objects, hyperparameters); a single arm may go unnamed when
#: the task set names no arms.
PROGRAMS = {
    "pick": (pick, False, 2), "place": (place, False, 2), "stack": (stack, False, 2), "put_in": (put_in, False, 2),
    "pour": (pour, False, 3), "open": (open_, False, 1), "close": (close, False, 1), "press": (press, False, 1),
    "handover": (handover, True, 1), "lift_together": (lift_together, True, 2),
    "place_together": (place_together, True, 2),
}
