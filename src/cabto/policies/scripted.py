"""Scripted skills: the rule-based policy type, for any simulator that offers the robot API.

Each skill is a parameterised motion program of the simulator (:attr:`Robot.programs`) with a
one-line intent (the catalogue a model proposer reads) and hyperparameters a policy sampler may
search. The catalogue is built per task set from its scene (:mod:`cabto.scene`: the objects'
kinds, the predicates' roles), so a skill's parameters are typed in the task set's own types; on
a dual-arm platform every skill names the arm first.

A skill does what its motion does and nothing more: ``pick`` closes the gripper on its object
wherever that object is, ``place`` lets go above its target. Whether the world then matches an
action model is for the consistency check to observe.
"""

from __future__ import annotations

import random
from dataclasses import replace
from collections.abc import Iterator

from cabto.core.atoms import Atom
from cabto.core.system import PolicyRef
from cabto.core.types import Parameter
from cabto.plugins.interfaces import HyperParameter, PolicyFailure, PolicyType, Skill
from cabto.scene import Semantics, arm_reach, classify, movable_sizes, place_tables, too_big_for_one_gripper
from cabto.scene.orientation import canonical, reversed_predicates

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


def _held_atoms(sem, things: list[str], arms: list[str], x: str, arm: str | None) -> tuple[Atom, ...]:
    """The atom (at most one) saying the arm holds ``x``: ``Holding(?x)``, ``Holds(?r, ?x)``, or with
    the one arm as a constant; in the first holding predicate that fits one of ``things``."""
    for n, r in sorted(sem.roles.items()):
        pred = sem.preds[n]
        if r != "holding":
            continue
        if pred.arity == 1 and any(sem.fits(pred, (t,)) for t in things):
            return (Atom(n, (x,)),)
        if pred.arity == 2 and arms and any(sem.fits(pred, (a, t)) for a in arms for t in things):
            if arm is not None or len(arms) == 1:
                return (Atom(n, (arm or arms[0], x)),)
    return ()


def catalogue(ts) -> list[Skill]:
    """The scripted skills that make sense for ``ts`` (typed with its own types)."""
    kinds = {n: k.value for n, k in classify(ts).items()}
    sem = Semantics(ts, kinds)  # over the canonical task set: a support second (Supports(desk, book))
    reverse = reversed_predicates(ts)
    arms = sorted(n for n, k in kinds.items() if k == "arm")
    movables = sorted(n for n, k in kinds.items() if k in ("item", "box", "vessel"))
    graspable = [x for x in movables if any(
        sem.fits(sem.preds[n], (x,) if sem.preds[n].arity == 1 else (a, x))
        for n, r in sem.roles.items() if r == "holding" for a in (arms or [""]))] or movables

    def supports(pred_role: str, allowed: set[str]) -> list[str]:
        out = set()
        for n, r in sem.roles.items():
            if r != pred_role:
                continue
            for x in graspable:
                for s, k in kinds.items():
                    if k in allowed and s != x and sem.fits(sem.preds[n], (x, s)):
                        out.add(s)
        return sorted(out)

    # The arm is a parameter wherever the task set names one: an atom about it (Carries(arm, book),
    # Idle(arm)) changes with every pick, and a model over the skill's arguments must name it.
    arm_param = (Parameter("r", _lca(ts, arms)),) if arms else ()
    x_type = _lca(ts, graspable)
    arm_objs = (tuple(arms),) if arm_param else ()  # what each skill's parameters can be (Skill.objects)
    out: list[Skill] = []
    hyper = tuple(HYPER.values())
    on_any = supports("on", {"surface", "place", "item", "box"})
    place_targets = supports("on", {"surface", "place"})
    stack_targets = supports("on", {"item"})
    box_targets = supports("in", {"box", "door", "drawer", "appliance"})
    if x_type is None:
        return out
    x = Parameter("x", x_type)

    def skill(name: str, targets: list[str]) -> None:
        t = _lca(ts, targets)
        if t is None:
            return
        params = arm_param + (x, Parameter("s", t))
        intent = INTENTS[name].format(x="?x", s="?s") + (" (?r is the arm)" if arm_param else "")
        out.append(Skill(name, params, intent, hyper, frozenset({"physics"}),
                         arm_objs + (tuple(graspable), tuple(targets))))

    skill("pick", on_any + box_targets)
    skill("place", place_targets)
    if stack_targets:
        skill("stack", stack_targets)
    if box_targets:
        skill("put_in", box_targets)
    beside = [n for n, r in sem.roles.items() if r == "beside" and sem.preds[n].arity == 2]
    neighbours = sorted({y for n in beside for x in graspable for y in movables if y != x
                         and (sem.fits(sem.preds[n], (x, y)) or sem.fits(sem.preds[n], (y, x)))})
    tables = supports("on", {"surface"})
    if neighbours and tables:  # put the held ?x down on ?s beside ?y standing there
        params = arm_param + (x, Parameter("y", _lca(ts, neighbours)), Parameter("s", _lca(ts, tables)))
        out.append(Skill("place_beside", params, "put the held ?x down on ?s beside ?y, which stands there"
                         + (" (?r is the arm)" if arm_param else ""), hyper, frozenset({"physics"}),
                         arm_objs + (tuple(graspable), tuple(neighbours), tuple(tables))))
    chests = sorted(n for n, k in kinds.items() if k in ("door", "drawer", "appliance"))
    lid_roles = {r for r in sem.roles.values()} & {"open", "closed"}
    if chests and lid_roles:
        t = _lca(ts, chests)
        out.append(Skill("open", arm_param + (Parameter("c", t),), "open the lid or door of ?c", hyper,
                         frozenset({"physics", "articulated"}), arm_objs + (tuple(chests),)))
        out.append(Skill("close", arm_param + (Parameter("c", t),), "close the lid or door of ?c", hyper,
                         frozenset({"physics", "articulated"}), arm_objs + (tuple(chests),)))
    devices = sorted(n for n, k in kinds.items() if k in ("appliance", "switch"))
    if devices and {r for r in sem.roles.values()} & {"switchedon", "switchedoff"}:
        out.append(Skill("press", arm_param + (Parameter("d", _lca(ts, devices)),),
                         "press the on/off button of ?d (it toggles)", hyper, frozenset({"physics"}),
                         arm_objs + (tuple(devices),)))
    vessels = sorted(n for n, k in kinds.items() if k == "vessel")
    fills = [n for n, r in sem.roles.items() if r in ("full", "halffull")]
    surfaces = sorted(n for n, k in kinds.items() if k == "surface")
    if vessels and fills:
        surf = _lca(ts, surfaces)
        # What the pour refuses without (vessels.pour): the source held, the cup on the surface named.
        # Said in the task set's predicates that fit some vessel (and surface), so proposers can
        # start the skill where it acts; among many objects a random start rarely has both.
        needs = _held_atoms(sem, vessels, arms, "?x", "?r" if arm_param else None) + tuple(
            Atom(n, ("?s", "?to") if n in reverse else ("?to", "?s"))  # in the task set's own order
            for n, r in sorted(sem.roles.items(), key=lambda nr: (nr[0] in sem.arm_on, nr[0]))
            if r == "on" and sem.preds[n].arity == 2
            and any(sem.fits(sem.preds[n], (v, f)) for v in vessels for f in surfaces))[:1]
        needs = tuple(Atom(a.predicate, a.args[::-1]) if a.predicate in reverse and len(a.args) == 2 and
                      sem.roles.get(a.predicate) == "holding" else a for a in needs)  # the task set's own order
        out.append(Skill("pour", arm_param + (Parameter("x", _lca(ts, vessels)), Parameter("to", _lca(ts, vessels)),
                                              Parameter("s", surf)),
                         "pour from the held ?x into ?to standing on ?s until ?to is half full"
                         + (" (?r is the arm)" if arm_param else ""),
                         hyper + tuple(POUR_HYPER.values()), frozenset({"physics", "liquid"}),
                         arm_objs + (tuple(vessels), tuple(vessels), tuple(surfaces)), needs=needs))
    holding2 = [n for n, r in sem.roles.items() if r == "holding" and sem.preds[n].arity == 2]
    sizes = movable_sizes(ts, classify(ts))
    big = [m for m in movables if too_big_for_one_gripper(sizes[m][0])]
    if len(arms) >= 2 and holding2 and big:
        r = arm_param[0].type if arm_param else _lca(ts, arms)
        surf = _lca(ts, sorted(n for n, k in kinds.items() if k == "surface"))
        for name, intent in (("lift_together", "the arms ?r and ?r2 lift ?x from ?s together"),
                             ("place_together", "the arms ?r and ?r2 put the ?x they hold together down on ?s")):
            out.append(Skill(name, (Parameter("r", r), Parameter("r2", r), Parameter("x", _lca(ts, big)),
                                    Parameter("s", surf)), intent, hyper, frozenset({"physics", "dual-arm"}),
                             (tuple(arms), tuple(arms), tuple(big), tuple(surfaces))))
    # The handover presents the object on its side between the arms: a vessel would pour out its
    # liquid (measured: a full bottle arrives empty), so vessels are not handed over; a spill is no
    # behaviour to plan with.
    handed = [g for g in graspable if kinds.get(g) != "vessel"]
    if len(arms) >= 2 and holding2 and handed:
        r = arm_param[0].type if arm_param else _lca(ts, arms)
        out.append(Skill("handover", (Parameter("r", r), Parameter("r2", r), Parameter("x", _lca(ts, handed))),
                         "the arm ?r hands the held ?x over to the arm ?r2", hyper, frozenset({"physics", "dual-arm"}),
                         (tuple(arms), tuple(arms), tuple(handed))))
    if len(arms) >= 2:  # each arm works at its own surfaces (and the boards on them): Skill.reach
        reach = arm_reach(ts, kinds)
        boards = {a.args[0]: a.args[1] for a in canonical(ts).init if len(a.args) == 2
                  and kinds.get(a.args[0]) == "surface" and kinds.get(a.args[1]) == "surface"}
        # and the marked places on them (where the simulator lays them out: cabto.scene.place_tables)
        places = place_tables(ts, kinds)
        spans = tuple((arm, tuple(sorted(reach[arm] | {b for b, t in boards.items() if t in reach[arm]}
                                         | {q for q, t in places.items() if t in reach[arm]})))
                      for arm in arms if reach[arm] != frozenset(surfaces))
        out = [replace(s, reach=spans) for s in out]
    return out


class ScriptedPolicyType(PolicyType):
    """Parameterised motion programs (pick, place, stack, put-in, pour, lids, buttons, two-arm moves)
    that the simulator's robot API offers."""

    requires = frozenset({"robot"})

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
        robot = sim.robot()
        if robot is None:
            raise PolicyFailure("scripted skills need a simulator that offers the robot API")
        if policy.skill not in robot.programs:
            raise PolicyFailure(f"no scripted skill named {policy.skill!r}")
        n_arms, n_objects = robot.programs[policy.skill]
        hp = {h.name: h.default for h in (*HYPER.values(), *POUR_HYPER.values())}
        hp.update(dict(policy.params))
        given = ", ".join(args) or "nothing"
        arms = robot.arms
        if n_arms == 2:
            if len(args) != 2 + n_objects or args[0] not in arms or args[1] not in arms:
                raise PolicyFailure(f"{policy.skill} takes two arms and {n_objects} object(s), got {given}")
            if args[0] == args[1]:
                raise PolicyFailure(f"{args[0]} and {args[1]} are one arm; this skill needs two different arms")
            actors, objects = (args[0], args[1]), args[2:]
        else:
            arm_name, objects = (args[0], args[1:]) if args and args[0] in arms else (None, args)
            if len(objects) != n_objects:
                raise PolicyFailure(f"{policy.skill} takes {n_objects} object(s), got {given}")
            actors = (arm_name,)
        for a in objects:
            if not robot.has(a):
                raise PolicyFailure(f"{policy.skill}: there is no object {a!r} in the scene")
        with robot.budget(max_steps):
            yield from robot.run_program(policy.skill, actors, tuple(objects), hp)
