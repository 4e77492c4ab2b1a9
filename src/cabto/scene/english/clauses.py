"""The constructions a one-line meaning uses: a state of one thing, the one gripper's hand, a
relation of two (see :func:`read_clause`)."""

from __future__ import annotations

import re
from collections.abc import Sequence

from cabto.scene import lexicon as L
from cabto.scene.english.words import (NEGATABLE, Clause, Cue, Negation, is_verb, lemmas, mention_positions, order_of,
                                       tokens)


def read_clause(text: str, arity: int, mentions: Sequence[Sequence[str]] = (),
                arm_args: Sequence[bool] = ()) -> Cue | None:
    """The cue of a predicate's meaning (or its name read as words), or None when it says nothing
    the reader knows. ``mentions[i]``: the words that name argument ``i``; ``arm_args[i]``: whether
    argument ``i`` is an arm (the atoms' structure says so: it holds things in another predicate)."""
    text = re.sub(r"\([^)]*\)", " ", text)  # an aside: "(a robot stands at its table)"
    # clauses apart: the first that says something ("the lectern is its station; the servo works
    # at it"); a trailing aside after a comma is read only if the main clause says nothing
    parts = [p for p in re.split(r"[;:]", text) if p.strip()]
    if len(parts) > 1:
        cues = [cue for part in parts if (cue := read_clause(part, arity, mentions, arm_args)) is not None
                and (cue.role or cue.ability)]
        return max(cues, key=lambda cue: cue.strength) if cues else None  # the first of the clearest
    if "," in text:
        head = text.split(",")[0]
        cue = read_clause(head, arity, mentions, arm_args)
        if cue is not None and cue.role:
            return cue
        text = text.replace(",", " ")
    toks = tokens(text)
    # what follows "so that", "because", "which"... no longer says the subject's state; nor what
    # follows a second clause's "and"/"but" when the first one said something ("on and coming to the boil")
    cut = next((i for i, t in enumerate(toks) if i > 0 and t.text in L.CLAUSE_BREAKS
                and not (t.text == "where" and toks[i - 1].text in ("is", "are"))), len(toks))
    toks = toks[:cut]
    if not toks:
        return None
    c = Clause(toks)
    where = next((i for i, t in enumerate(toks) if t.text == "where" and i and toks[i - 1].text in ("is", "are")), -1)
    if where >= 0 and arity == 2:  # "the counter is where the loaf lies": the subject is the support
        inner = read_clause(" ".join(t.text for t in toks[where + 1:]), 2, (), ())
        rest = Clause(toks[where + 1:])
        role = inner.role if inner is not None and inner.role in ("on", "in") else \
            "on" if rest.has(L.REST_VERBS - {"be"}) else None
        if role is not None:
            if (inner is None or inner.strength < 2) and Clause(toks[:where]).has(L.BOX_WORDS):
                role = "in"  # "the locker is where the parcel is stowed"
            pos = mention_positions(toks, mentions) if mentions else []
            order = order_of(pos, where)
            return Cue(role, Clause(toks).has(L.NEGATORS), "ground", order, 2 if order else 1,
                       f"'is where ... {inner.why if inner else 'lies'}'")
    if arity == 1 and (c.phrase(L.FULL_PHRASES) >= 0 and not c.has({"half", "partly"})):
        return Cue("full", Negation(c).negated and not c.has({"room", "space", "drop"}), why="filled to the top")
    modal = _modal(c)
    if modal >= 0:
        rest = " ".join(t.text for t in toks[modal + 1:])
        inner = read_clause(rest, arity, mentions, arm_args) if rest else None
        return Cue(None, why=f"says what can or must be ('{toks[modal].text}'), not what is",
                   ability=inner.role if inner else None)
    if arity == 1 and _identity(c):
        return Cue(None, why="says what the thing is, not a state of it")
    pos = mention_positions(toks, mentions) if mentions else []
    neg = Negation(c)
    if arity > 2:
        return None  # no role relates three things
    reader = (_nullary, _unary, _binary)[arity]
    return reader(c, pos, neg, arm_args)


def _modal(c: Clause) -> int:
    for i, t in enumerate(c.toks):
        if t.is_(L.MODALS) and t.text not in ("fit",):
            return i
        if t.text == "fit" and c.nxt(i) in ("for", "to"):
            return i
        after = next((x.text for x in c.toks[i + 1:] if x.text not in ("only", "not", "never", "also", "just",
                                                                        "easily", "still", "always", "safely")), "")
        if t.text in L.CAN and after and (is_verb(after) or after == "be") and after not in ("has", "have", "is", "been"):
            return i
        if t.text == "to" and i and c.toks[i - 1].text in ("able", "enough", "ready", "about", "ought", "meant",
                                                            "supposed", "going", "want", "wants"):
            return i
    return -1


def _identity(c: Clause) -> bool:
    """ "the square is a dark square", "the oven is the one used for baking", "is made of gold" """
    for i, t in enumerate(c.toks):
        if t.text in ("is", "are") and c.nxt(i) in ("a", "an", "the") and not c.has(L.FREE_HAND_WORDS | L.EMPTY_WORDS
                                                                                  | L.FULL_WORDS | L.HALF_WORDS
                                                                                  | L.CLEAR_WORDS):
            return True
    return c.has(L.IDENTITY_WORDS) and not c.has(L.ON_PREPS | L.IN_PREPS | L.HALF_WORDS | L.FULL_WORDS)


# -- no arguments: the one gripper ------------------------------------------------------------------

def _nullary(c: Clause, pos, neg: Negation, arm_args) -> Cue | None:
    hand = c.has(L.HAND_WORDS)
    grasp = c.find(L.GRASP_VERBS - {"have", "take", "bear"})
    free = c.find(L.FREE_HAND_WORDS)
    release = c.find(L.RELEASE_WORDS - {"put", "free", "empty"})
    if (grasp >= 0 or c.has({"have", "in", "inside", "load"})) and neg.none:
        return Cue("handempty", neg.negated, why="holds nothing")
    if release >= 0 and (hand or c.has({"go", "of"})):
        return Cue("handempty", neg.negated, why=f"'{c.toks[release].text}' what it held")
    if hand and free >= 0:
        return Cue("handempty", neg.negated, why=f"the hand is '{c.toks[free].text}'")
    if hand and grasp >= 0:  # "the gripper holds something" / "is not holding anything"
        return Cue("handempty", not neg.negated, why=f"whether the hand '{c.toks[grasp].text}' something")
    if free >= 0 and c.toks[free].text in ("empty", "free", "idle", "unladen", "emptyhanded"):
        return Cue("handempty", neg.negated, strength=1, why=f"'{c.toks[free].text}', of nothing but the hand")
    return None


# -- one argument: a state of it -----------------------------------------------------------------------

def _switch(c: Clause) -> tuple[str, int, str] | None:
    """(role, strength, why) when the clause says switched on or off."""
    for i, t in enumerate(c.toks):
        if t.text in ("on", "off", "down", "up"):
            prev = c.toks[i - 1] if i else None
            after = [a for a in c.toks[i + 1:] if a.text not in L.SKIP]
            switched = prev is not None and prev.is_(L.SWITCH_VERBS)
            if t.text in ("down", "up") and not (switched and prev.text not in ("set", "put", "light")):
                continue
            if t.text == "up" and prev is not None and prev.is_({"light", "fire", "start", "power", "boot"}):
                return "switchedon", 2, f"'{prev.text} up'"
            if switched or (t.text in ("on", "off") and (not after or after[0].text in ("and", "but"))):
                if prev is not None and prev.is_(L.CLOSING_MOVES | {"back", "put", "replace"}) and \
                        c.has(L.LID_WORDS) and t.text == "on":
                    return None  # "the lid has been put back on": a lid, not a switch
                on = t.text in ("on", "up")
                return ("switchedon" if on else "switchedoff"), 2, f"'{c.text(max(0, i - 1), 2)}'"
    if c.has({"power", "electricity", "current"}) and c.has({"no", "without", "cut", "lose", "lost"}):
        return "switchedoff", 2, "no power"
    off = c.find(L.OFF_STATE_WORDS)
    on = c.find(L.ON_STATE_WORDS)
    if off >= 0 and (on < 0 or off <= on):
        return "switchedoff", 2, f"'{c.toks[off].text}'"
    if on >= 0:
        return "switchedon", 2 if c.toks[on].text not in ("work", "function") else 1, f"'{c.toks[on].text}'"
    for t in c.toks:
        if t.negates and lemmas(t.negates) & (L.ON_STATE_WORDS | {"light", "power", "switch"}):
            return "switchedon", 2, f"'{t.text}'"  # "unpowered": negated by its prefix
    return None


def _lid(c: Clause) -> tuple[str, int, str] | None:
    """(role, strength, why) when the clause says open or closed."""
    lid = c.has(L.LID_WORDS | L.DRAWER_WORDS)
    o = c.find(L.OPEN_WORDS)
    s = c.find(L.CLOSED_WORDS)
    if o >= 0 and (s < 0 or o <= s):
        return "open", 2, f"'{c.toks[o].text}'"
    if s >= 0 and not (c.toks[s].text == "shut" and c.nxt(s) in ("down", "off")):
        return "closed", 2, f"'{c.toks[s].text}'"
    for i, t in enumerate(c.toks):
        nxt = c.nxt(i)
        if t.is_(L.LID_WORDS) and (nxt in ("up", "down", "off", "back") or c.toks[-1].text in ("up", "down")
                                   and i < len(c.toks) - 1):  # "lid up", "the lid stands propped up"
            end = nxt if nxt in ("up", "down", "off", "back") else c.toks[-1].text
            return ("closed" if end == "down" else "open"), 2, f"'{t.text} ... {end}'"
        if t.is_(L.OPENING_MOVES) and not t.is_({"push", "lower"}) and (nxt in L.OPENING_PARTICLES or lid):
            if t.is_({"slide", "swing", "draw", "pull"}) and nxt in ("in", "shut", "home", "to"):
                return "closed", 2, f"'{t.text} {nxt}'"
            return "open", 2, f"'{c.text(i, 2)}'"
        if t.is_(L.CLOSING_MOVES | {"put", "replace", "refit"}) and (nxt in L.CLOSING_PARTICLES or lid) and \
                not (nxt in L.OPENING_PARTICLES and nxt not in L.CLOSING_PARTICLES):
            far = [x.text for x in c.toks[i + 1:]]
            if t.is_({"push", "slide", "return"}) and "in" not in far and "home" not in far and not lid:
                continue
            return "closed", 2, f"'{c.text(i, 2)}'"
    words_ = [t for t in c.toks if t.text not in L.SKIP]
    if len(words_) == 2 and c.participle(c.toks.index(words_[1])):  # terse: "drawer retracted"-like clauses
        t = words_[1]
        if t.is_(L.OPENING_MOVES - {"lift", "raise", "throw", "pop"} | {"extend"}):
            return "open", 1, f"'{t.text}'"
        if t.is_(L.CLOSING_MOVES - {"drop", "press", "tuck", "return", "stow"} | {"retract"}):
            return "closed", 1, f"'{t.text}'"
    for t in c.toks:
        if t.negates and lemmas(t.negates) & (L.OPEN_WORDS | L.CLOSED_WORDS | NEGATABLE):
            if lemmas(t.negates) & (L.OPEN_WORDS | L.CLOSED_WORDS | {"lock", "latch", "seal", "lid", "bolt", "cork",
                                                                   "stopper", "fasten", "shut", "cap"}):
                return ("open" if lemmas(t.negates) & L.OPEN_WORDS else "closed"), 2, f"'{t.text}'"
    return None


def _level(c: Clause, neg: Negation) -> tuple[str, int, str] | None:
    """(role, strength, why) when the clause says a fill level."""
    half = c.find(L.HALF_WORDS)
    full = c.find(L.FULL_WORDS)
    if c.has({"neither"}) and c.has(L.EMPTY_WORDS) and full >= 0:
        return "halffull", 2, "neither empty nor full"
    if half >= 0:
        return "halffull", 2, f"'{c.toks[half].text}' full"
    for t in c.toks:  # "semifull", "halffilled", "demifull"
        for pre in L.HALF_PREFIXES:
            if t.text.startswith(pre) and len(t.text) > len(pre) + 2 and lemmas(t.text[len(pre):]) & (
                    L.FULL_WORDS | {"level", "fill"}):
                return "halffull", 2, f"'{t.text}'"
    if full >= 0 and not neg.none:
        if neg.negated and c.has({"some", "little", "bit"}):
            return "halffull", 1, "some, not full"  # (the negation is used up: see _unary)
        return "full", 2, f"'{c.toks[full].text}'"
    if c.phrase((("top", "up"), ("topped", "up"), ("all", "the", "way"), ("to", "the", "brim"))) >= 0 and \
            c.has({"fill", "top", "filled", "topped", "pour"}):
        return "full", 2, "filled to the top"
    return None


def _unary(c: Clause, pos, neg: Negation, arm_args) -> Cue | None:
    arm = bool(arm_args and arm_args[0]) or _subject_is_hand(c)
    grasp = c.find(L.GRASP_VERBS - {"have", "take", "bear", "raise", "lift", "pick"})
    negated = neg.negated
    if not (arm_args and arm_args[0]) and _in_hand(c) >= 0 and not neg.none:
        # "the gripper has the quire in its grasp": the argument is what the hand holds
        return Cue("holding", negated, why="in the hand")
    # the gripper as the subject and the argument as its object ("the gripper holds the jar") is a
    # grasp of the argument, not a state of the hand
    if arm and not (arm_args and arm_args[0]) and grasp >= 0 and not neg.none and (
            pos and pos[0] > grasp or any(t.text not in L.SKIP and not t.is_(L.HAND_WORDS) and t.text not in ("up", "on")
                                          for t in c.toks[grasp + 1:])):
        arm = False
    if arm:  # the hand of an arm: "the arm holds nothing", "the gripper is free", "is idle"
        free = c.find(L.FREE_HAND_WORDS | {"idle"})
        loose = next((t for t in c.toks if t.negates and lemmas(t.negates) & (L.GRASP_VERBS | {"clench", "encumber",
                                                                                          "burden", "load"})), None)
        if loose is not None:  # "the mitt is unclenched", "graspless"
            return Cue("handempty", not negated, why=f"'{loose.text}'")
        release = c.find(L.RELEASE_WORDS - {"put"})
        if (grasp >= 0 or c.has({"have", "in", "load", "inside"})) and neg.none:
            return Cue("handempty", negated, why="the arm holds nothing")
        if release >= 0 and c.toks[release].text not in ("free", "empty") and (c.has({"go", "of"}) or
                                                                                c.participle(release)):
            return Cue("handempty", negated, why=f"'{c.toks[release].text}' what it held")
        if free >= 0:
            return Cue("handempty", negated, why=f"the arm is '{c.toks[free].text}'")
        if grasp >= 0:
            return Cue("handempty", not negated, strength=1, why=f"whether the arm '{c.toks[grasp].text}' something")
    # being held by the one gripper: "the gripper holds the jar", "the jar is held", "in the hand"
    if grasp >= 0 and not neg.none and (c.has(L.HAND_WORDS) or c.passive(grasp) or c.participle(grasp)
                                        and grasp == len(c.toks) - 1 or _only_words(c, grasp)):
        if not (c.nxt(grasp) == "up" or c.has({"inside"})):
            return Cue("holding", negated, why=f"'{c.toks[grasp].text}' by the gripper")
    if _in_hand(c) >= 0:
        return Cue("holding", negated, why="in the hand")
    if grasp >= 0 and not neg.none and all(t.text in L.SKIP for i, t in enumerate(c.toks) if i != grasp):
        return Cue("holding", negated, why=f"'{c.toks[grasp].text}' (of the thing)")  # "IsHolding(x)"
    for t in c.toks:
        if t.negates and lemmas(t.negates) & {"hold", "grasp", "grip", "clasp"}:
            return Cue("holding", True, why=f"'{t.text}'")
    if c.phrase(L.EMPTY_PHRASES) >= 0 or neg.none and c.has(L.WITHOUT_WORDS - {"free", "without"}):
        return Cue("empty", negated, why="poured out, or bereft of what it held")
    lv = _level(c, neg)
    if lv:
        return Cue(lv[0], negated and lv[2] not in ("some, not full", "neither empty nor full"), strength=lv[1],
                   why=lv[2])
    sw = _switch(c)
    lid = _lid(c)
    vacancy = _vacancy(c, neg) if not (lid and c.has(L.LID_WORDS)) else None
    if vacancy and not (sw and sw[2] == "no power"):
        return vacancy
    if lid and (not sw or lid[1] >= sw[1]):  # "no door of it is left open": the quantifier negates
        return Cue(lid[0], negated != neg.none, strength=lid[1], why=lid[2])
    if sw:
        return Cue(sw[0], negated, strength=sw[1], why=sw[2])
    if c.phrase((("in", "use"),)) >= 0:
        return Cue("empty", not negated, strength=1, why="'in use' (not empty)")
    occ = c.find(L.OCCUPIED_WORDS)
    if occ >= 0:
        return Cue("empty", not negated, why=f"'{c.toks[occ].text}' (not empty)")
    for t in c.toks:  # the prefix is the reading here, not a negation of it ("unburied" is clear)
        if t.negates and lemmas(t.negates) & (L.FULL_WORDS | L.OCCUPIED_WORDS | {"fill", "load", "occupy"}):
            return Cue("empty", not negated, why=f"'{t.text}'")
        if t.negates and lemmas(t.negates) & ({"cover", "obstruct", "stack", "block", "burden"}
                                              | L.GROUND_PASSIVE_VERBS):
            return Cue("clear", not negated, why=f"'{t.text}'")
    top = c.has({"top", "upper", "above"})
    clear = c.find(L.CLEAR_WORDS)
    empty = c.find(L.EMPTY_WORDS)
    if clear >= 0 and (c.toks[clear].text in ("clear", "unobstructed", "uncovered", "unstacked", "exposed", "uppermost",
                                              "topmost", "uncluttered") or top):
        return Cue("clear", negated, strength=1 if not top else 2, why=f"'{c.toks[clear].text}'" + (" on top" if top else ""))
    if empty >= 0:
        weak = c.toks[empty].text in ("free", "clear", "available", "clean", "blank")
        return Cue("empty", negated, strength=1 if weak else 2, why=f"'{c.toks[empty].text}'")
    return None


def _only_words(c: Clause, i: int) -> bool:
    """Whether the clause is just a participle and its subject ("skein carried", "grasped")."""
    return c.participle(i) and all(t.text in L.SKIP for t in c.toks[i + 1:])


def _vacancy(c: Clause, neg: Negation) -> Cue | None:
    """ "nothing stands on it", "has nothing in it", "holds no water", "something sits on top of it",
    "free of anything stacked upon it": empty, or clear when it speaks of its top."""
    verb = c.find(L.ON_PREPS | L.IN_PREPS | L.REST_VERBS | L.CONTAIN_VERBS | L.SUPPORT_VERBS | L.GRASP_VERBS
                  | L.GROUND_PASSIVE_VERBS | L.UNDER_PREPS | {"have"})
    if verb < 0 or not (neg.none or neg.some):
        return None
    if c.toks[verb].text in ("on", "off") and c.has(L.SWITCH_VERBS - {"put", "set"}):
        return None
    top = c.has({"top", "atop", "upon", "above", "stack", "pile", "cover", "upper", "crown", "surmount"})
    inside = c.has(L.IN_PREPS | L.CONTAIN_VERBS - {"cover"}) or c.has(L.LIQUID_WORDS)
    # "no tile rests on this tile": a thing of its own kind on it, the blocks world's clear
    named = [c.toks[i + 1].text for i, t in enumerate(c.toks[:-1]) if t.text in ("no", "other", "another")]
    kin = any(n == t.text for n in named for t in c.toks[c.toks.index(next(x for x in c.toks if x.text == n)) + 1:])
    role = "clear" if (top or kin) and not inside else "empty"
    return Cue(role, neg.negated if neg.none else not neg.negated,
               why=f"{'nothing' if neg.none else 'something'} {c.toks[verb].text} it")


def _subject_is_hand(c: Clause) -> bool:
    """Whether the clause's first noun is a hand or an arm ("the gripper is free")."""
    for t in c.toks:
        if t.text in L.SKIP or t.text in L.NEGATORS:
            continue
        return t.is_(L.HAND_WORDS | L.ROBOT_NAMES)
    return False


def _in_hand(c: Clause) -> int:
    """Where "in the gripper", "in its jaws", "in hand", "between the fingers" begins (else -1)."""
    for i, t in enumerate(c.toks):
        if t.text in ("in", "inside", "within", "between", "into") and any(
                x.is_(L.GRIP_NOUNS) for x in c.toks[i + 1:i + 4]):
            return i
    return -1


# -- two arguments: a relation ---------------------------------------------------------------------------

def _binary(c: Clause, pos, neg: Negation, arm_args) -> Cue | None:
    verb = _main_verb(c, pos)
    order = order_of(pos, verb if verb >= 0 else len(c.toks))
    arms = bool(arm_args and any(arm_args)) or c.has(L.HAND_WORDS)
    negated = neg.negated != neg.none  # "the box contains no pen": the relation does not hold
    first = next((t for t in c.toks if t.text not in L.SKIP), None)
    both = len(pos) == 2 and min(pos) >= 0
    verb_between = both and any(t.is_(L.REST_VERBS | {"is", "are"}) for t in c.toks[min(pos) + 1:max(pos)])
    if first is not None and first.text in L.ON_PREPS | L.IN_PREPS and order is not None and verb_between:
        # "on the table lies the pen", "in the hand's grasp is the cup": the clause names
        # where first, then what
        hand = _in_hand(c) == 0
        role = "holding" if hand else "on" if first.text in L.ON_PREPS else "in"
        return Cue(role, negated, "holder" if hand else "ground", order, 2, f"'{first.text} ... is' (where first)")
    ground = c.phrase(L.GROUND_PHRASES)
    if ground >= 0:  # "the tansu's top is home to the bonsai"
        return Cue("in" if _ground_is_container(c, pos) else "on", negated, "ground", order_of(pos, ground), 2,
                   f"'{c.text(ground, 2)}'")

    def cue(role, subject, why, strength=2):
        return Cue(role, negated, subject, order, strength, why)

    has = _has_on_it(c, pos, order, negated)
    if has is not None:
        return has
    hand = _in_hand(c)
    if hand >= 0 and (arms or c.has(L.GRIP_NOUNS)):  # "the jar is in the claw's jaws"; "the claw has the jar in its grip"
        have = c.find({"have", "keep"} | L.GRASP_VERBS, 0, hand)
        return cue("holding", "holder" if have >= 0 else "held", "in the hand")
    ground_noun = _ground_is_container(c, pos)
    if verb < 0:
        return _by_preposition(c, pos, order, arms, negated, ground_noun)
    v = c.toks[verb]
    passive = c.passive(verb)
    after = verb + 1
    prep_after = c.find(L.ON_PREPS | L.IN_PREPS | L.UNDER_PREPS, after, after + 3)
    direct = prep_after == after or (prep_after == after + 1 and c.toks[after].text in ("down", "up", "away", "back",
                                                                                        "safely", "neatly", "up"))
    if v.is_(L.GROUND_PASSIVE_VERBS) and (c.nxt(verb) == "by" or c.find({"by"}, after, after + 3) >= 0):
        # "the mat is covered by the kettle", "the square is occupied by the pawn"
        return cue("in" if ground_noun else "on", "ground", f"'{v.text} by'")
    if v.is_(L.GRASP_VERBS) and (arms or v.is_({"grasp", "grip", "clutch", "grab", "pinch", "clasp", "wield",
                                                "seize", "clench", "nip", "tote"})) and not (
            c.nxt(verb) == "up" and not arms):
        held_first = passive or c.find({"by"}, after, after + 2) >= 0
        return cue("holding", "held" if held_first else "holder", f"'{v.text}'" + (" by" if held_first else ""))
    if v.is_(L.SUPPORT_VERBS) and arms and passive:  # "the bowl is supported by the hand"
        return cue("holding", "held", f"'{v.text}' by the hand")
    inside_after = c.find(L.INSIDE_WORDS, after) >= 0
    on_after = c.find(L.ON_PREPS | L.TOP_WORDS, after) >= 0
    if v.is_(L.CONTAIN_VERBS | L.SUPPORT_VERBS | L.GRASP_VERBS | L.REST_VERBS):
        if passive or direct:  # "is kept in", "housed in", "is supported by", "is set down on"
            inside = c.find(L.IN_PREPS, after, after + 3)
            if inside >= 0 and c.nxt(inside) in ("front", "place", "line", "turn"):
                inside = -1  # "positioned in front of the bureau"
            if v.is_(L.CONTAIN_VERBS - L.REST_VERBS) and not c.has(L.ON_PREPS) or inside >= 0:
                return cue("in", "figure", f"'{v.text} in'")
            if c.find(L.UNDER_PREPS, after, after + 3) >= 0:
                return cue("on", "ground", f"'{v.text} under'")
            if v.is_(L.SUPPORT_VERBS - L.REST_VERBS) or c.find(L.ON_PREPS, after, after + 3) >= 0 or \
                    c.phrase(L.ON_PHRASES) >= 0:
                return cue("on", "figure", f"'{v.text} on'")
            return cue("in" if ground_noun else "on", "figure", f"'{v.text}'", 1)
        if v.is_(L.REST_VERBS) and not v.is_(L.SUPPORT_VERBS | L.CONTAIN_VERBS):
            return _by_preposition(c, pos, order, arms, negated, ground_noun, v.text)
        # active, the object after the verb: the subject supports or contains it
        if inside_after or v.is_(L.CONTAIN_VERBS - {"hold", "keep", "store", "cover", "stow", "lock"}) and not on_after:
            return cue("in", "ground", f"'{v.text}'")
        if on_after or v.is_(L.SUPPORT_VERBS - {"hold", "carry"}):
            return cue("on", "ground", f"'{v.text}'")
        return cue("in" if ground_noun else "on", "ground", f"'{v.text}'", 1)
    return _by_preposition(c, pos, order, arms, negated, ground_noun)


def _by_preposition(c: Clause, pos, order, arms, negated, ground_noun, verb: str = "") -> Cue | None:
    """A relation said by its preposition: "X on Y", "X in Y", "Y under X", "has X on it", "X at Y"."""
    def cue(role, subject, why, strength=2, at=None):
        # the subject is what the clause names before its relation word ("the casket" after
        # "inside" is not the subject of "the ring is nestled inside the casket")
        o = order_of(pos, at) if at is not None else order
        return Cue(role, negated, subject, o, strength, why)

    has = _has_on_it(c, pos, order, negated)
    if has is not None:
        return has
    under = c.find(L.UNDER_PREPS)
    onp = max(c.find(L.ON_PREPS), c.phrase(L.ON_PHRASES))
    inp = c.find(L.IN_PREPS)
    if inp >= 0 and c.nxt(inp) in ("front", "place", "use", "order", "turn", "line"):
        inp = -1
    found = [(i, r) for i, r in ((under, "under"), (onp, "on"), (inp, "in")) if i >= 0]
    if found:
        i, r = min(found)
        how = f"'{verb + ' ' if verb else ''}{c.toks[i].text}'"
        if r == "under":
            return cue("on", "ground", how, at=i)
        return cue(r, "figure", how, at=i)
    near = c.find(L.NEAR_PREPS | L.AT_PREPS)
    if near >= 0 and (arms or c.has(L.ROBOT_NAMES)):
        return cue("on", "figure", f"'{c.toks[near].text}' (where an arm stands)", at=near)
    beside = c.find(L.BESIDE_WORDS)
    if beside >= 0:  # two things side by side: "the cup stands next to the kettle"
        return cue("beside", "figure", f"'{c.toks[beside].text}' (side by side)", at=beside)
    at = c.find(L.AT_PREPS)
    if at >= 0:
        return cue("on", "figure", f"'{c.toks[at].text}'", 1, at=at)
    if verb and arms:
        return cue("on", "figure", f"'{verb}' (where an arm works)", 1)
    if c.has({"serve", "work", "attend", "tend", "man", "operate", "station", "post", "base"}) and arms:
        return cue("on", "figure", "where an arm works", 1)
    return None


def _has_on_it(c: Clause, pos, order, negated) -> Cue | None:
    """ "the stage has a puppet standing on it", "the crate has a melon packed within", "a tray with a
    cup on top": the subject is the support or container."""
    have = c.find({"have", "with"})
    if have < 0 or c.nxt(have) in ("been", "being", "got"):
        return None
    if not (c.toks[-1].text in ("it", "top", "them", "inside", "within") or c.find(L.ON_PREPS | L.IN_PREPS, have) >= 0):
        return None
    # the subject is what the clause names before "has"; with no argument named at all, the
    # clause's first noun, taken to be the first argument
    first = min([p for p in pos if p >= 0], default=0 if any(
        t.text not in L.SKIP for t in c.toks[:have]) else len(c.toks))
    if first >= have or _in_hand(c) >= 0:
        return None
    inside = c.find(L.IN_PREPS, have) >= 0 or c.toks[-1].text in ("inside", "within")
    role = "in" if inside else "on"
    return Cue(role, negated, "ground", order, 2 if order else 1, f"'{c.toks[have].text} ... {role} it'")


def _ground_is_container(c: Clause, pos) -> bool:
    """Whether the clause calls the support a container (a chest, a drawer): "on" or "in" for
    verbs that say neither ("the chest is occupied by the blanket")."""
    boxes = L.BOX_WORDS - {"tray", "dish", "bowl", "vessel"}
    return c.has(boxes) or any(t.text.endswith(b) and len(t.text) >= len(b) + 3 for t in c.toks for b in boxes
                               if len(b) >= 3)  # "nestbox", "breadbin"


def _main_verb(c: Clause, pos) -> int:
    """The clause's main verb: the first word after the subject's mention with a lemma in one of
    the lexicon's verb lists (else the first such word anywhere, else -1)."""
    start = min([p for p in pos if p >= 0], default=-1) + 1
    verbs = L.GRASP_VERBS | L.SUPPORT_VERBS | L.CONTAIN_VERBS | L.REST_VERBS | L.GROUND_PASSIVE_VERBS
    mentioned = {p for p in pos if p >= 0}
    preps = L.ON_PREPS | L.IN_PREPS | L.UNDER_PREPS
    for i in list(range(start, len(c.toks))) + list(range(0, start)):
        t = c.toks[i]
        if i >= start and t.text in preps:
            return -1  # "X is inside the cold-store drawer": a preposition before any verb says it
        if i in mentioned or t.text in L.SKIP or t.text in ("be", "have", "has", "had"):
            continue
        if t.is_(verbs - {"be", "have"}) and not (t.text == "top" and c.prev(i) == "on"):
            return i
    return -1
