"""What the reader is unsure of, and the line of YAML that settles each."""

from __future__ import annotations

from cabto.core.tasks import Platform
from cabto.scene.kind import MOVABLE, Kind
from cabto.scene.reading.evidence import Evidence
from cabto.scene.reading.model import Confidence, Question


def rule_questions(w: Evidence) -> None:
    """What the reader is unsure of, and the line that settles it: a predicate a goal names (or the
    initial state uses in a way the scene must build) without a role, or one read only as a guess;
    an object something acts on whose kind rests on nothing; a role that contradicts itself."""
    in_goals = {a.predicate for _, g in w.ts.goals for a in g}
    for p in w.ts.predicates:
        r = w.preds[p.name]
        if r.declared:
            continue
        if r.role is None and p.name in in_goals and not r.ability:
            guess = _guess_line(w, p)
            w.questions.append(Question(
                f"predicate {p.name}", f"predicates.{p.name}",
                f"a goal names it, but {'; '.join(r.evidence) or 'nothing says what it means'}, so the simulator "
                f"cannot observe it", guess))
        elif r.role is not None and r.confidence == Confidence.GUESS and p.name in in_goals:
            w.questions.append(Question(
                f"predicate {p.name}", f"predicates.{p.name}",
                f"a goal names it, and it is read as {r.describe(p.arity)} only by a guess ({'; '.join(r.evidence)})",
                r.yaml_line(p.arity) + "  (if that is what it means)"))
    in_goal_atoms = {x for _, g in w.ts.goals for a in g for x in a.args}
    acted = {x for st in w.states for a in st for x in a.args}
    for n, o in w.kinds.items():
        if not o.declared and o.confidence == Confidence.GUESS and n in acted:
            default = o.why == "nothing says otherwise"
            w.questions.append(Question(f"object {n}", f"objects.{n}",
                                        f"{'a goal names it, and ' if n in in_goal_atoms else ''}it is read as "
                                        f"{o.kind.value} because {o.why}",
                                        f"kind: {o.kind.value}  (or what it is: arm, surface, place, item, box, "
                                        "vessel, door, drawer, appliance, switch)",
                                        blocking=default and n in in_goal_atoms))
    arms = [n for n, o in w.kinds.items() if o.kind == Kind.ARM]
    roles = {p.role for p in w.preds.values() if p.role}
    if not roles & {"holding", "handempty"} and any(o.kind in MOVABLE for o in w.kinds.values()):
        arm = f"{next(o.type for o in w.ts.objects if o.name == arms[0])}, " if arms else ""
        w.questions.append(Question(
            "the robot's hand", "predicates",
            "no predicate says what a hand holds or that it is empty, so a pick changes nothing the task set can "
            "name and a place has no precondition it could state (cabto import pddl adds its own)",
            f"holding: {{args: [{arm}object], role: holding}} and handempty: {{args: [{arm.rstrip(', ')}], "
            f"role: handempty}} (and handempty({arms[0] if arms else ''}) in init)"))
    nullary = [p.name for p in w.ts.predicates if p.arity == 0 and (r := w.preds.get(p.name)) and r.role == "handempty"]
    if w.ts.platform == Platform.DUAL_ARM and nullary:
        w.questions.append(Question(
            f"predicate {nullary[0]}", f"predicates.{nullary[0]}",
            "it says a hand is empty without naming the arm, and there are two: it could never be observed",
            "args: [ARM_TYPE]  (the arm whose hand it is, with each atom naming it)"))
    if w.ts.platform == Platform.DUAL_ARM and len(arms) != 2:
        cands = [o.name for o in w.ts.objects if o.name not in arms][:2]
        w.questions.append(Question(
            "the arms", "objects", f"the dual-arm platform needs two arm objects, but the reading found "
            f"{len(arms)} ({', '.join(arms) or 'none'}): no predicate is read as holding or as a hand being empty",
            f"kind: arm (on each arm object{', e.g. ' + cands[0] if cands else ''})"))


def _guess_line(w: Evidence, p) -> str:
    """The ``role:`` line to add, with the other values it may take."""
    unverified = "; none if no sensor can tell it (its effects then go unverified)"
    if p.arity > 2:
        return ("role: none  (no role relates three things: no sensor can tell it, its effects go unverified; or "
                "state it with predicates of one or two arguments)")
    if p.arity == 2:
        return "role: {on: [thing, support]}  (or {in: [thing, container]}, {holding: [arm, thing]}" + unverified + ")"
    if p.arity == 1:
        return ("role: open  (or closed, switchedon, switchedoff, full, halffull, empty, clear, holding, handempty, "
                "'not ...'" + unverified + ")")
    return "role: handempty  (or none" + unverified[len("; none"):] + ")"
