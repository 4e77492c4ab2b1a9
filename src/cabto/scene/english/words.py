"""Words, lemmas and clauses: what the English reader looks up (its constructions are in
:mod:`cabto.scene.english.clauses`)."""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from collections.abc import Sequence

from cabto.scene import lexicon as L

#: The physical roles a predicate can have.
ROLES = ("on", "in", "holding", "handempty", "clear", "empty", "full", "halffull", "open", "closed",
         "switchedon", "switchedoff", "beside")
#: Roles that are the exact opposite of each other: "not open" is read as closed.
COMPLEMENT = {"open": "closed", "closed": "open", "switchedon": "switchedoff", "switchedoff": "switchedon"}
#: What the first argument of a relation is, given what its subject is and the other way round.
OTHER = {"figure": "ground", "ground": "figure", "holder": "held", "held": "holder"}


@lru_cache(maxsize=8192)
def lemmas(word: str) -> frozenset[str]:
    """The word and its lemmas ("lies" -> {lies, lie}; "lit" -> {lit, light})."""
    from lemminflect import getAllLemmas  # its tables load on first use (0.3 s): only when reading

    out = {word}
    for forms in getAllLemmas(word).values():
        out.update(forms)
    return frozenset(out)


@lru_cache(maxsize=8192)
def is_verb(word: str) -> bool:
    """Whether ``word`` can be a verb (for "can": modal before a verb only)."""
    from lemminflect import getAllLemmas

    return "VERB" in getAllLemmas(word)


_CAMEL = re.compile(r"[A-Z]+(?![a-z])|[A-Z]?[a-z]+|[0-9]+")


def split_name(name: str) -> str:
    """An identifier as words: ``lid_raised`` -> "lid raised", ``CellVacant`` -> "cell vacant",
    ``IsHandEmpty`` -> "is hand empty", ``HalfOfMilk`` -> "half of milk"."""
    parts = []
    for chunk in re.split(r"[_\-\s.]+", name):
        parts += [w.lower() for w in _CAMEL.findall(chunk)]
    return " ".join(parts)


def words(*texts: str) -> set[str]:
    """The lower-case words of ``texts`` and their lemmas (``big_box`` is two words)."""
    out: set[str] = set()
    for t in texts:
        for w in split_name(t).split():
            out |= lemmas(w)
    return out


_STATE_LISTS = (L.OPEN_WORDS | L.CLOSED_WORDS | L.ON_STATE_WORDS | L.OFF_STATE_WORDS | L.FULL_WORDS | L.EMPTY_WORDS
                | L.OCCUPIED_WORDS | L.CLEAR_WORDS | L.FREE_HAND_WORDS)
#: Words that "un-", "non-" or "dis-" negate although no list has them on their own.
NEGATABLE = frozenset({"fill", "hold", "light", "plug", "lock", "latch", "seal", "cover", "load", "occupy", "engage",
                       "lid", "switch", "power", "stack", "block", "grasp", "cap", "bolt", "cork", "obstruct",
                       "burden", "laden", "stopper", "hinge", "clasp", "fasten", "shut", "clench", "encumber", "grip",
                       "bar", "shutter"}) | L.GROUND_PASSIVE_VERBS | L.GRASP_VERBS


@dataclass(frozen=True)
class Token:
    """A word of a clause: its text, its lemmas, and for a negated word that no list has as a
    whole ("unheld", "non-empty" is two words) the word it negates."""

    text: str
    lemmas: frozenset[str]
    negates: str | None = None

    def is_(self, ws) -> bool:
        return self.text in ws or bool(self.lemmas & ws)


#: Short words a run-together name is made of ("ontop", "nextto", "onfloor") (grammar).
_PARTICLES = frozenset({"on", "in", "to", "of", "up", "off", "at", "by", "out", "no", "is", "not", "top"})


@lru_cache(maxsize=8192)
def split_compound(word: str) -> tuple[str, ...]:
    """A word no dictionary knows, run together from known words ("ontop" -> on top, "nextto" ->
    next to, "toggledon" -> toggled on, "handempty" -> hand empty), in its parts; else the word."""
    if len(word) < 5 or word.startswith("?") or is_known(word):
        return (word,)
    for i in range(2, len(word) - 1):
        a, b = word[:i], word[i:]
        if (a in _PARTICLES or b in _PARTICLES) and is_known(a) and is_known(b):
            return (a, b)
    for pre in ("is", "not", "has", "on", "in"):  # "ishandempty" (a name PDDL lower-cased): is + hand empty
        if word.startswith(pre) and len(word) > len(pre) + 3 and len(rest := split_compound(word[len(pre):])) > 1:
            return (pre, *rest)
    # a noun and a state ("handempty", "doorshut"), the state a word of the lexicon's
    splits = [(word[:i], word[i:]) for i in range(3, len(word) - 2)
              if is_known(word[:i]) and is_known(word[i:]) and word[i:] in _STATE_LISTS]
    if splits:
        return max(splits, key=lambda ab: min(len(ab[0]), len(ab[1])))
    return (word,)


@lru_cache(maxsize=8192)
def is_known(word: str) -> bool:
    """Whether a dictionary (lemminflect's) knows ``word``, or it is a particle."""
    from lemminflect import getAllLemmas

    return word in _PARTICLES or bool(getAllLemmas(word))


def tokens(text: str) -> list[Token]:
    """The words of ``text`` (lower case; "isn't" is "is not"; "half-full" is "half full")."""
    text = text.lower().replace("’", "'").replace("n't", " not")
    text = re.sub(r"'s?\b", " ", text)
    out = []
    found = re.findall(r"\?[a-z0-9_]+|[a-z]+", text.replace("-", " "))
    for w in [part for word in found for part in split_compound(word)]:
        ls = lemmas(w)
        neg = None
        if not (ls & _STATE_LISTS or w in _STATE_LISTS):
            for pre in L.NEGATING_PREFIXES:
                rest = w[len(pre):]
                if w.startswith(pre) and len(rest) >= 3 and (lemmas(rest) & (_STATE_LISTS | NEGATABLE)):
                    neg = rest
                    break
            if neg is None and w.endswith("less") and len(w) > 6 and lemmas(w[:-4]) & (_STATE_LISTS | NEGATABLE):
                neg = w[:-4]  # "graspless", "lidless": without what it names
        out.append(Token(w, ls, neg))
    return out


@dataclass(frozen=True)
class Cue:
    """What a clause says: a role, whether negated, and for a relation which part its subject is
    (``subject``: "figure" what rests or lies, "ground" the support or container, "holder" or
    "held"). ``arg_order``: the argument indices in the order the clause mentions them, its
    subject first (None when it does not mention both). ``strength`` 2 is a clear construction, 1 a
    weaker one (a bare preposition, a word with two senses). ``ability``: for a modal clause ("the
    arm can grasp the jar"), the role it says can be."""

    role: str | None
    negated: bool = False
    subject: str | None = None
    arg_order: tuple[int, ...] | None = None
    strength: int = 2
    why: str = ""
    ability: str | None = None

    def first_arg_is(self) -> str | None:
        """For a relation: what its *first argument* is ("figure", "ground", "holder", "held"), from
        the subject and the order of mention (the written order when it mentions not both)."""
        if self.subject is None:
            return None
        order = self.arg_order or (0, 1)
        return self.subject if order[0] == 0 else OTHER[self.subject]


class Clause:
    """The tokens of one clause, with what the reader looks up in them."""

    def __init__(self, toks: list[Token]):
        self.toks = toks

    def find(self, ws, start: int = 0, end: int | None = None) -> int:
        for i in range(start, len(self.toks) if end is None else min(end, len(self.toks))):
            if self.toks[i].is_(ws):
                return i
        return -1

    def has(self, ws) -> bool:
        return self.find(ws) >= 0

    def text(self, i: int, n: int = 1) -> str:
        return " ".join(t.text for t in self.toks[i:i + n])

    def nxt(self, i: int) -> str:
        return self.toks[i + 1].text if i + 1 < len(self.toks) else ""

    def prev(self, i: int) -> str:
        return self.toks[i - 1].text if i > 0 else ""

    def phrase(self, phrases) -> int:
        for i in range(len(self.toks)):
            for ph in phrases:
                if i + len(ph) <= len(self.toks) and all(
                        ph[j] == self.toks[i + j].text or ph[j] in self.toks[i + j].lemmas for j in range(len(ph))):
                    return i
        return -1

    def participle(self, i: int) -> bool:
        """Whether the word at ``i`` reads as a past participle ("held", "placed", "stowed")."""
        w = self.toks[i].text
        return w.endswith(("ed", "en")) or w in ("held", "kept", "shut", "set", "put", "laid", "borne", "hung",
                                                  "lit", "caught", "slid", "stood", "sat", "left", "built", "stuck",
                                                  "spun", "cut", "run", "drawn", "thrown")

    def passive(self, i: int) -> bool:
        """Whether the verb at ``i`` is passive: a participle after "be"/"get", or before "by"."""
        before = {t.text for t in self.toks[max(0, i - 3):i]}
        if self.nxt(i) == "by" and self.participle(i):
            return True
        return bool(before & {"is", "are", "be", "been", "being", "was", "were", "get", "gets", "got", "gotten",
                              "remains", "stays"}) and self.participle(i)


def mention_positions(toks: Sequence[Token], mentions: Sequence[Sequence[str]]) -> list[int]:
    """Where each argument is first mentioned (-1 if not): by ``?x`` variables in argument order,
    or by one of its words (its type's name, a supertype's, an object's; a compound at its head)."""
    variables = [i for i, t in enumerate(toks) if t.text.startswith("?")]
    if mentions and len(variables) >= len(mentions):
        # "?x2 is inside ?x1": the parameters' own names (?x1, ?x2; ?x for one) say which is which
        by_name = {"?x": 0, **{f"?x{j + 1}": j for j in range(len(mentions))}}
        named = [next((i for i in variables if by_name.get(toks[i].text) == j), -1) for j in range(len(mentions))]
        return named if all(i >= 0 for i in named) else variables[:len(mentions)]
    out = []
    for ws in mentions:
        best = -1
        for w in ws:
            ph = split_name(w).split()
            if not ph:
                continue
            for i in range(len(toks) - len(ph) + 1):
                if all(ph[j] == toks[i + j].text or ph[j] in toks[i + j].lemmas for j in range(len(ph))):
                    at = i + len(ph) - 1
                    best = at if best < 0 else min(best, at)
                    break
        out.append(best)
    if len(out) == 2 and out[0] == out[1] and out[0] >= 0:  # "the object ... the object": the second
        again = [i for i, t in enumerate(toks) if i > out[0] and t.text == toks[out[0]].text]
        out[1] = again[0] if again else -1
    return out


class Negation:
    """The clause's negation and quantifier: ``none`` when it says "nothing"/"no X"/"not ...
    anything" of what is held, on or in (an empty hand, an empty spot), ``some`` when it says
    "something" without a negation (an occupied spot), and ``negated`` when what is left of its
    negations is odd."""

    def __init__(self, c: Clause):
        toks = c.toks
        used: set[int] = set()
        self.none = self.some = False
        for i, t in enumerate(toks):
            if t.text == "no" and c.nxt(i) in ("longer", "more"):
                continue  # "no longer shut": a plain negation
            if t.text in L.NO_THING or t.text == "no" and i + 1 < len(toks) or t.text in L.WITHOUT_WORDS - {"free"}:
                self.none = True
                used.add(i)
                break
            if t.text in L.ANY_THING:
                negs = [j for j in range(i) if toks[j].text in L.NEGATORS and j not in used]
                if i >= 2 and toks[i - 1].text == "of" and toks[i - 2].is_({"free", "clear", "devoid", "empty", "bare",
                                                                            "rid", "relieve"}):
                    self.none = True  # "free of anything stacked on it"
                elif negs:
                    self.none = True
                    used.add(negs[-1])
                else:
                    self.some = True
                break
        pair = any(t.text == "neither" for t in toks) and any(t.text == "nor" for t in toks)
        negs = [i for i, t in enumerate(toks) if (t.text in L.NEGATORS or t.text == "no") and i not in used
                and not (pair and t.text in ("neither", "nor"))]
        prefixed = [t for t in toks if t.negates]
        self.negated = (len(negs) + len(prefixed)) % 2 == 1


def order_of(pos: Sequence[int], before: int | None = None) -> tuple[int, ...] | None:
    """The arguments in order of mention, or, with one mentioned before ``before`` (the verb), that
    one as the subject; None when the clause tells neither."""
    if len(pos) == 2 and pos[0] >= 0 and pos[1] >= 0 and pos[0] != pos[1]:
        return (0, 1) if pos[0] < pos[1] else (1, 0)
    if len(pos) == 2 and before is not None:
        for i in (0, 1):
            if 0 <= pos[i] < before and pos[1 - i] < 0:
                return (i, 1 - i)
    return None
