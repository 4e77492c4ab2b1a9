"""The robot state a task set does not name: what a hand holds, and that it is empty.

A problem written for another system often names only the world: things on things, in things,
next to things, and no predicate for the robot's hand. Without one, a pick changes nothing the
task set can say and a place has no precondition it could state, so nothing is learned.
:func:`with_robot_state` adds the two predicates a hand needs (``holding`` and ``handempty``, of
the one gripper, or of each arm where the task set names arms), says so in their meanings and in
the scene hint ``added_predicates``, and puts the empty hands in the initial state. They are then
observed like any other predicate, and written into every domain and problem cabto exports (the
domain with a comment that names them as added).
"""

from __future__ import annotations

from dataclasses import replace

from cabto.core.atoms import Atom
from cabto.core.tasks import Platform, TaskSet
from cabto.core.types import ROOT_TYPE, Parameter, Predicate
from cabto.scene.kind import MOVABLE, Kind
from cabto.scene.reading import read

#: The scene hint that lists the predicates cabto added to a task set.
ADDED = "added_predicates"
ADDED_NOTE = "added by cabto: the task set names no predicate for what the hand holds"


def needs_robot_state(ts: TaskSet) -> bool:
    """Whether ``ts`` has movable things but no predicate says what a hand holds or that it is empty."""
    reading = read(ts)
    roles = set(reading.roles.values()) | {p.role for p in reading.predicates.values() if p.role}
    movable = any(k in MOVABLE for k in reading.kinds.values())
    return movable and not roles & {"holding", "handempty"}


def _free_name(ts: TaskSet, name: str) -> str:
    return _unused(name, {p.name.lower() for p in ts.predicates})


def _common_type(ts: TaskSet, names: list[str]) -> str:
    types = {o.name: o.type for o in ts.objects}
    common: list[str] | None = None
    for n in names:
        anc = list(ts.types.ancestors(types[n]))
        common = anc if common is None else [t for t in common if t in anc]
    return common[0] if common else ROOT_TYPE


def with_robot_state(ts: TaskSet) -> TaskSet:
    """``ts`` with ``holding`` and ``handempty`` added where :func:`needs_robot_state` says so (the
    hands empty at the start), else ``ts`` itself."""
    if not needs_robot_state(ts):
        return ts
    reading = read(ts)
    arms = [o.name for o in ts.objects if reading.kinds.get(o.name) == Kind.ARM]
    if ts.platform == Platform.DUAL_ARM and len(arms) == 1:
        ts, arms = _two_arms(ts, arms[0])
    holding, empty = _free_name(ts, "holding"), _free_name(ts, "handempty")
    if arms and (ts.platform == Platform.DUAL_ARM or len(arms) == 1):
        arm_type = _common_type(ts, arms)
        preds = (Predicate(holding, (Parameter("?r", arm_type), Parameter("?x", ROOT_TYPE)),
                           f"the robot's gripper holds the thing ({ADDED_NOTE})"),
                 Predicate(empty, (Parameter("?r", arm_type),), f"the robot's gripper holds nothing ({ADDED_NOTE})"))
        init = {Atom(empty, (a,)) for a in arms}
    else:
        preds = (Predicate(holding, (Parameter("?x", ROOT_TYPE),), f"the gripper holds the thing ({ADDED_NOTE})"),
                 Predicate(empty, (), f"the gripper holds nothing ({ADDED_NOTE})"))
        init = {Atom(empty, ())}
    scene = ts.scene_dict()
    scene[ADDED] = [holding, empty]
    scene.setdefault("roles", {}).update({holding: {"holding": ["arm", "thing"]} if arms and len(preds[0].params) == 2
                                          else "holding", empty: "handempty"})
    return replace(ts, predicates=ts.predicates + preds, init=ts.init | init, scene=scene).validate()


#: The scene hint that names, for a robot object of a dual-arm problem, the two arms cabto made of it.
SPLIT = "split_arms"


def _two_arms(ts: TaskSet, robot: str) -> tuple[TaskSet, list[str]]:
    """A dual-arm problem that names one robot (``agent_n_01_1``, as household suites do) and no
    hand: the robot's two arms, ``<robot>_left`` and ``<robot>_right``, of its type, in its place.
    What the problem says of the robot it says of each arm (both stand on the floor, beside the
    counter); a hand predicate needs an arm to say which hand holds what. The scene hint
    :data:`SPLIT` records it, and the report says so."""
    taken = {o.name.lower() for o in ts.objects}
    left, right = (_free_object(taken, f"{robot}_{side}") for side in ("left", "right"))
    objects = []
    for o in ts.objects:
        if o.name != robot:
            objects.append(o)
            continue
        for arm, side in ((left, "left"), (right, "right")):
            objects.append(replace(o, name=arm, description=(f"the {side} arm of {robot} (added by cabto: the dual-arm "
                                                             f"platform has two){': ' + o.description if o.description else ''}")))

    split = {robot: [left, right]}
    scene = ts.scene_dict()
    scene[SPLIT] = split
    return replace(ts, objects=tuple(objects), init=atoms_of_each_arm(ts.init, split),
                   goals=tuple((g, atoms_of_each_arm(a, split)) for g, a in ts.goals), scene=scene).validate(), [left, right]


def atoms_of_each_arm(atoms: frozenset[Atom], split: dict[str, list[str]]) -> frozenset[Atom]:
    """``atoms`` with each atom about a robot that :func:`_two_arms` split (``split``: robot -> its
    arms) said of each of its arms instead."""
    out: set[Atom] = set()
    for a in atoms:
        robots = [r for r in split if r in a.args]
        if not robots:
            out.add(a)
            continue
        out |= {Atom(a.predicate, tuple(arm if x == robots[0] else x for x in a.args)) for arm in split[robots[0]]}
    return frozenset(out)


def _free_object(taken: set[str], name: str) -> str:
    out = _unused(name, taken)
    taken.add(out.lower())
    return out


def _unused(name: str, taken: set[str]) -> str:
    """``name``, else ``name2``, ``name3``... : the first that ``taken`` (lower case) does not hold."""
    out, i = name, 2
    while out.lower() in taken:
        out, i = f"{name}{i}", i + 1
    return out


#: The scene hint that lists the hand predicates whose atoms cabto put in the initial state.
STATED = "stated_empty_hands"


def with_empty_hands_stated(ts: TaskSet) -> TaskSet:
    """``ts`` with its empty hands said in the initial state where a predicate for them exists but
    no atom of it is there (``(handfree)`` declared, never used): observed, it holds of every hand
    that holds nothing, and a model needing it would need an atom no state the planner reaches
    has. A hand counts as empty where no atom of the initial state says it holds something (a
    zero-argument predicate: where nothing is held). The scene hint :data:`STATED` lists them."""
    reading = read(ts)
    kinds = reading.kinds
    in_init = {a.predicate for a in ts.init}
    holding = [a for a in ts.init if (r := reading.predicates.get(a.predicate)) and r.effective == "holding"]
    busy = {x for a in holding for x in a.args if kinds.get(x) == Kind.ARM}
    init, stated = set(ts.init), []
    for p in ts.predicates:
        r = reading.predicates.get(p.name)
        if r is None or r.effective != "handempty" or p.name in in_init or p.arity > 1:
            continue
        if p.arity == 0:
            new = set() if holding else {Atom(p.name, ())}
        else:
            new = {Atom(p.name, (o.name,)) for o in ts.objects if kinds.get(o.name) == Kind.ARM
                   and o.name not in busy and ts.types.is_subtype(o.type, p.params[0].type)}
        if new:
            init |= new
            stated.append(p.name)
    if not stated:
        return ts
    scene = ts.scene_dict()
    scene[STATED] = stated
    return replace(ts, init=frozenset(init), scene=scene).validate()


def added_predicates(ts: TaskSet) -> list[str]:
    """The predicates cabto added to ``ts`` (the scene hint :data:`ADDED`)."""
    return [str(n) for n in ts.scene_dict().get(ADDED) or []]


#: The scene hints that list, per goal, the negative goals cabto turned into goals of their own,
#: and the predicates it added for them.
NEGATED = "negated_goals"
NEGATIONS = "negation_predicates"


def negations_as_goals(ts: TaskSet, negatives: dict[str, frozenset[Atom]]) -> TaskSet:
    """``ts`` with each goal's negative atoms (``(not (open door_1))``) turned into goals of their
    own: for a predicate ``P`` a predicate ``not_P`` is added, declared the negation of ``P``'s role
    (observed like any other: "not open" is closed), true in the initial state of every well-typed
    argument ``P`` is not said of, and the goal asks it. Raises an
    :class:`~cabto.errors.InputError` when ``P`` has no physical role the simulator could observe."""
    from cabto.errors import InputError

    if not negatives:
        return ts
    goals_of = dict(ts.goals)
    for goal, atoms in sorted(negatives.items()):
        both = sorted(atoms & goals_of.get(goal, frozenset()))
        if both:
            raise InputError(f"goal {goal!r} asks that {both[0]} hold and not hold: no state reaches it",
                             field=f"goals.{goal}")
    reading = read(ts)
    preds = {p.name: p for p in ts.predicates}
    added: dict[str, str] = {}  # P -> not_P
    new_preds, roles, init = [], {}, set(ts.init)
    for goal, atoms in sorted(negatives.items()):
        for a in sorted(atoms):
            if a.predicate in added:
                continue
            r = reading.predicates.get(a.predicate)
            if r is None or r.role is None:
                raise InputError(f"goal {goal!r} asks that {a} not hold, but cabto reads no physical role for "
                                 f"{a.predicate} (nothing a simulator could observe): declare its role", field="goals")
            p = preds[a.predicate]
            name = _free_name(replace(ts, predicates=ts.predicates + tuple(new_preds)), f"not_{a.predicate}")
            added[a.predicate] = name
            new_preds.append(Predicate(name, p.params, f"{p.meaning or a.predicate} does not hold (added by cabto: a "
                                                       "goal asks that it not hold)"))
            line = r.yaml_line(p.arity)[len("role: "):]
            if line.startswith("{"):
                role, parts = line.strip("{}").split(": ", 1)
                roles[name] = {("" if r.negated else "not ") + role.removeprefix("not "):
                               [x.strip() for x in parts.strip("[]").split(",")]}
            else:
                roles[name] = line.removeprefix("not ") if r.negated else f"not {line}"
            objs = [[o.name for o in ts.objects if ts.types.is_subtype(o.type, q.type)] for q in p.params]
            tuples = [()] if p.arity == 0 else [(x,) for x in objs[0]] if p.arity == 1 else \
                [(x, y) for x in objs[0] for y in objs[1] if x != y]
            init |= {Atom(name, t) for t in tuples if Atom(a.predicate, t) not in ts.init}
    goals = tuple((g, atoms | {Atom(added[a.predicate], a.args) for a in negatives.get(g, ())}) for g, atoms in ts.goals)
    scene = ts.scene_dict()
    scene.setdefault("roles", {}).update(roles)
    scene[NEGATED] = {g: sorted(f"not {a}" for a in atoms) for g, atoms in sorted(negatives.items())}
    scene[NEGATIONS] = sorted(added.values())
    return replace(ts, predicates=ts.predicates + tuple(new_preds), init=frozenset(init), goals=goals,
                   scene=scene).validate()
