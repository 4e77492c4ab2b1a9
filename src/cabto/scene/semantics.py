"""What a task set's predicates mean physically.

Each predicate's role comes from the task set's reading (:mod:`cabto.scene.reading`), and its
atoms are decided from the scene's *facts*: what each movable object rests on or lies in, and
what each gripper holds. A predicate read as the negation of a role ("the box is not empty")
holds of every well-typed object the role does not. Predicates without a role that appear only
in the initial state are *static* (scene constants such as ``CanGrasp`` or
``BigBoxNeedTwoFrankaHoldTogether``: they hold exactly when the initial state says so);
predicates without a role that a goal mentions are not observable, and ``observable_predicates``
leaves them out, so a consistency check never claims to have seen them (the reading asks the user
for their role before a run starts).

Decisions, documented because a model must agree with them:
- ``On(x, s)`` names the most specific support: a cube on a marked place is
  on the place, not on the table under it; a robot is ``On`` the surfaces it
  reaches (the paper's convention).
- ``Clear(x)``: nothing rests on ``x`` and ``x`` is not held (as in the
  classical blocks world, a held block is not clear).
- ``IsOpened(c)``: the lid is open past 1 rad; ``IsClosed(c)``: within 0.08 rad
  of shut (in between, neither). ``IsSwitchedOn/Off(d)``: the latched state of
  the device's button.
- ``Beside(x, y)``: ``x`` and ``y`` rest on the same support, their centres at most
  :data:`BESIDE` apart (either order).
- ``IsEmpty(p)``: nothing rests on a place, nothing lies in a container; a
  vessel holds at most one particle of liquid. ``IsFull``: at least three
  quarters of a vessel's capacity; ``IsHalfFull``: a quarter to three quarters.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from cabto.core.atoms import Atom
from cabto.core.tasks import TaskSet
from cabto.core.types import Predicate
from cabto.scene.orientation import canonical
from cabto.scene.kind import MOVABLE
from cabto.scene.layout import moved_by_goals
from cabto.scene.reading import read


#: How far apart (m, centre to centre) two things on one support may be and still be side by side:
#: two 4 cm cubes with a finger's room between them (3.5 cm) are 7.5 cm apart.
BESIDE = 0.12


@dataclass
class Facts:
    """The physical situation, in the few relations every recognized predicate is computed from."""

    support: dict[str, str] = field(default_factory=dict)   # movable -> what it rests on
    inside: dict[str, str] = field(default_factory=dict)    # movable -> the container it lies in
    held: dict[str, str | None] = field(default_factory=dict)  # arm -> what it holds
    reach: dict[str, frozenset[str]] = field(default_factory=dict)  # arm -> surfaces it reaches
    fill: dict[str, int] = field(default_factory=dict)  # vessel -> particles inside
    door: dict[str, str | None] = field(default_factory=dict)  # container -> "open", "closed" or None
    switched: dict[str, bool] = field(default_factory=dict)  # device -> on
    near: set[frozenset[str]] = field(default_factory=set)  # pairs side by side on one support


class Semantics:
    """Turns :class:`Facts` into the task set's atoms (and says which predicates it can decide)."""

    def __init__(self, ts: TaskSet, kinds: dict[str, str], capacity: int = 12):
        ts = canonical(ts)  # its atoms are those of the canonical task set (cabto.scene.orientation)
        self.capacity = capacity
        self.ts = ts
        self.kinds = kinds
        self._movable = frozenset(n for n, k in kinds.items() if getattr(k, "value", k) in {m.value for m in MOVABLE})
        self.types = {o.name: o.type for o in ts.objects}
        self._fit: dict[tuple[str, tuple[str, ...]], bool] = {}  # (predicate, args) -> well typed
        self._typed_cache: dict[str, list[tuple[str, ...]]] = {}
        in_goals = {a.predicate for _, g in ts.goals for a in g}
        self.roles: dict[str, str] = {}
        self.static: dict[str, frozenset[Atom]] = {}
        reading = read(ts)
        roles = reading.roles
        #: predicates that hold where a role does not ("not empty"), by the role they negate
        self.negated: dict[str, str] = reading.negated
        self._grasp: list[str] = []  # static predicates that say what an arm can grasp
        for pred in ts.predicates:
            role = roles.get(pred.name)
            if role is not None:
                self.roles[pred.name] = role
            elif pred.name in self.negated:
                pass
            elif pred.name not in in_goals:
                self.static[pred.name] = frozenset(a for a in ts.init if a.predicate == pred.name)
                if reading.predicates[pred.name].ability == "holding":
                    self._grasp.append(pred.name)
        self.preds = {p.name: p for p in ts.predicates}
        # Pairs the initial state says are side by side, one of them fixed (a table, a fixture, the
        # robot) and the other fixed too or a thing no goal moves (a hamper beside the sink): a scene
        # constant, as what a fixture stands on is. Furniture stands at stations apart; no geometry
        # of the scene says it is side by side. (Two things that move are beside where they stand.)
        fixed = {n for n, k in kinds.items() if n not in self._movable}
        moved = moved_by_goals(ts, self.roles)
        self.fixed_beside = frozenset(frozenset(a.args) for a in ts.init if self.roles.get(a.predicate) == "beside"
                                      and len(set(a.args)) == 2 and set(a.args) & fixed and not set(a.args) & moved)
        # the "on" predicates the initial state says an arm stands at a table with (Works(arm, bench));
        # another "on" predicate that an arm would fit (Lies(object, bench)) is not said of arms
        self.arm_on = frozenset(a.predicate for a in ts.init if self.roles.get(a.predicate) == "on"
                                and a.args and kinds.get(a.args[0]) == "arm")

    def level(self, n: int) -> str | None:
        """A vessel's fill level from its particle count: full (>= 3/4), halffull (1/4..3/4), empty (<= 1)."""
        c = self.capacity
        if n >= 0.75 * c:
            return "full"
        if n >= 0.25 * c:
            return "halffull"
        if n <= 1:
            return "empty"
        return None  # a trace: neither empty nor half full

    def graspable(self, arm: str, x: str) -> bool:
        """What a static predicate that says what can be held ("the robot can grasp the vessel")
        says of ``arm`` and ``x`` (True when the task set has none).

        Such a predicate is a scene constant: the task set declaring which arm can grasp what.
        The state sampler honours it, so sampled starts never have an arm holding what it cannot
        grasp."""
        for name in self._grasp:  # every such predicate that fits the pair must say so, either way round
            atoms, pred = self.static[name], self.preds[name]
            if pred.arity == 2 and (self.fits(pred, (arm, x)) or self.fits(pred, (x, arm))):
                if Atom(name, (arm, x)) not in atoms and Atom(name, (x, arm)) not in atoms:
                    return False
            elif pred.arity == 1 and self.fits(pred, (x,)) and Atom(name, (x,)) not in atoms:
                return False
        return True

    @property
    def observable(self) -> frozenset[str]:
        return frozenset(self.roles) | frozenset(self.static) | frozenset(self.negated)

    def fits(self, pred: Predicate, args: tuple[str, ...]) -> bool:
        """Whether ``pred(*args)`` is well typed in the task set."""
        # Memoized: sampling a start asks the same few hundred questions thousands of times
        # (60% of a dual-arm check's time went to sampling, most of it here).
        key = (pred.name, args)
        hit = self._fit.get(key)
        if hit is None:
            hit = self._fit[key] = len(args) == pred.arity and all(
                self.types.get(a) is not None and self.ts.types.is_subtype(self.types[a], p.type)
                for a, p in zip(args, pred.params))
        return hit

    def _typed(self, pred: Predicate) -> list[tuple[str, ...]]:
        """Every well-typed argument tuple of a one-argument predicate (of two: every pair); once per
        predicate (observation asks on every step)."""
        got = self._typed_cache.get(pred.name)
        if got is None:
            got = self._typed_cache[pred.name] = self._typed_tuples(pred)
        return got

    def _typed_tuples(self, pred: Predicate) -> list[tuple[str, ...]]:
        objs = [o.name for o in self.ts.objects]
        if pred.arity == 1:
            return [(o,) for o in objs if self.fits(pred, (o,))]
        if pred.arity == 2:
            return [(a, b) for a in objs for b in objs if a != b and self.fits(pred, (a, b))]
        return [()]

    def atoms(self, f: Facts) -> frozenset[Atom]:
        out: set[Atom] = set()
        held_by = [(x, arm) for arm, x in f.held.items() if x]  # a big box may be held by two arms
        resting_on: dict[str, set[str]] = {}
        for x, s in f.support.items():
            resting_on.setdefault(s, set()).add(x)
        contents: dict[str, set[str]] = {}
        for x, c in f.inside.items():
            contents.setdefault(c, set()).add(x)
        for name, role in [*self.roles.items(), *self.negated.items()]:
            pred = self.preds[name]
            cands: list[tuple[str, ...]] = []
            if role == "on":
                cands = [(x, s) for x, s in f.support.items()]
                if name in self.arm_on:
                    cands += [(arm, s) for arm, ss in f.reach.items() for s in ss]
            elif role == "in":
                cands = [(x, c) for x, c in f.inside.items()]
            elif role == "holding":
                if pred.arity == 1:
                    cands = [(x,) for x, _ in held_by]
                else:
                    cands = [(arm, x) for x, arm in held_by]
            elif role == "handempty":
                free = [arm for arm, x in f.held.items() if not x]
                if pred.arity == 0:
                    cands = [()] if free and len(f.held) == 1 else []
                else:
                    cands = [(arm,) for arm in free]
            elif role == "clear":
                cands = [(x,) for x in f.support if x not in resting_on]
            elif role == "empty":
                cands = [(o,) for o, k in self.kinds.items()
                         if (k == "place" and o not in resting_on) or (k == "box" and o not in contents)
                         or (k == "vessel" and self.level(f.fill.get(o, 0)) == "empty")]
            elif role in ("open", "closed"):
                cands = [(o,) for o, st in f.door.items() if st == role]
            elif role in ("switchedon", "switchedoff"):
                cands = [(o,) for o, on in f.switched.items() if on == (role == "switchedon")]
            elif role == "beside":  # side by side on one support, either way round
                cands = [(x, y) for pair in f.near | self.fixed_beside for x, y in (tuple(pair), tuple(pair)[::-1])]
            elif role in ("full", "halffull"):
                cands = [(o,) for o, k in self.kinds.items()
                         if k == "vessel" and self.level(f.fill.get(o, 0)) == role]
            if name in self.negated:  # the well-typed arguments the role does not hold of
                held = set(cands)
                cands = [args for args in self._typed(pred) if args not in held]
            for args in cands:
                if self.fits(pred, args):
                    out.add(Atom(name, args))
        for atoms in self.static.values():
            out |= atoms
        return frozenset(out)
