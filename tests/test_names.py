"""One rule for names: what a task set may call its objects, predicates and goals is what every output
can write. Hypothesis draws names (PDDL keywords, ``object``, case twins, long, non-ASCII, empty) for
Cover's identifiers; the task set is either refused with a located error, or its exported domain and
problems parse with the ``pddl`` package and unified-planning, and Fast Downward, on the files as
written, agrees with cabto's own planner that every goal is solvable."""

from dataclasses import replace
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, event, given, settings, strategies as st

from cabto.core.atoms import Atom
from cabto.errors import InputError
from cabto.io.pddl import load_domain, load_pddl, write_pddl
from cabto.io.taskset import parse_taskset, resolve_taskset_path
from cabto.io.yamlfile import load_yaml
from conftest import REPO

COVER = load_yaml(resolve_taskset_path("cover").read_text(), "cover.yaml")[0]  # (YAML 1.1 would read On as true)
OBJECTS = list(COVER["objects"])
PREDICATES = list(COVER["predicates"])
GOALS = list(COVER["goals"])
KEYWORDS = ["object", "either", "and", "not", "or", "define", "domain", "problem", "types", "objects",
            "predicates", "init", "goal", "action", "parameters", "precondition", "effect", "at", "over",
            "forall", "exists", "when", "number", "constants", "requirements", "imply", "start", "end"]
#: Names the rule allows (keywords, case twins, the longest), and names it refuses.
NAME = st.one_of(st.sampled_from(KEYWORDS), st.from_regex(r"[A-Za-z][A-Za-z0-9_\-]{0,20}", fullmatch=True),
                 st.sampled_from(["a", "On", "ON_", "x" * 100]))
#: What the rule refuses ("TWIN": another name of the set in other case).
HOSTILE = st.one_of(st.sampled_from(["TWIN", "x" * 101, "würfel", "1a", "", "a b", "-x", "_x", "a.b", "Ω", "a(b)",
                                     "?x"]), st.text(max_size=12))


def _substitute(value, names: dict[str, str]):
    """Cover's YAML with every identifier renamed (atoms rewritten by their parts)."""
    import re

    if isinstance(value, str):
        return re.sub(r"[A-Za-z_][A-Za-z0-9_\-]*", lambda m: names.get(m.group(0), m.group(0)), value)
    if isinstance(value, list):
        return [_substitute(v, names) for v in value]
    if isinstance(value, dict):
        return {k: _substitute(v, names) for k, v in value.items()}
    return value


def _taskset_text(objects, predicates, goals) -> str:
    names = dict(zip(OBJECTS, objects)) | dict(zip(PREDICATES, predicates))
    data = dict(COVER)
    data["objects"] = {names[k]: v for k, v in COVER["objects"].items()}
    data["predicates"] = {names[k]: v for k, v in COVER["predicates"].items()}
    data["init"] = [_substitute(a, names) for a in COVER["init"]]
    data["goals"] = {g: [_substitute(a, names) for a in COVER["goals"][old]] for old, g in zip(GOALS, goals)}
    data["scene"] = {k: {names.get(n, n): p for n, p in v.items()} if isinstance(v, dict) else v
                     for k, v in COVER.get("scene", {}).items()}
    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True)


def _renamed_domain(ts, predicates):
    names = {k.lower(): v for k, v in zip(PREDICATES, predicates)}  # (the reader lower-cases PDDL names)
    ref = load_domain(REPO / "domains" / "cover.pddl")

    def atoms(xs):
        return frozenset(Atom(names[a.predicate], a.args) for a in xs)

    return ts.domain([replace(s, pre=atoms(s.pre), add=atoms(s.add), delete=atoms(s.delete)) for s in ref.schemas])


N = len(OBJECTS) + len(PREDICATES) + len(GOALS)


@settings(max_examples=25, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(names=st.lists(NAME, min_size=N, max_size=N, unique_by=str.lower),
       hostile=st.one_of(st.none(), st.none(), st.tuples(st.integers(0, N - 1), HOSTILE)))
def test_what_validation_accepts_every_output_writes_and_fast_downward_agrees(tmp_path_factory, names, hostile):
    import pddl

    from cabto.planning.compile import solve_classical
    from cabto.plugins import PluginRegistry

    if hostile is not None:  # one name the rule may refuse, somewhere
        i, name = hostile
        name = names[(i + 1) % N].swapcase() if name == "TWIN" else name
        if name not in names:
            names[i] = name
    objects, predicates, goals = names[:len(OBJECTS)], names[len(OBJECTS):-len(GOALS)], names[-len(GOALS):]
    text = _taskset_text(objects, predicates, goals)
    try:
        ts = parse_taskset(text, "t.yaml")
    except InputError as e:
        assert e.field and e.file == "t.yaml", e.format()  # refused, and said where
        event("refused")
        return
    event("accepted")
    out = tmp_path_factory.mktemp("names")
    domain = _renamed_domain(ts, predicates)
    files = write_pddl(domain, ts.tasks(), out)
    assert all(len(p.name.encode()) <= 255 for p in files)
    pddl.parse_domain(out / "domain.pddl")
    problems = sorted((out / "problems").glob("*.pddl"))
    assert len(problems) == len(GOALS)
    for p in problems:
        pddl.parse_problem(p)
    model = load_pddl(out / "domain.pddl", problems)  # unified-planning's reader, through cabto
    planner = PluginRegistry(entry_points=False).create("planner", "bt-expansion")
    ours = {t.name: planner.plan(domain, t).solved for t in ts.tasks()}
    theirs = {Path(p).stem: solve_classical(model.domain, t).solved for p, t in zip(problems, model.tasks)}
    assert all(ours.values()) and sorted(ours.values()) == sorted(theirs.values()), (ours, theirs)


def test_the_writer_renames_every_word_the_pddl_package_reserves():
    from pddl.parser.symbols import ALL_SYMBOLS

    from cabto.io.names import KEYWORDS

    from unified_planning.io.pddl_writer import GENERAL_PDDL_KEYWORDS

    words = {s for s in ALL_SYMBOLS if s[0].isalpha()} | set(GENERAL_PDDL_KEYWORDS)
    assert words <= KEYWORDS, words - KEYWORDS


@pytest.mark.parametrize("first, second", [("or", "or_"), ("a", "A"), ("Object_", "object")])
def test_names_pddl_would_write_as_one_are_refused(first, second):
    with pytest.raises(InputError, match="would be one name in PDDL"):
        parse_taskset(_taskset_text([first, second] + OBJECTS[2:], PREDICATES, GOALS))


@pytest.mark.parametrize("name", ["object", "either", "define", "oneof"])
def test_an_object_named_as_a_pddl_keyword_is_renamed_on_export_and_parses(tmp_path, name):
    import pddl

    ts = parse_taskset(_taskset_text([name] + OBJECTS[1:], PREDICATES, GOALS))
    write_pddl(_renamed_domain(ts, PREDICATES), ts.tasks(), tmp_path)
    text = (tmp_path / "problems" / "easy.pddl").read_text()
    assert f" {name}_ " in text or f"({name}_ " in text or f" {name}_)" in text
    pddl.parse_problem(tmp_path / "problems" / "easy.pddl")
