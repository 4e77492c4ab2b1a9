"""Which words of a held-out task set or paraphrase corpus the code already contains.

A set that measures how well cabto reads task sets it has never seen must be written in words
that ``src/`` does not contain: otherwise a word list in the code may have been grown to fit it.
This module finds, for a task-set file or a paraphrase corpus, the identifiers it uses (object,
type and predicate names of a task set, split at ``_``, ``-`` and case changes; the argument types
of a corpus's entries, the nouns of its domains) that occur as whole words anywhere in ``src/``. Function words of English
("the", "is", "on") are not identifiers and are not checked: a reader of English needs them.

Run as a script to check files by hand (``python tests/heldout_words.py FILE...``): it prints the
words found in ``src/`` and where, without showing the code.
"""

from __future__ import annotations

import re
import sys
from functools import lru_cache
from pathlib import Path

import yaml

SRC = Path(__file__).resolve().parent.parent / "src"
_SPLIT = re.compile(r"[A-Z]?[a-z]+|[A-Z]+(?![a-z])|[0-9]+")


#: English function words: no reader does without them, so a name may use them ("IsUp").
FUNCTION_WORDS = frozenset("the and not has have had are was were its for from with into onto has been being "
                           "does did this that".split())


def split_identifier(name: str) -> list[str]:
    """``lid_raisedFast-2`` -> ``["lid", "raised", "fast"]`` (lower case, letters only, 3+ long)."""
    out = []
    for part in re.split(r"[_\-\s.]+", str(name)):
        out += [w.lower() for w in _SPLIT.findall(part) if w.isalpha()]
    return [w for w in out if len(w) >= 3 and w not in FUNCTION_WORDS]


@lru_cache(maxsize=1)
def src_words() -> frozenset[str]:
    """Every lower-case word (letters, 3+ long) of every text file under ``src/``, identifiers split."""
    words: set[str] = set()
    for p in SRC.rglob("*"):
        if p.is_file() and p.suffix in (".py", ".md", ".txt", ".json", ".yaml", ".j2", ".toml"):
            text = p.read_text(encoding="utf-8", errors="replace")
            for tok in re.findall(r"[A-Za-z][A-Za-z0-9_]*", text):
                words.update(split_identifier(tok))
                words.add(tok.lower())
    return frozenset(words)


def identifiers(path: Path) -> set[str]:
    """The identifiers a task-set file or a paraphrase corpus (a YAML list of entries) uses."""
    data = yaml.load(path.read_text(encoding="utf-8"), Loader=yaml.BaseLoader)
    names: set[str] = set()
    if isinstance(data, dict) and "objects" in data:  # a task set
        names |= set(data.get("types") or {}) | set(data.get("objects") or {})
        names |= set(data.get("predicates") or {})
        for o in (data.get("objects") or {}).values():
            names.add(o if isinstance(o, str) else o.get("type", ""))
    else:  # a corpus: its argument types, the nouns of its domain (its meanings and its predicates'
        # names are the English the reader must read: "LidOpen" is as plain as "the lid is open")
        entries = data.get("entries", []) if isinstance(data, dict) else data
        for e in entries or []:
            names |= set(e.get("args") or [])
    return {w for n in names for w in split_identifier(n)}


def words_in_src(path: Path) -> set[str]:
    """The identifiers of ``path`` that occur as words in ``src/``."""
    return identifiers(path) & src_words()


if __name__ == "__main__":
    bad = 0
    for f in sys.argv[1:]:
        found = sorted(words_in_src(Path(f)))
        print(f"{f}: {', '.join(found) if found else 'no identifier occurs in src/'}")
        bad += bool(found)
    sys.exit(1 if bad else 0)
