"""The scene as a first-class thing: declared kinds, inference from roles, `cabto scene`."""

import json
from pathlib import Path

import pytest

from cabto.errors import InputError
from cabto.io.taskset import builtin_taskset_names, load_taskset, parse_taskset, resolve_taskset_path
from cabto.scene import Kind, classify, explain_kinds

DATA = Path(__file__).resolve().parent / "data"
SETS = [str(resolve_taskset_path(n)) for n in builtin_taskset_names()] + sorted(str(p) for p in DATA.glob("*.yaml"))
COVER = resolve_taskset_path("cover").read_text()

LETTER_ARMS = """
version: 1
name: letter_relay
platform: dual-arm
types: {agent: object, load: object, bench: object}
objects:
  p: {type: agent, description: the first Franka arm}
  q: {type: agent, description: the second Franka arm}
  widget: {type: load, description: a small widget}
  west: {type: bench, description: the bench in front of the first arm on the left}
  east: {type: bench, description: the bench in front of the second arm on the right}
predicates:
  HandFree: {args: [agent], meaning: the arm holds nothing}
  Grips: {args: [agent, load], meaning: the arm holds the load}
  Rests: {args: [load, bench], meaning: the load lies on the bench}
  Reaches: {args: [agent, bench], meaning: the arm stands at the bench}
init: ["HandFree(p)", "HandFree(q)", "Rests(widget, west)", "Reaches(p, west)", "Reaches(q, east)"]
goals:
  across: ["Rests(widget, east)"]
"""


@pytest.mark.parametrize("path", SETS, ids=lambda p: Path(p).stem)
def test_cabto_scene_explains_every_scene_it_builds(cli, path):
    ts = load_taskset(path)
    code, out, err = cli("scene", path)
    assert code == 0, err
    for o in ts.objects:
        assert f"  {o.name} " in out
    for p in ts.predicates:
        assert f"  {p.name}: " in out
    code, out, err = cli("scene", path, "--json")
    desc = json.loads(out)
    assert set(desc["objects"]) == {o.name for o in ts.objects}
    assert all(o["evidence"] for o in desc["objects"].values())


def test_scene_renders_the_initial_scene(cli, tmp_path):
    code, out, err = cli("scene", "cover", "--png", tmp_path / "cover.png")
    assert code == 0, err
    assert (tmp_path / "cover.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_declared_kind_overrides_inference_and_round_trips():
    from cabto.io.taskset import dump_taskset

    text = COVER.replace("a: {type: item, description: a small red cube}",
                         "a: {type: item, kind: box, description: a small red cube}")
    ts = parse_taskset(text, "cover.yaml")
    assert classify(load_taskset(resolve_taskset_path("cover")))["a"] is Kind.ITEM
    kind, why = explain_kinds(ts)["a"]
    assert kind is Kind.BOX and why == "declared (kind: box)"
    assert classify(parse_taskset(dump_taskset(ts), "again.yaml"))["a"] is Kind.BOX


def test_a_kind_that_is_not_one_is_a_located_error(tmp_path):
    text = COVER.replace("a: {type: item, description: a small red cube}", "a: {type: item, kind: wheel}")
    with pytest.raises(InputError) as e:
        parse_taskset(text, "cover.yaml")
    msg = e.value.format()
    line = next(i for i, ln in enumerate(text.splitlines(), 1) if "kind: wheel" in ln)
    assert msg.startswith(f"cover.yaml:{line}: objects.a.kind: Input should be 'arm', "), msg
    assert "'switch'" in msg


def test_a_declaration_an_atom_contradicts_is_an_error_naming_both(cli, tmp_path):
    text = COVER.replace("a: {type: item, description: a small red cube}",
                         "a: {type: item, kind: surface, description: a small red cube}")
    text = text.replace('easy: ["On(a, place_a)"]', 'easy: ["IsHolding(a)"]')
    path = tmp_path / "held_surface.yaml"
    path.write_text(text)
    code, out, err = cli("scene", path)
    assert code == 1 and "Traceback" not in err
    assert "object 'a' is declared a surface, but IsHolding(a) says it is held" in err and "objects.a.kind" in err


def test_arms_named_by_letters_are_found_by_their_role():
    ts = parse_taskset(LETTER_ARMS, "letter_relay.yaml")
    kinds = explain_kinds(ts)
    assert kinds["p"][0] is kinds["q"][0] is Kind.ARM
    assert "holder" in kinds["p"][1]
    assert kinds["widget"][0] is Kind.ITEM and kinds["west"][0] is Kind.SURFACE


def test_a_dual_arm_scene_with_letter_arms_builds(cli, tmp_path):
    path = tmp_path / "letter_relay.yaml"
    path.write_text(LETTER_ARMS)
    code, out, err = cli("scene", path, "--json")
    assert code == 0, err
    desc = json.loads(out)
    assert desc["arms"] == {"p": ["west"], "q": ["east"]}  # reach as the task set states it
