"""The rules that read each predicate: declarations, words, then the structure of the atoms."""

from __future__ import annotations

from dataclasses import replace
from collections.abc import Callable

from cabto.scene.english import COMPLEMENT, Cue, read_clause, split_name
from cabto.scene.kind import Kind
from cabto.scene.reading.evidence import (Evidence, arm_objects, declared_order, functional, level_types, mentions,
                                         moves_along, trade)
from cabto.scene.reading.model import PARTS, Confidence, PredicateReading, roles_of_arity


def _cue(w: Evidence, pred, arm_types: set[str]) -> tuple[Cue | None, str]:
    """The words' cue for ``pred``: its meaning's, else its name's (read as words)."""
    names = mentions(w, pred)
    arms = [bool(set(w.ts.types.ancestors(p.type)) & arm_types) for p in pred.params]
    cue = read_clause(pred.meaning, pred.arity, names, arms) if pred.meaning else None
    if cue is not None and (cue.role is not None or cue.ability):
        return cue, "its meaning"
    by_name = read_clause(split_name(pred.name), pred.arity, names, arms)
    if by_name is not None and (by_name.role is not None or by_name.ability):
        return by_name, "its name"
    return cue, "its meaning"


def rule_declared_roles(w: Evidence) -> None:
    """A predicate's declared ``role:`` wins over every reader; where it names the role but not
    which argument is which (``role: on``), the words and the atoms say that."""
    for name, r in w.declared_roles.items():
        cue = w.cues.get(name)
        pred = next(p for p in w.ts.predicates if p.name == name)
        if r.role in PARTS and pred.arity == 2 and not r.order_declared and cue is not None and cue.subject:
            r = replace(r, support_first=cue.first_arg_is() in ("ground", "held"))
        w.preds[name] = r


def rule_words(w: Evidence) -> None:
    """Each predicate's meaning, else its name read as words, proposes a role, a polarity and which
    argument is which; read twice, the second time knowing which types hold things (the arms)."""
    w.preds.update(w.declared_roles)  # a declared holding predicate already says who the arms are
    arm_types: set[str] = {o.type for o in w.ts.objects if w.declared_kinds.get(o.name) == Kind.ARM}
    arm_types |= w.holder_types()
    for _ in range(2):  # the second time knowing the arms
        for pred in w.ts.predicates:
            cue, where = _cue(w, pred, arm_types)
            w.cues[pred.name] = cue
            if pred.name in w.declared_roles:
                continue
            if cue is None or (cue.role is None and not cue.ability):
                w.preds[pred.name] = PredicateReading(pred.name, None, evidence=(f"{where} names no role",))
                continue
            if cue.role is None:
                w.preds[pred.name] = PredicateReading(pred.name, None, confidence=Confidence.LIKELY,
                                                      evidence=(f"{where} {cue.why}",), ability=cue.ability)
                continue
            role = cue.role
            if role not in roles_of_arity(pred.arity):
                w.preds[pred.name] = PredicateReading(pred.name, None, evidence=(
                    f"{where} reads as {role}, which a predicate of {pred.arity} argument(s) cannot be",))
                continue
            first = cue.first_arg_is() if pred.arity == 2 else None
            support_first = first in ("ground", "held")
            conf = Confidence.LIKELY if cue.strength >= 2 else Confidence.GUESS
            order = ""
            if role in PARTS and pred.arity == 2:
                order = (" (the support or the thing held first)" if support_first else "") + (
                    "" if cue.arg_order else " (the arguments taken in the order written)")
            w.preds[pred.name] = PredicateReading(pred.name, role, support_first, cue.negated, conf,
                                                  (f"{where}: {cue.why}{order}",),
                                                  order_written=role in PARTS and not cue.arg_order)
        arm_types |= w.holder_types()


def rule_structure_order(w: Evidence) -> None:
    """A relation's functional argument is what rests: a thing stands on one support in every
    state the task set states, while a support may bear many. Where the atoms show it (and no
    argument is an arm, or a declared kind says otherwise), it decides the order; a declared kind
    of either argument decides it too (a place is never what rests on an item)."""
    arms = arm_objects(w)
    for pred in w.ts.predicates:
        r = w.preds.get(pred.name)
        if pred.arity != 2 or r is None or r.order_declared or r.role not in ("on", "in"):
            continue
        atoms = [st for st in w.states]
        first_multi = second_multi = False
        for st in atoms:
            by0: dict[str, set[str]] = {}
            by1: dict[str, set[str]] = {}
            for a in st:
                if a.predicate == pred.name and len(a.args) == 2:
                    by0.setdefault(a.args[0], set()).add(a.args[1])
                    by1.setdefault(a.args[1], set()).add(a.args[0])
            first_multi |= any(len(v) > 1 for v in by0.values())
            second_multi |= any(len(v) > 1 for v in by1.values())
        args0 = {a.args[0] for st in atoms for a in st if a.predicate == pred.name and len(a.args) == 2}
        args1 = {a.args[1] for st in atoms for a in st if a.predicate == pred.name and len(a.args) == 2}
        declared = declared_order(w, args0, args1)
        if declared is not None:
            w.preds[pred.name] = replace(r, support_first=declared, confidence=Confidence.SURE, evidence=r.evidence + (
                "the declared kinds of its arguments say which is the support",))
            continue
        if args0 & arms or args1 & arms:
            # an arm standing at its tables and fixtures: the arm is what stands
            arm_second = bool(args1 & arms) and not args0 & arms
            w.preds[pred.name] = replace(r, support_first=arm_second, confidence=max(r.confidence, Confidence.SURE),
                                         evidence=r.evidence + (f"its {'second' if arm_second else 'first'} arguments "
                                                                "are the arms, which stand at the others",))
            continue
        structural = True if first_multi and not second_multi else False if second_multi and not first_multi else None
        if structural is None:
            structural = _order_by_what_moves(w, pred.name, args0, args1)
            if structural is not None and structural == r.support_first:
                w.preds[pred.name] = replace(r, confidence=max(r.confidence, Confidence.SURE), evidence=r.evidence + (
                    "the atoms agree (what rests is held elsewhere, or where it rests opens or switches)",))
            elif structural is not None and r.order_written and not r.declared:
                w.preds[pred.name] = replace(r, support_first=structural, order_written=False, evidence=r.evidence + (
                    "but what rests is held elsewhere, and where it rests never is: "
                    + ("the support comes first" if structural else "what rests comes first"),))
            continue
        if structural == r.support_first:
            w.preds[pred.name] = replace(r, confidence=max(r.confidence, Confidence.SURE), evidence=r.evidence + (
                "the atoms agree (one support for each thing, in every state)",))
        elif not moves_along(w, pred.name, 1 if structural else 0):
            continue  # the would-be things never move: the atoms are no better than the words
        else:
            w.preds[pred.name] = replace(r, support_first=structural, confidence=max(
                Confidence.LIKELY, r.confidence if r.declared else Confidence.GUESS), evidence=r.evidence + (
                f"but in the atoms each {'second' if structural else 'first'} argument rests on one "
                f"{'first' if structural else 'second'} argument while one bears several: "
                f"{'the support comes first' if structural else 'what rests comes first'}",))


def _order_by_what_moves(w: Evidence, name: str, args0: set[str], args1: set[str]) -> bool | None:
    """Which argument of relation ``name`` rests, from the other predicates: what rests is held in
    some atom, where it rests is opened, closed or switched (a chest) and never held. True: the
    support first; None when they tell nothing or both ways."""
    held = {a.args[-1] if not (p := w.preds[a.predicate]).support_first else a.args[0]
            for st in w.states for a in st if a.predicate != name and a.args
            and (p := w.preds.get(a.predicate)) is not None and p.role == "holding" and not p.negated}
    fixed = w.said_of(("open", "closed", "switchedon", "switchedoff"))
    normal = bool(args0 & held) and not args1 & held or bool(args1 & fixed) and not args0 & fixed
    backwards = bool(args1 & held) and not args0 & held or bool(args0 & fixed) and not args1 & fixed
    return None if normal == backwards else backwards


def rule_holding_order(w: Evidence) -> None:
    """A holding relation names the arm where its argument's objects are arms by other evidence
    (an empty-hand predicate is said of them, or their kind is declared): that decides its order."""
    hands = {o.name for o in w.ts.objects if w.declared_kinds.get(o.name) == Kind.ARM}
    for p in w.ts.predicates:
        r = w.preds.get(p.name)
        if r and r.role == "handempty" and p.arity == 1:
            hands |= set(w.objects_of(p.params[0].type))
    for pred in w.ts.predicates:
        r = w.preds.get(pred.name)
        if pred.arity != 2 or r is None or r.order_declared or r.role != "holding":
            continue
        objs = [set(w.objects_of(q.type)) for q in pred.params]
        for i in (0, 1):
            if objs[i] and objs[i] <= hands and not objs[1 - i] <= hands:
                first = i == 1  # the thing held first
                why = "its first argument's objects are the arms (their hands are said to be empty)" if i == 0 else \
                    "its second argument's objects are the arms: the thing held comes first"
                sure = max(r.confidence, Confidence.SURE) if first == r.support_first else Confidence.LIKELY
                w.preds[pred.name] = replace(r, support_first=first, confidence=sure, evidence=r.evidence + (why,))


def rule_structure_roles(w: Evidence) -> None:
    """A relation no word reads is read from the atoms: between an arm and a thing it is holding;
    where the goals move things along it, one support each, standing on (lying in, where the
    supports open and close or things are said to be in them)."""
    arms = arm_objects(w)
    opened = w.said_of(("open", "closed"))
    for pred in w.ts.predicates:
        r = w.preds.get(pred.name)
        if pred.arity != 2 or r is None or r.role is not None or r.ability or r.declared:
            continue
        in_goal = any(a.predicate == pred.name for _, g in w.ts.goals for a in g)
        pairs = [a.args for st in w.states for a in st if a.predicate == pred.name and len(a.args) == 2]
        if not pairs:
            continue
        a0 = {x for x, _ in pairs}
        a1 = {y for _, y in pairs}
        # between the arms and things nothing else rests on or in (where an arm stands is no holding),
        # and only where no predicate is read as holding already
        grounds = {y for _, role, _, y in w.placements() if role in ("on", "in")}
        holding = any(p.role == "holding" for p in w.preds.values())
        if a0 <= arms and not a1 & (arms | grounds) and in_goal and not holding:
            w.preds[pred.name] = replace(r, role="holding", confidence=Confidence.LIKELY, evidence=r.evidence + (
                "its first arguments are the arms and its second things: holding",))
            continue
        if a1 <= arms and not a0 & (arms | grounds) and in_goal and not holding:
            w.preds[pred.name] = replace(r, role="holding", support_first=True, confidence=Confidence.LIKELY,
                                         evidence=r.evidence + ("its second arguments are the arms: holding",))
            continue
        if not in_goal or a0 & arms or a1 & arms:
            continue
        which = functional(w, pred.name)
        if which is None:
            continue
        supports = a0 if which == 1 else a1
        if not moves_along(w, pred.name, which):
            continue  # the goals move nothing along it: no sign it is where things rest
        containers = {y for _, role, _, y in w.placements() if role == "in"}
        inside = bool(supports & (opened | containers))
        role = "in" if inside else "on"
        w.preds[pred.name] = replace(r, role=role, support_first=which == 1, confidence=Confidence.LIKELY,
                                     evidence=r.evidence + (
            f"in the atoms each {'second' if which == 1 else 'first'} argument rests on one "
            f"{'first' if which == 1 else 'second'} argument and the goals move them: "
            + ("lying in (its supports open and close)" if inside else "standing on"),))


def rule_complements(w: Evidence) -> None:
    """Two one-argument predicates never said together of one object, one of them said of an
    object in the initial state and the other of it in a goal, are a complementary pair: where one
    is read as a state and the other is not, the other is its complement ("lid_lowered" beside an
    "open" "lid_raised" is closed); where both read as the same state, the one the words read as
    weaker is its complement."""
    unary = [p for p in w.ts.predicates if p.arity == 1]
    for _ in range(len(unary)):  # each pass reads a snapshot: the file's order decides nothing
        seen = dict(w.preds)
        for p in unary:
            _complement(w, p, unary, seen)
        if w.preds == seen:
            break


def _complement(w: Evidence, p, unary, seen: dict) -> None:
    r = seen.get(p.name)
    if r is None or r.declared:
        return
    partners = [(q.name, rq.effective) for q in unary if q.name != p.name
                and (rq := seen.get(q.name)) is not None and rq.effective in COMPLEMENT and trade(w, p.name, q.name)]
    roles = {COMPLEMENT[role] for _, role in partners}
    if r.role is None and len(roles) == 1 and not r.ability:
        role = roles.pop()
        names = ", ".join(n for n, _ in partners)
        w.preds[p.name] = replace(r, role=role, confidence=Confidence.LIKELY, evidence=r.evidence + (
            f"it trades places with {names} ({COMPLEMENT[role]}) between the initial state and the goals, "
            f"and is never said with it: {role}",))
    elif r.effective in COMPLEMENT and r.effective in {role for _, role in partners}:
        # both read as the same state: the weaker reading is the complement
        for qn, role in partners:
            rq = seen[qn]
            if rq.effective == r.effective and r.confidence < rq.confidence:
                w.preds[p.name] = replace(r, role=COMPLEMENT[role], negated=False, evidence=r.evidence + (
                    f"but {qn} says {role} more surely and trades places with it: {COMPLEMENT[role]}",))
                return


def rule_hand_states(w: Evidence) -> None:
    """"Empty" said of an arm, or with no argument beside a holding predicate, is the hand being
    empty; "clear" and "empty" said of a thing that rests on others are the blocks world's clear,
    and said of a spot, a container or a vessel, empty."""
    arms = arm_objects(w)
    arm_types = w.holder_types() | {o.type for o in w.ts.objects if o.name in arms}
    movers = {x for _, role, x, _ in w.placements() if role in ("on", "in", "holding")}
    supports = {y for _, role, _, y in w.placements() if role in ("on", "in")}
    for p in w.ts.predicates:
        r = w.preds.get(p.name)
        if r is None or r.declared:
            continue
        if r.role in ("empty", "clear") and (p.arity == 0 or p.arity == 1 and p.params[0].type in arm_types):
            w.preds[p.name] = replace(r, role="handempty", evidence=r.evidence + ("said of the hand: the hand is empty",))
        elif r.role in ("empty", "clear") and p.arity == 1:
            said = {a.args[0] for st in w.states for a in st if a.predicate == p.name and a.args}
            vessels = w.said_of(("full", "halffull")) | {o for t in level_types(w) for o in w.objects_of(t)}
            stack = said & movers & supports
            if r.role == "empty" and stack and not said & vessels and not (said & (supports - movers)):
                w.preds[p.name] = replace(r, role="clear", evidence=r.evidence + (
                    "said of things that themselves rest on others: clear",))
            elif r.role == "clear" and said and not said & movers and said <= supports:
                w.preds[p.name] = replace(r, role="empty", evidence=r.evidence + (
                    "said of supports that never move: empty",))


def rule_static(w: Evidence) -> None:
    """A predicate with no role that only the initial state uses is a scene constant: it holds
    exactly as the initial state says (``CanGrasp``, ``BigBoxNeedsTwoArms``)."""
    in_goals = {a.predicate for _, g in w.ts.goals for a in g}
    for p in w.ts.predicates:
        r = w.preds.get(p.name)
        if r is not None and r.role is None and p.name not in in_goals and not r.declared:
            w.preds[p.name] = replace(r, confidence=max(r.confidence, Confidence.LIKELY), evidence=r.evidence + (
                "only the initial state uses it: a scene constant",))


PREDICATE_RULES: tuple[Callable[[Evidence], None], ...] = (
    rule_words, rule_declared_roles, rule_holding_order, rule_structure_order, rule_structure_roles, rule_complements,
    rule_hand_states, rule_static)
