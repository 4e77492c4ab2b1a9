"""The LM as a second reader of a task set: its reply parsed against the reading's JSON Schema and the
task set, checked by the structure of the atoms, combined with the offline reading (declarations win),
cached only once valid, and shown by ``cabto scene`` and the grounding report. Driven through litellm's
own mock path (recorded transcripts) and over HTTP (tests/openai_server.py); the offline reader, the
scene and the simulator are the real ones.

``tests/data/lm/dev_werkbank.yaml`` is written in German: the offline reader reads its relation from the
structure alone and nothing else, so it stops before the scene is built (no predicate for the hand)."""

import copy
import json

import pytest

from cabto.errors import InputError
from cabto.io.taskset import dump_taskset, load_taskset, parse_taskset
from cabto.lm.llm import LiteLLMBackend
from cabto.lm.replies import ReplyError, parse_reading, reading_schema, salvage_json
from cabto.scene import read
from cabto.scene.reading.second import combine, second_reading
from conftest import DATA
from openai_server import ChatServer

MODEL = "openai/reader-model"
WERKBANK = DATA / "lm" / "dev_werkbank.yaml"  # (not beside the sets every scene test builds: offline it cannot be built)

READING = {
    "objects": {
        "rot": {"kind": "item", "size": None, "reason": "ein kleiner Würfel: a small cube"},
        "gruen": {"kind": "item", "size": None, "reason": "a small cube"},
        "blau": {"kind": "item", "size": None, "reason": "a small cube"},
        "feld_1": {"kind": "place", "size": None, "reason": "a marked field on the bench"},
        "feld_2": {"kind": "place", "size": None, "reason": "a marked field on the bench"},
        "feld_3": {"kind": "place", "size": None, "reason": "a marked field on the bench"},
        "werkbank": {"kind": "surface", "size": None, "reason": "the workbench"}},
    "predicates": {
        "Greifer_leer": {"role": "handempty", "negated": False, "reason": "der Greifer hält nichts"},
        "Greift": {"role": "holding", "negated": False, "reason": "the gripper holds the cube"},
        "Frei": {"role": "empty", "negated": False, "reason": "nothing stands on the field"},
        "Steht_auf": {"role": "on", "arguments": ["thing", "support"], "negated": False,
                      "reason": "the cube stands on it"}}}


def act(name, skill, params, pre, add, dele):
    return {"name": name, "skill": skill, "parameters": [{"name": n, "type": t} for n, t in params],
            "pre": pre, "add": add, "del": dele}


PROPOSAL = {"actions": [
    act("NimmVonBank", "pick", [("?x", "wuerfel"), ("?s", "bank")], ["Greifer_leer()", "Steht_auf(?x, ?s)"],
        ["Greift(?x)"], ["Greifer_leer()", "Steht_auf(?x, ?s)"]),
    act("NimmVonFeld", "pick", [("?x", "wuerfel"), ("?p", "feld")], ["Greifer_leer()", "Steht_auf(?x, ?p)"],
        ["Greift(?x)", "Frei(?p)"], ["Greifer_leer()", "Steht_auf(?x, ?p)"]),
    act("StelleAufFeld", "place", [("?x", "wuerfel"), ("?p", "feld")], ["Greift(?x)", "Frei(?p)"],
        ["Steht_auf(?x, ?p)", "Greifer_leer()"], ["Greift(?x)", "Frei(?p)"])]}


def reading(**changes):
    """READING with entries replaced (``pred__Frei={...}``, ``obj__rot=None`` to leave one out)."""
    r = copy.deepcopy(READING)
    for k, v in changes.items():
        section, name = k.split("__")
        part = r["objects" if section == "obj" else "predicates"]
        if v is None:
            del part[name]
        else:
            part[name] = v
    return r


def transcript(tmp_path, *entries, name="t.jsonl"):
    path = tmp_path / name
    path.write_text("".join(json.dumps(e if isinstance(e, str) else json.dumps(e)) + "\n" for e in entries))
    return str(path)


def backend(tmp_path, *entries, name="t.jsonl", **options):
    options.setdefault("cache", "off")
    return LiteLLMBackend(MODEL, transcript=transcript(tmp_path, *entries, name=name), backoff=0, **options)


@pytest.fixture(scope="module")
def werkbank():
    return load_taskset(WERKBANK)


# -- what the offline reader cannot do alone ------------------------------------------------------

def test_the_offline_reader_cannot_build_the_german_set(werkbank):
    r = read(werkbank)
    assert r.roles == {"Steht_auf": "on"}  # the relation from the structure, nothing else
    with pytest.raises(InputError, match="no predicate says what a hand holds"):
        r.check()


# -- the reply: its schema and its checks against the task set ----------------------------------

def test_the_schema_is_generated_from_the_readings_types():
    s = json.dumps(reading_schema())
    for word in ("appliance", "drawer", "switchedoff", "halffull", "beside", "none", "tiny", "large"):
        assert f'"{word}"' in s
    assert set(reading_schema()["required"]) == {"objects", "predicates"}


def test_a_correct_reply_is_a_proposal_for_every_item(werkbank):
    p = parse_reading(json.dumps(READING), werkbank, MODEL)
    assert set(p.objects) == {o.name for o in werkbank.objects}
    assert p.predicates["Greift"].role == "holding" and p.predicates["Frei"].role == "empty"
    assert p.predicates["Steht_auf"].support_first is False
    flipped = parse_reading(json.dumps(reading(pred__Steht_auf={"role": "on", "arguments": ["support", "thing"]})),
                            werkbank)
    assert flipped.predicates["Steht_auf"].support_first is True


@pytest.mark.parametrize("changes, error", [
    ({"pred__Frei": None}, "every predicate is read; missing Frei"),
    ({"obj__rot": {"kind": "spaceship"}}, "objects.rot.kind: Input should be 'arm'"),
    ({"obj__rot": "a cube"}, "objects.rot: Input should be a valid dictionary"),
    ({"obj__zeppelin": {"kind": "item"}}, "objects.zeppelin: not an object of the task set"),
    ({"pred__Greifer_leer": {"role": "on"}}, "a predicate of 0 argument(s) cannot be on"),
    ({"pred__Steht_auf": {"role": "on", "arguments": ["arm", "thing"]}}, "[thing, support] or [support, thing]"),
    ({"pred__Steht_auf": {"role": "on"}}, "names what each is"),
], ids=["missing-predicate", "unknown-kind", "malformed-object", "unknown-object", "arity", "wrong-parts",
        "no-order"])
def test_a_wrong_reply_names_each_problem_and_keeps_what_is_sure(werkbank, changes, error):
    with pytest.raises(ReplyError) as e:
        parse_reading(json.dumps(reading(**changes)), werkbank)
    assert any(error in x for x in e.value.errors), e.value.errors
    partial = e.value.partial
    assert partial.predicates["Greift"].role == "holding"  # the sound entries are kept
    assert len(partial.objects) + len(partial.predicates) >= 9


def test_a_reply_cut_off_mid_json_keeps_its_whole_entries(werkbank):
    text = json.dumps(READING)
    cut = text[:text.index('"Frei"') + 12]  # inside the Frei entry
    with pytest.raises(ReplyError) as e:
        parse_reading(cut, werkbank)
    assert "cut off" in e.value.errors[0]
    assert set(e.value.partial.objects) == set(READING["objects"])
    assert set(e.value.partial.predicates) == {"Greifer_leer", "Greift"}
    assert salvage_json('{"a": [1, 2, {"b": "x, y') == {"a": [1, 2]}
    assert salvage_json("no json here") is None


# -- checked by structure ------------------------------------------------------------------------

def _proposal(ts, **changes):
    return parse_reading(json.dumps(reading(**changes)), ts, MODEL)


def test_a_correct_reading_is_taken_where_the_offline_reader_found_nothing(werkbank):
    comb = combine(werkbank, read(werkbank), _proposal(werkbank))
    assert sorted(comb.taken) == ["predicates.Frei", "predicates.Greifer_leer", "predicates.Greift"]
    assert not comb.contradictions
    r = read(comb.taskset)
    assert r.roles == {"Greifer_leer": "handempty", "Greift": "holding", "Frei": "empty", "Steht_auf": "on"}
    r.check()  # nothing blocks now
    assert r.predicates["Greift"].source == MODEL and r.predicates["Greift"].evidence == (
        "the gripper holds the cube",)
    rows = {x.field: x for x in comb.rows}
    assert rows["predicates.Steht_auf"].used == "both" and rows["objects.werkbank"].used == "both"
    assert rows["predicates.Frei"].lines == ("predicates.Frei: role: none  # the offline reading",
                                             f"predicates.Frei: role: empty  # {MODEL}")
    # Workers build from the text: the reading survives a round trip, and says who decided it.
    again = parse_taskset(dump_taskset(comb.taskset))
    assert read(again).roles == r.roles and read(again).predicates["Frei"].source == MODEL


def test_a_relation_read_the_wrong_way_round_is_caught_and_the_offline_reading_kept(werkbank):
    flipped = _proposal(werkbank, pred__Steht_auf={"role": "on", "arguments": ["support", "thing"]},
                        pred__Frei={"role": "none"})
    comb = combine(werkbank, read(werkbank), flipped)
    assert [c.blames for c in comb.contradictions] == [("predicates.Steht_auf",)]
    assert "is read as a place, but Steht_auf(" in comb.contradictions[0].message
    assert "predicates.Steht_auf" not in comb.taken
    assert read(comb.taskset).predicates["Steht_auf"].support_first is False


def test_a_state_said_of_what_cannot_have_it_is_caught(werkbank):
    comb = combine(werkbank, read(werkbank), _proposal(werkbank, pred__Frei={"role": "open"}))
    assert any("Frei(feld_1): read as open, which needs a door, a drawer or an appliance, but feld_1 is read as "
               "a place" in c.message for c in comb.contradictions)
    assert "predicates.Frei" not in comb.taken and "predicates.Greift" in comb.taken


def test_supports_read_as_arms_are_caught(werkbank):
    comb = combine(werkbank, read(werkbank), _proposal(werkbank, obj__feld_1={"kind": "arm"},
                                                        obj__feld_2={"kind": "arm"}))
    assert not {"objects.feld_1", "objects.feld_2"} & set(comb.taken)
    assert {c.blames[0] for c in comb.contradictions} == {"objects.feld_1", "objects.feld_2"}
    assert all("is read as an arm" in c.message for c in comb.contradictions)


GRIPPERS = """
version: 1
name: zwei_greifer
platform: single-arm
types: {greifer: object, wuerfel: object, bank: object}
objects: {g1: greifer, g2: greifer, w: wuerfel, tisch: bank}
predicates:
  Greift: {args: [greifer, wuerfel]}
  Leer: {args: [greifer]}
  Steht: {args: [wuerfel, bank]}
init: ["Leer(g1)", "Steht(w, tisch)"]
goals: {g: ["Greift(g1, w)"]}
"""


def test_a_second_arm_on_a_one_armed_platform_is_caught_and_the_idle_one_dropped():
    ts = parse_taskset(GRIPPERS)
    reply = {"objects": {"g1": {"kind": "arm"}, "g2": {"kind": "arm"}, "w": {"kind": "item"},
                         "tisch": {"kind": "surface"}},
             "predicates": {"Greift": {"role": "holding", "arguments": ["arm", "thing"]},
                            "Leer": {"role": "handempty"},
                            "Steht": {"role": "on", "arguments": ["thing", "support"]}}}
    comb = combine(ts, read(ts), parse_reading(json.dumps(reply), ts, MODEL))
    arms = [c for c in comb.contradictions if "read as arms" in c.message]
    assert len(arms) == 1 and "the single-arm platform has 1" in arms[0].message, comb.contradictions
    assert arms[0].blames[0] == "objects.g2"  # the arm no atom says holds or is empty
    assert "objects.g2" not in comb.taken and "predicates.Greift" in comb.taken
    assert read(comb.taskset).kinds["g1"].value == "arm"


def test_each_structural_check_blames_the_models_item(werkbank):
    from cabto.scene.kind import Kind
    from cabto.scene.reading.second import ObjectProposal, PredicateProposal, ReadingProposal, contradictions

    handover = load_taskset(DATA.parent.parent / "tasksets" / "handover.yaml")

    def check(ts, take, objects=(), predicates=()):
        p = ReadingProposal(dict(objects), dict(predicates), MODEL)
        return [(c.message, c.blames[0]) for c in contradictions(ts, p, set(take))]

    # what a goal moves, read as a fixture
    found = check(werkbank, {"objects.rot"}, {"rot": ObjectProposal(Kind.SURFACE)})
    assert any("a goal moves rot, but it is read as a surface" in m and b == "objects.rot" for m, b in found), found
    # a state of arms that arms cannot have, on two arms
    found = check(handover, {"predicates.IsHandEmpty"}, predicates={"IsHandEmpty": PredicateProposal("clear")})
    assert any("IsHandEmpty(left_franka): read as clear" in m for m, _ in found), found
    # what a goal asks for, read as a fact that never changes
    found = check(werkbank, {"predicates.Steht_auf"}, predicates={"Steht_auf": PredicateProposal(None)})
    assert any("a goal asks for Steht_auf, but it is read as a fact that never changes" in m for m, _ in found)
    # a container that cannot hold anything inside (the bench both readers call a surface)
    comb = combine(werkbank, read(werkbank), _proposal(werkbank, pred__Steht_auf={
        "role": "in", "arguments": ["thing", "container"]}))
    assert any("read as in, so werkbank holds inside" in c.message and "is read as a surface" in c.message
               for c in comb.contradictions), comb.contradictions
    assert read(comb.taskset).roles["Steht_auf"] == "on"


CABINET = """
version: 1
name: schrank
platform: single-arm
types: {moebel: object}
objects: {schrank: moebel}
predicates:
  Auf: {args: [moebel]}
  Gesperrt: {args: [moebel]}
init: ["Auf(schrank)", "Gesperrt(schrank)"]
goals: {g: ["Gesperrt(schrank)"]}
"""


def test_complementary_states_said_together_are_caught():
    ts = parse_taskset(CABINET)
    reply = {"objects": {"schrank": {"kind": "door"}},
             "predicates": {"Auf": {"role": "open"}, "Gesperrt": {"role": "closed"}}}
    comb = combine(ts, read(ts), parse_reading(json.dumps(reply), ts, MODEL))
    assert any("Auf(schrank) and Gesperrt(schrank) are said together, but they are read as open and closed"
               in c.message for c in comb.contradictions), comb.contradictions
    assert not {"predicates.Auf", "predicates.Gesperrt"} <= set(comb.taken)


def test_a_declared_kind_wins_over_both_readers():
    text = WERKBANK.read_text().replace("werkbank: {type: bank, description: die Werkbank vor dem Roboter}",
                                        "werkbank: {type: bank, description: die Werkbank vor dem Roboter, kind: surface}")
    ts = parse_taskset(text)
    comb = combine(ts, read(ts), _proposal(ts, obj__werkbank={"kind": "box"}))
    row = next(r for r in comb.rows if r.field == "objects.werkbank")
    assert row.used == "task set" and read(comb.taskset).kinds["werkbank"].value == "surface"


def test_size_classes_are_declared_and_validated():
    text = WERKBANK.read_text() + "scene:\n  size_classes: {rot: large}\n"
    assert read(parse_taskset(text)).objects["rot"].size == "large"
    with pytest.raises(InputError, match="size class 'huge': one of tiny, small, large"):
        parse_taskset(text.replace("large}", "huge}"))
    with pytest.raises(InputError, match="size class of 'zeppelin', which is not an object"):
        parse_taskset(text.replace("rot: large", "zeppelin: large"))


def test_a_declaration_in_the_task_set_wins_over_both_readers(werkbank):
    text = WERKBANK.read_text().replace("Frei: {args: [feld], meaning: auf dem Feld steht nichts}",
                                        "Frei: {args: [feld], meaning: auf dem Feld steht nichts, role: empty}")
    ts = parse_taskset(text)
    comb = combine(ts, read(ts), _proposal(ts, pred__Frei={"role": "clear"}))
    row = next(r for r in comb.rows if r.field == "predicates.Frei")
    assert row.used == "task set" and not row.lines
    assert read(comb.taskset).roles["Frei"] == "empty"


def test_a_contradiction_is_sent_back_once_then_reported(tmp_path, werkbank):
    wrong = reading(pred__Steht_auf={"role": "on", "arguments": ["support", "thing"]})
    lm = backend(tmp_path, wrong, READING)
    comb = second_reading(werkbank, lm)
    assert not comb.contradictions and "predicates.Greift" in comb.taken
    assert comb.notes and "the first reading contradicted the atoms, the second did not" in comb.notes[0]
    asked = lm.last_messages[-1]["content"]
    assert "Your reading contradicts" in asked and "is read as a place, but Steht_auf(" in asked
    lm = backend(tmp_path, wrong, wrong, name="t2.jsonl")
    comb = second_reading(werkbank, lm)
    assert comb.contradictions and "predicates.Steht_auf" not in comb.taken
    assert lm.usage().calls == 2  # once, not again and again
    assert read(comb.taskset).roles["Steht_auf"] == "on"


def test_a_reading_left_unusable_is_counted_apart_and_makes_no_shortfall(tmp_path, werkbank):
    from cabto.grounding.outputs import fell_short

    lm = backend(tmp_path, "no json", "none", "still none")
    comb = second_reading(werkbank, lm)
    assert not comb.taken and comb.notes
    st = lm.stats()
    assert st["unusable_optional"] == 1 and st["unusable_replies"] == 0
    rep = {"metrics": {"goals": {}}, "lm": {"stats": st}, "actions": [{}]}
    assert fell_short(rep) == []


def test_a_scene_that_cannot_be_built_after_a_models_reading_names_what_the_model_decided(cli, tmp_path,
                                                                                         monkeypatch):
    # (the simulator's refusal is injected: a reading the structure allows and PyBullet refuses is rare)
    from cabto.grounding import pipeline
    from cabto.plugins.interfaces import UnrealizableState

    def refuse(spec):
        raise UnrealizableState("no room on werkbank for rot")

    monkeypatch.setattr(pipeline, "Worker", refuse)
    t = transcript(tmp_path, READING)
    code, _, err = cli("ground", WERKBANK, "--lm", MODEL, "--lm-option", f"transcript={t}", "--lm-option",
                       "cache=off", "--out", tmp_path / "run", "-q")
    assert code == 1 and "Traceback" not in err
    assert f"(the scene was read with 3 item(s) from {MODEL}: predicates.Greifer_leer" in err
    assert "--lm-option reading=off reads it offline)" in err


def test_offline_and_reading_off_never_ask(tmp_path, werkbank):
    from cabto.plugins import PluginRegistry

    offline = PluginRegistry(entry_points=False).create("lm", "offline")
    assert second_reading(werkbank, offline) is None
    lm = backend(tmp_path, READING, reading="off")
    assert second_reading(werkbank, lm) is None and lm.usage().calls == 0


def test_only_a_valid_reply_is_cached(tmp_path, werkbank):
    cache = str(tmp_path / "cache")
    lm = backend(tmp_path, {"objects": "oops"}, READING, cache=cache)
    assert second_reading(werkbank, lm).taken
    assert lm.stats()["invalid_replies"] == 1
    import diskcache

    with diskcache.Cache(cache) as c:
        stored = [c[k]["content"] for k in c.iterkeys()]
    assert stored and all(json.loads(x) == READING for x in stored)  # the invalid reply is nowhere
    # A rerun, from the cache alone, gets the answer the repair ended with, at once.
    again = LiteLLMBackend(MODEL, cache=cache, cache_only=True)
    assert second_reading(werkbank, again).taken
    assert again.stats()["cache_hits"] == 1 and again.usage().calls == 0 and again.stats()["invalid_replies"] == 0


# -- the commands ---------------------------------------------------------------------------------

def test_cabto_scene_shows_both_readings_and_the_lines_to_settle_them(cli, tmp_path):
    t = transcript(tmp_path, reading(obj__werkbank={"kind": "item", "reason": "wrong"}))
    code, out, err = cli("scene", WERKBANK, "--lm", MODEL, "--lm-option", f"transcript={t}",
                         "--lm-option", "cache=off")
    assert code == 0, err
    assert "two readers (3 of 11 items taken from openai/reader-model)" in out
    assert ("predicates.Greift" in out and "openai/reader-model: holding (the gripper holds the cube) -> lm: the "
            "offline reader was unsure (likely: no physical role)" in out)
    assert "objects.werkbank" in out and "-> offline: the offline reader is sure" in out
    assert "objects.werkbank: kind: item  # openai/reader-model" in out
    assert "Greift: read as holding [read by openai/reader-model: the gripper holds the cube]" in out
    code, out, err = cli("scene", WERKBANK)  # offline: as before
    assert code == 1 and "no predicate says what a hand holds" in err and "two readers" not in out


def test_cabto_scene_with_a_reply_cut_off_twice_reports_it_and_goes_on(cli, tmp_path):
    text = json.dumps(READING)
    cut = text[:text.index('"Frei"') + 12]
    t = transcript(tmp_path, cut, cut, cut)
    code, out, err = cli("scene", WERKBANK, "--lm", MODEL, "--lm-option", f"transcript={t}", "--lm-option",
                         "cache=off", "--json")
    # the hand predicates were read before the cut: the scene builds; Frei was not read at all
    assert code == 0, err
    desc = json.loads(out)
    rows = {r["field"]: r for r in desc["second_reading"]["rows"]}
    assert rows["predicates.Greift"]["used"] == "lm"
    assert rows["predicates.Frei"]["lm"] is None and "gave no reading" in rows["predicates.Frei"]["why"]
    assert any("reply was not whole" in n and "cut off" in n for n in desc["second_reading"]["notes"])


def test_a_reading_that_stays_unusable_is_said_and_the_offline_reading_used(cli, tmp_path):
    t = transcript(tmp_path, "no json at all", "still none", "nothing")
    code, out, err = cli("scene", WERKBANK, "--lm", MODEL, "--lm-option", f"transcript={t}", "--lm-option",
                         "cache=off")
    assert code == 1 and "no predicate says what a hand holds" in err  # the offline reading, as without --lm
    assert "two readers (0 of 11 items taken" in out
    assert "openai/reader-model's reply was not whole: the reply contains no JSON object" in out


def _job(body):
    text = body["messages"][-1]["content"]
    if "Your reading contradicts" in text:
        return "reading feedback"
    if "# Scene reading of task set" in text:
        return "read"
    if "# Task set:" in text:
        return "propose"
    raise AssertionError(text[:200])


@pytest.fixture
def key(monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-reader-0123456789")


def test_a_set_the_offline_reader_cannot_build_grounds_over_http_with_a_correct_reading(cli, tmp_path, key,
                                                                                          monkeypatch):
    monkeypatch.setenv("CABTO_LM_CACHE", str(tmp_path / "cache"))
    jobs = []

    def model(body):
        jobs.append(_job(body))
        return json.dumps({"read": READING, "propose": PROPOSAL}[jobs[-1]])

    with ChatServer(model) as server:
        code, out, err = cli("ground", WERKBANK, "--lm", MODEL, "--lm-base-url", server.base_url,
                             "--out", tmp_path / "run", "-q")
        assert not server.errors
    assert code == 0, err
    assert jobs == ["read", "propose"]
    first = server.bodies()[0]["messages"][1]["content"]
    assert "der Greifer hält den Würfel" in first and '"switchedoff"' in first  # the set and the schema
    rep = json.loads((tmp_path / "run" / "report.json").read_text())
    assert rep["metrics"]["csr"] == 1.0
    assert sorted(rep["reading"]["taken"]) == ["predicates.Frei", "predicates.Greifer_leer", "predicates.Greift"]
    md = (tmp_path / "run" / "report.md").read_text()
    assert "## Reading" in md and "`predicates.Greift: role: holding  # openai/reader-model`" in md
    assert rep["lm"]["stats"]["unusable_optional"] == 0 and not rep["fell_short"]
    # the key went to the server only
    files = [p for d in (tmp_path / "run", tmp_path / "cache") for p in d.rglob("*") if p.is_file()]
    assert files and not any(b"sk-test-reader-0123456789" in p.read_bytes() for p in files)


def test_a_wrong_reading_over_http_is_reported_and_the_run_goes_on_on_what_is_sure(cli, tmp_path, key):
    wrong = reading(pred__Steht_auf={"role": "on", "arguments": ["support", "thing"]}, pred__Frei={"role": "open"})
    replies = [wrong, wrong]
    with ChatServer(lambda body: json.dumps(replies.pop(0))) as server:
        code, out, err = cli("scene", WERKBANK, "--lm", MODEL, "--lm-base-url", server.base_url,
                             "--lm-option", "cache=off")
    assert len(server.requests) == 2 and not replies
    assert code == 0, err  # the hand predicates were read right: the scene builds
    assert "what the atoms contradicted in openai/reader-model's reading" in out
    assert "is read as a place, but Steht_auf(" in out and "Frei(feld_1): read as open" in out
    assert "Steht_auf: read as on(thing, support)" in out
