"""The scene as a first-class thing: declared kinds, inference from roles, `cabto scene`."""

import json
from dataclasses import replace
from pathlib import Path

import pytest

from cabto.core import parse_atom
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
    assert desc["warnings"] == []  # every one of these can be modelled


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


DEVICES = """
version: 1
name: devices
platform: single-arm
types: {thing: object, machine: object, bench: object}
objects:
  pot: {type: thing, description: a sample pot}
  unit_7: {type: machine, description: the grey unit}
  unit_8: {type: machine, description: the white unit}
  top: {type: bench, description: the bench}
predicates:
  Idle: {args: [], meaning: the gripper is free}
  Sits: {args: [thing, bench], meaning: the thing sits on the bench}
  Loaded: {args: [thing, machine], meaning: the thing is inside the unit}
  Ajar: {args: [machine], meaning: the unit's hatch is open}
  Spinning: {args: [machine], meaning: the unit runs}
  Stopped: {args: [machine], meaning: the unit is off}
init: ["Idle()", "Sits(pot, top)", "Stopped(unit_7)", "Stopped(unit_8)"]
goals:
  spin: ["Loaded(pot, unit_7)", "Spinning(unit_7)", "Spinning(unit_8)"]
"""


def test_what_is_switched_and_opened_is_an_appliance_and_what_is_only_switched_a_switch():
    """Names and types that say nothing ("unit_7", a "machine"): the atoms decide. Something that is
    switched on and off and that things go into is an appliance (a door, an interior, a button);
    something only switched is a switch."""
    kinds = explain_kinds(parse_taskset(DEVICES, "devices.yaml"))
    assert kinds["unit_7"][0] is Kind.APPLIANCE and "switched" in kinds["unit_7"][1]
    assert kinds["unit_8"][0] is Kind.SWITCH
    assert kinds["pot"][0] is Kind.ITEM and kinds["top"][0] is Kind.SURFACE


def test_arms_named_by_letters_are_found_by_their_role():
    ts = parse_taskset(LETTER_ARMS, "letter_relay.yaml")
    kinds = explain_kinds(ts)
    assert kinds["p"][0] is kinds["q"][0] is Kind.ARM
    assert "holds things" in kinds["p"][1]
    assert kinds["widget"][0] is Kind.ITEM and kinds["west"][0] is Kind.SURFACE


def test_a_dual_arm_scene_with_letter_arms_builds(cli, tmp_path):
    path = tmp_path / "letter_relay.yaml"
    path.write_text(LETTER_ARMS)
    code, out, err = cli("scene", path, "--json")
    assert code == 0, err
    desc = json.loads(out)
    assert desc["arms"] == {"p": ["west"], "q": ["east"]}  # reach as the task set states it


def test_a_dual_arm_set_with_letter_arms_grounds_and_deploys(cli, tmp_path):
    # the case: arms typed `agent`, named by letters, described as "the first Franka arm"
    path = tmp_path / "letter_relay.yaml"
    path.write_text(LETTER_ARMS)
    code, out, err = cli("ground", path, "--out", tmp_path / "g", "-q", "--jobs", "2")
    assert code == 0, err
    assert json.loads((tmp_path / "g" / "report.json").read_text())["metrics"]["csr"] == 1.0
    code, out, err = cli("run", path, "--system", tmp_path / "g" / "system.json", "--out", tmp_path / "r")
    assert code == 0, err
    run = json.loads((tmp_path / "r" / "run.json").read_text())
    assert run["goals"][0]["success"] and any(a.startswith("Handover") for a in run["goals"][0]["actions"])


# -- scenes that grow (issue 19, part 1) ------------------------------------------------------------

@pytest.mark.parametrize("k", [3, 6, 9, 12])
def test_cover_k_places_lie_on_the_table_within_reach_without_overlaps(k):
    from cabto.evaluation.scaled import cover_k
    from cabto.sim.pybullet.scene import REACH_IN, REACH_OUT, build_spec

    spec = build_spec(cover_k(k))
    (bx, by), table = next(iter(spec.arms.values())), spec.objects["table"]
    places = spec.of(Kind.PLACE)
    assert len(places) == k
    for q in places:
        assert abs(q.xy[0] - table.xy[0]) + q.half[0] <= table.half[0], q
        assert abs(q.xy[1] - table.xy[1]) + q.half[1] <= table.half[1], q
        assert REACH_IN <= ((q.xy[0] - bx) ** 2 + (q.xy[1] - by) ** 2) ** 0.5 <= REACH_OUT, q
    for i, q in enumerate(places):
        for r in places[i + 1:]:
            assert abs(q.xy[0] - r.xy[0]) > q.half[0] + r.half[0] or abs(q.xy[1] - r.xy[1]) > q.half[1] + r.half[1]


def test_a_cover_12_scene_realises_the_states_its_sampler_draws():
    """Twelve items and twelve places: every sampled state (items on places, on the table, held) is
    put into the scene and observed as drawn; every free spot within the arm's reach."""
    import math
    import random

    import pybullet as p

    from cabto.core import parse_atom
    from cabto.evaluation.scaled import cover_k
    from cabto.io.taskset import dump_taskset
    from cabto.plugins import PluginRegistry
    from cabto.sim.pybullet.scene import REACH_OUT

    ts = parse_taskset(dump_taskset(cover_k(12)), "cover-12.yaml")
    sim = PluginRegistry(entry_points=False).create("simulator", "pybullet")
    sim.load(ts, seed=0)
    try:
        rng = random.Random(5)
        for n in range(6):
            items = rng.sample(range(12), 6)
            want = frozenset(parse_atom(f"On(i{i}, p{j})") for i, j in zip(items, rng.sample(range(12), 6)))
            if n % 2:
                want |= {parse_atom(f"IsHolding(i{next(i for i in range(12) if i not in items)})")}
            state = sim.sample_state(want, rng)
            sim.reset(state)
            assert want <= sim.observe() and state <= sim.observe()
            for o in sim.movables():
                x, y, _ = p.getBasePositionAndOrientation(sim.body(o.name), physicsClientId=sim.world.cid)[0]
                assert math.hypot(x, y) <= REACH_OUT + 0.03, (o.name, x, y)
    finally:
        sim.close()


def test_exploration_skips_typings_the_scene_rules_out():
    """Storage's skills: no pick of a table or an arm, no placing of a surface; every typing the learner
    explores has, at each parameter, an object the scene says the skill can act on there."""
    from cabto.lm.sam import Learner
    from cabto.policies.scripted import catalogue

    ts = load_taskset(resolve_taskset_path("storage"))
    kinds = classify(ts)
    skills = catalogue(ts)
    learner = Learner(ts, [("scripted", s) for s in skills])
    by_type: dict[str, set[str]] = {}
    for o in ts.objects:
        by_type.setdefault(o.type, set()).add(o.name)
    pick = next(s for s in skills if s.name == "pick")
    assert {kinds[x] for x in pick.objects[1]} <= {Kind.ITEM, Kind.BOX, Kind.VESSEL}
    for s in skills:
        assert len(s.objects) == len(s.parameters), s.name
        typings = learner.typings(s.name)
        assert typings, s.name
        for typing in typings:
            for i, t in enumerate(typing):
                assert by_type[t] & set(s.objects[i]), (s.name, typing, i)
    held = {t for ty in learner.typings("pick") for t in ty[1:2]}
    assert held and not held & {"surface", "left_arm", "right_arm"}


def test_each_arm_works_at_the_surfaces_the_task_set_gives_it_and_exploration_goes_there():
    """Pour: each arm stands at its own table (On(arm, table)), so the skills carry that reach; the
    learner binds an arm to its own table, puts what a probe acts on there, and moves a probed object
    out of a whole state that has it at the other table. A single-arm set has no reach to respect."""
    from cabto.lm.sam import Learner
    from cabto.policies.scripted import catalogue
    from cabto.scene import arm_reach

    ts = load_taskset(resolve_taskset_path("pour"))
    assert arm_reach(ts, classify(ts)) == {"left_franka": {"left_table"}, "right_franka": {"right_table"}}
    skills = catalogue(ts)
    assert all(dict(s.reach) == {"left_franka": ("left_table",), "right_franka": ("right_table",)} for s in skills)
    learner = Learner(ts, [("scripted", s) for s in skills])
    for _ in range(30):
        r, x, s = learner._args("pick", ("left_arm", "bottle", "surface"))
        assert s == "left_table"
    probe = learner._probe("pick", ("left_franka", "right_milk", "left_table"))
    assert parse_atom("On(right_milk, left_table)") in probe.required
    state = learner._relocated("pick", ("left_franka", "right_milk", "left_table"), ts.init)
    assert parse_atom("On(right_milk, left_table)") in state and parse_atom("On(right_milk, right_table)") not in state
    assert state - {parse_atom("On(right_milk, left_table)")} == ts.init - {parse_atom("On(right_milk, right_table)")}
    cover = load_taskset(resolve_taskset_path("cover"))
    assert all(s.reach == () for s in catalogue(cover))
    storage = load_taskset(resolve_taskset_path("storage"))  # the scene: reach hint, boards on those tables
    assert dict(catalogue(storage)[0].reach)["left_franka"] == ("box_board", "center_table", "left_table")


def test_an_unseen_two_arm_scene_is_read_from_roles_types_and_where_the_arms_stand():
    """Arms named by letters and typed ``manipulator``, a ``Free`` beside ``Grips``, a crate and a pallet:
    ``Free`` is the hand being empty (its argument holds things), the crate a big box only two arms
    lift, the pallet a board on the table between the arms (its type is that of the benches, and it
    stands on one), each bench on the side of the arm that stands at it, and the table no arm stands
    at shared by both. The initial state is what the simulator shows."""
    from cabto.plugins import PluginRegistry
    from cabto.scene import arm_reach, predicate_roles
    from cabto.scene.sizes import movable_sizes, too_big_for_one_gripper

    ts = load_taskset(DATA / "dev_pallet.yaml")
    kinds = classify(ts)
    assert predicate_roles(ts) == {"Grips": "holding", "Free": "handempty", "RestsOn": "on"}
    assert (kinds["crate"], kinds["pallet"], kinds["wrench"]) == (Kind.BOX, Kind.SURFACE, Kind.ITEM)
    assert too_big_for_one_gripper(movable_sizes(ts, kinds)["crate"][0])
    assert arm_reach(ts, kinds) == {"arm_a": {"bench_a", "floor_table", "pallet"},
                                    "arm_b": {"bench_b", "floor_table", "pallet"}}
    sim = PluginRegistry(entry_points=False).create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        ay, by = sim.spec.objects["bench_a"].xy[1], sim.spec.objects["bench_b"].xy[1]
        assert ay * sim.spec.arms["arm_a"][1] > 0 and by * sim.spec.arms["arm_b"][1] > 0  # each on its arm's side
        assert sim.spec.objects["pallet"].support == "floor_table"
        sim.reset(ts.init)
        assert sim.observe() == ts.init
    finally:
        sim.close()


def test_fill_levels_are_read_from_meanings_and_make_their_type_a_vessel():
    """The lab bench: "holds no water" is a level, not a grasp; "full of water" is full; a flask (and
    anything of the type a fill level is said of) is a vessel, the rack an item."""
    from cabto.scene import predicate_roles

    ts = load_taskset(DATA / "dev_lab.yaml")
    roles = predicate_roles(ts)
    assert (roles["Brimming"], roles["HalfFilled"], roles["Dry"], roles["Carrying"]) == ("full", "halffull", "empty",
                                                                                        "holding")
    kinds = classify(ts)
    assert (kinds["beaker"], kinds["flask"], kinds["rack"]) == (Kind.VESSEL, Kind.VESSEL, Kind.ITEM)


@pytest.mark.parametrize("k", [6, pytest.param(12, marks=pytest.mark.slow)])
def test_cover_k_grounds_with_every_goal_solvable_and_deploys(k, tmp_path):
    """Cover with K items and K places, laid out by cabto alone (no scene hints): CSR 100%, and every
    goal (one item; all K on their places; all K shifted by one) reached on the robot."""
    from cabto.deploy import run_goals
    from cabto.evaluation.scaled import cover_k
    from cabto.grounding.pipeline import ground_taskset
    from cabto.io.taskset import dump_taskset

    path = tmp_path / f"cover-{k}.yaml"
    path.write_text(dump_taskset(cover_k(k)))
    run = ground_taskset(path, tmp_path / "out", jobs=2, entry_points=False)
    assert run.report["metrics"]["csr"] == 1.0 and not run.report["fell_short"], run.report["fell_short"]
    rep = run_goals(path, tmp_path / "out" / "system.json", seed=0, frames=False, entry_points=False)
    assert [g["success"] for g in rep["goals"]] == [True, True, True], [g["reason"] for g in rep["goals"]]
    moved = {a for g in rep["goals"] for a in g["final_state"] if a.startswith("On(") and ", p" in a}
    assert len(moved) >= k  # the whole row of places was used, not one place


def test_a_crowded_dual_arm_scene_grows_its_side_tables_outwards_and_is_realised():
    """Twelve boxes on one arm's table: the side tables grow away from the middle (their inner edges
    stay where the paper's scene has them, so neither arm reaches more of the other's table), and
    the initial state with every box on the left table is built and observed."""
    from cabto.evaluation.scaled import handover_k
    from cabto.plugins import PluginRegistry
    from cabto.sim.pybullet.scene import build_spec

    small, big = build_spec(load_taskset(resolve_taskset_path("handover"))), build_spec(handover_k(12))
    for name in ("left_table", "right_table"):
        a, b = small.objects[name], big.objects[name]
        assert b.half[0] * b.half[1] > 1.5 * a.half[0] * a.half[1]
        assert abs(abs(b.xy[1]) - b.half[1] - (abs(a.xy[1]) - a.half[1])) < 1e-9  # the inner edge stays
    ts = handover_k(12)
    sim = PluginRegistry(entry_points=False).create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        sim.reset(ts.init)
        assert ts.init <= sim.observe()
    finally:
        sim.close()


def test_more_places_than_the_arm_reaches_is_an_error_naming_the_hint():
    from cabto.errors import UnsupportedError
    from cabto.evaluation.scaled import cover_k
    from cabto.sim.pybullet.scene import build_spec

    with pytest.raises(UnsupportedError, match=r"40 places do not fit on table 'table' within the arm's reach; "
                                               r"give their positions in the task set's scene: places"):
        build_spec(cover_k(40))


# -- declared geometry (issue 19, part 2) -----------------------------------------------------------

GEOMETRY = (COVER
            .replace("a: {type: item, description: a small red cube}",
                     "a: {type: item, size: [0.03, 0.05, 0.036], colour: pink, position: [0.45, -0.2], "
                     "description: a small red cube}")
            .replace("b: {type: item, description: a small green cube}",
                     "b: {type: item, kind: box, size: 0.08, colour: [0.1, 0.2, 0.3], description: a small green cube}")
            .replace("place_c: {type: place, description: a marked square on the table labelled C}",
                     "place_c: {type: place, size: [0.1, 0.09, 0.02], position: [0.6, 0.2], "
                     "description: a marked square on the table labelled C}"))


def test_declared_geometry_is_validated_kept_and_round_trips():
    from cabto.io.taskset import dump_taskset, taskset_json_schema
    from cabto.scene import declared_geometry

    ts = parse_taskset(GEOMETRY, "cover.yaml")
    geo = declared_geometry(ts)
    assert geo["a"].size == (0.03, 0.05, 0.036) and geo["a"].position == (0.45, -0.2)
    assert geo["a"].rgba == (0.95, 0.55, 0.7, 1.0)  # pink
    assert geo["b"].size == (0.08, 0.08, 0.08) and geo["b"].rgba == (0.1, 0.2, 0.3, 1.0)
    assert "c" not in geo
    assert declared_geometry(parse_taskset(dump_taskset(ts), "again.yaml")) == geo
    props = taskset_json_schema()["$defs"]["ObjectSpec"]["properties"]
    assert {"kind", "size", "colour", "position"} <= set(props)


@pytest.fixture
def registry_sim():
    from cabto.plugins import PluginRegistry

    made = []

    def make(ts):
        sim = PluginRegistry(entry_points=False).create("simulator", "pybullet")
        made.append(sim)
        sim.load(ts, seed=0)
        return sim
    yield make
    for sim in made:
        sim.close()


def test_pybullet_builds_what_the_task_set_declares(registry_sim):
    import pybullet as p

    from cabto.scene import movable_sizes

    ts = parse_taskset(GEOMETRY, "cover.yaml")
    assert movable_sizes(ts, classify(ts))["b"][0] == (0.04, 0.04, 0.04)
    sim = registry_sim(ts)
    cid = sim.world.cid

    def extents(name):
        lo, hi = p.getAABB(sim.body(name), physicsClientId=cid)
        return [h - low for low, h in zip(lo, hi)]

    def rgba(name):
        return tuple(round(v, 3) for v in p.getVisualShapeData(sim.body(name), physicsClientId=cid)[0][7])

    assert extents("a") == pytest.approx([0.03, 0.05, 0.036], abs=0.003)
    assert rgba("a") == (0.95, 0.55, 0.7, 1.0)
    assert extents("b") == pytest.approx([0.08, 0.08, 0.08], abs=0.003)  # an open box of that size
    assert rgba("b") == (0.1, 0.2, 0.3, 1.0)
    assert p.getVisualShapeData(sim.body("place_c"), physicsClientId=cid)[0][3][:2] == \
        pytest.approx((0.1, 0.09), abs=1e-6)  # a marked area (no collision shape): its visual box
    assert p.getBasePositionAndOrientation(sim.body("place_c"), physicsClientId=cid)[0][:2] == \
        pytest.approx((0.6, 0.2), abs=1e-6)
    # a movable's declared position is where the initial state puts it
    assert p.getBasePositionAndOrientation(sim.body("a"), physicsClientId=cid)[0][:2] == \
        pytest.approx((0.45, -0.2), abs=0.005)
    # undeclared objects keep their nominal geometry
    assert extents("c") == pytest.approx([0.04, 0.04, 0.04], abs=0.003)


def test_a_declared_position_off_what_the_object_stands_on_is_an_error_naming_it(cli, tmp_path):
    path = tmp_path / "off_table.yaml"
    path.write_text(GEOMETRY.replace("position: [0.45, -0.2]", "position: [1.5, -0.2]"))
    code, out, err = cli("scene", path)
    assert code == 1 and "Traceback" not in err
    assert f"{path}: objects.a.position: a at [1.5, -0.2] is not on table, which spans x " in err


def test_an_arm_declares_no_geometry(cli, tmp_path):
    path = tmp_path / "arm_size.yaml"
    path.write_text(LETTER_ARMS.replace("p: {type: agent, description: the first Franka arm}",
                                        "p: {type: agent, size: 0.3, description: the first Franka arm}"))
    code, out, err = cli("scene", path)
    assert code == 1 and "objects.p.size: p is an arm: the platform decides its size" in err


def test_a_scene_whose_initial_state_cannot_be_built_is_a_clear_error(cli, tmp_path):
    path = tmp_path / "nowhere.yaml"
    text = COVER.replace("  table: {type: surface, description: the table in front of the robot}\n", "")
    text = text.replace("  - On(a, table)\n  - On(b, table)\n  - On(c, table)\n", "")
    path.write_text(text)
    code, out, err = cli("scene", path)
    assert code == 1 and "Traceback" not in err
    assert f"{path}: init: simulator 'pybullet' cannot realise the initial state: " in err


# -- the mobile platform at scale ---------------------------------------------------------------------

@pytest.mark.parametrize("k", [4, 12, 16])
def test_mobile_stations_stand_around_the_room_apart_and_each_is_reached_from_its_stand(k):
    import math

    from cabto.evaluation.scaled import stations_k
    from cabto.sim.pybullet.scene import STATION_PITCH, build_spec

    spec = build_spec(stations_k(k))
    tables = spec.of(Kind.SURFACE)
    assert len(tables) == k and set(spec.stands) == {t.name for t in tables}
    for i, t in enumerate(tables):
        for u in tables[i + 1:]:
            assert math.dist(t.xy, u.xy) >= min(STATION_PITCH, 2 * 1.1 * math.sin(math.pi / k)) - 1e-6
            # footprints apart (tables are axis-aligned squares)
            assert abs(t.xy[0] - u.xy[0]) > t.half[0] + u.half[0] or abs(t.xy[1] - u.xy[1]) > t.half[1] + u.half[1]
        sx, sy, yaw = spec.stands[t.name]
        # the stand faces its table, half a metre in front of it, inside the ring of tables
        assert math.dist((sx, sy), t.xy) == pytest.approx(0.5, abs=1e-6)
        assert math.cos(yaw - math.atan2(t.xy[1] - sy, t.xy[0] - sx)) == pytest.approx(1.0)



def _ground_and_run(tmp_path, ts):
    """Ground a generated task set (offline, seed 0, two workers), check CSR 100 %, deploy every goal."""
    from cabto.deploy import run_goals
    from cabto.grounding.loop import GroundingConfig
    from cabto.grounding.pipeline import ground_taskset
    from cabto.io.taskset import dump_taskset

    path = tmp_path / f"{ts.name}.yaml"
    path.write_text(dump_taskset(ts))
    run = ground_taskset(path, tmp_path / "g", config=GroundingConfig(seed=0), jobs=2, entry_points=False)
    assert run.report["metrics"]["csr"] == 1.0
    rep = run_goals(path, tmp_path / "g" / "system.json", seed=0, frames=False, entry_points=False)
    assert all(g["success"] for g in rep["goals"]), [(g["goal"], g["reason"]) for g in rep["goals"]]
    return {g["goal"]: g for g in rep["goals"]}


@pytest.mark.slow
def test_a_mobile_robot_at_twelve_stations_grounds_and_carries_every_item_round(tmp_path):
    from cabto.evaluation.scaled import stations_k

    goals = _ground_and_run(tmp_path, stations_k(12))
    assert len(goals["round"]["actions"]) >= 24  # 12 picks, 12 places


@pytest.mark.slow
def test_two_arms_hand_twelve_boxes_across_a_crowded_table_without_knocking_one_off(tmp_path):
    """Handover-12: the left arm picks each box from a crowded table (neighbours a few centimetres
    away) and hands it over; every goal, all twelve boxes across included, is reached."""
    from cabto.evaluation.scaled import handover_k

    goals = _ground_and_run(tmp_path, handover_k(12))
    assert len(goals["all"]["actions"]) == 36  # pick, hand over, place


def test_tables_beside_a_fixed_arm_go_on_the_side_their_words_say_within_reach():
    import math

    from cabto.sim.pybullet.scene import REACH_OUT, build_spec

    from conftest import DATA

    spec = build_spec(load_taskset(DATA / "dev_workshop.yaml"))
    bench, shelf, rack = (spec.objects[n] for n in ("workbench", "shelf", "rack"))
    assert shelf.xy[1] > 0 > rack.xy[1]  # "on the arm's left" / "on the arm's right"
    tables = (bench, shelf, rack)
    for i, t in enumerate(tables):
        # most of each table within the arm's reach: its centre and its nearest half
        assert math.hypot(*t.xy) < REACH_OUT
        for u in tables[i + 1:]:
            assert abs(t.xy[0] - u.xy[0]) > t.half[0] + u.half[0] or abs(t.xy[1] - u.xy[1]) > t.half[1] + u.half[1]


def test_fixtures_beside_a_fixed_arm_face_it_and_keep_clear_of_its_tables():
    import math

    from cabto.sim.pybullet.scene import _footprint, build_spec

    ts = _filing_with("  side: {type: furniture, description: a side table on the left}\n"
                      "  safe: {type: storage, description: a safe with a door}\n")
    spec = build_spec(ts)
    tables = [spec.objects[n] for n in ("desk", "side")]
    for name, kind in (("cabinet", Kind.DRAWER), ("safe", Kind.DOOR)):
        f = spec.objects[name]
        assert f.kind is kind
        assert math.cos(f.yaw - math.atan2(-f.xy[1], -f.xy[0])) == pytest.approx(1.0)  # its front faces the arm
        for px, py in _footprint(f):  # the drawer pulled out included
            assert all(abs(px - t.xy[0]) >= t.half[0] or abs(py - t.xy[1]) >= t.half[1] for t in tables)


def test_more_tables_than_fit_around_one_arm_is_an_error_naming_the_hint(cli, tmp_path):
    extra = "".join(f"  t{i}: {{type: surface, description: table {i}}}\n" for i in range(5))
    path = tmp_path / "tables.yaml"
    path.write_text(COVER.replace("  table: {type: surface, description: the table in front of the robot}\n",
                                  "  table: {type: surface, description: the table in front of the robot}\n" + extra))
    code, out, err = cli("scene", path)
    assert code == 1 and "Traceback" not in err
    assert "6 tables do not fit around one fixed arm (at most 5); give their positions: in the task set" in err


@pytest.mark.parametrize("k", [3, 6, 12])
def test_places_on_a_two_arm_platform_lie_on_the_table_their_words_say_within_that_arms_reach(k):
    import math

    from cabto.core import Object, TypeHierarchy
    from cabto.evaluation.scaled import handover_k
    from cabto.sim.pybullet.scene import REACH_OUT, build_spec

    # Handover-K's boxes, and K marked squares: the first half "on the left table", the rest "on the right"
    ts = handover_k(k)
    ts = replace(ts, types=TypeHierarchy.from_mapping({**dict(ts.types.parents), "place": "object"}),
                 objects=ts.objects + tuple(Object(f"p{j}", "place", "a marked square on the "
                                                   + ("left" if j < k / 2 else "right") + " table")
                                            for j in range(k)))
    spec = build_spec(ts)
    for j in range(k):
        q = spec.objects[f"p{j}"]
        table = spec.objects[q.support]
        assert q.support == ("left_table" if j < k / 2 else "right_table")
        assert abs(q.xy[0] - table.xy[0]) + q.half[0] <= table.half[0] + 1e-9
        assert abs(q.xy[1] - table.xy[1]) + q.half[1] <= table.half[1] + 1e-9
        arm = spec.arms["left_franka" if j < k / 2 else "right_franka"]
        assert math.dist(q.xy, arm) <= REACH_OUT
        for i in range(j):
            r = spec.objects[f"p{i}"]
            assert abs(q.xy[0] - r.xy[0]) > q.half[0] + r.half[0] or abs(q.xy[1] - r.xy[1]) > q.half[1] + r.half[1]


def test_each_arms_skills_reach_the_places_on_its_own_table():
    from cabto.evaluation.scaled import dual_cover_k
    from cabto.plugins import PluginRegistry

    ts = dual_cover_k(3)
    skills = {s.name: s for s in PluginRegistry(entry_points=False).create("policy", "scripted").skills(ts)}
    reach = dict(skills["place"].reach)
    assert set(reach["right_franka"]) == {"right_table", "p0", "p1", "p2"}
    assert set(reach["left_franka"]) == {"left_table"}


@pytest.mark.slow
def test_two_arms_hand_items_over_onto_places_on_the_other_arms_table_and_deploy(tmp_path):
    from cabto.evaluation.scaled import dual_cover_k

    goals = _ground_and_run(tmp_path, dual_cover_k(3))
    assert sum(a.startswith("Handover") for a in goals["all"]["actions"]) == 3


def _filing_with(extra: str):
    """The unseen filing cabinet with more objects beside its desk."""
    text = (DATA / "dev_filing.yaml").read_text().replace(
        "  desk: {type: furniture, description: the office desk}\n",
        "  desk: {type: furniture, description: the office desk}\n" + extra)
    return parse_taskset(text, "filing.yaml")


def test_a_declared_fixture_position_is_where_it_stands():
    from cabto.sim.pybullet.scene import build_spec

    text = (DATA / "dev_filing.yaml").read_text().replace("cabinet: {type: storage,",
                                                             "cabinet: {type: storage, position: [0.3, 0.62],")
    spec = build_spec(parse_taskset(text, "filing.yaml"))
    cab = spec.objects["cabinet"]
    assert cab.xy == (0.3, 0.62)  # not the first free side angle the layout would choose
    assert build_spec(load_taskset(DATA / "dev_filing.yaml")).objects["cabinet"].xy != cab.xy


def test_fixtures_with_no_room_beside_the_tables_are_an_error_naming_the_hint():
    from cabto.errors import UnsupportedError
    from cabto.sim.pybullet.scene import build_spec

    many = "".join(f"  safe{i}: {{type: storage, description: a safe with a door}}\n" for i in range(12))
    with pytest.raises(UnsupportedError) as e:
        build_spec(_filing_with(many))
    assert "no room beside the tables for safe" in str(e.value) and "give its position: in the task set" in str(e.value)


def test_fixtures_on_the_dual_arm_platform_stand_beside_their_arm_and_only_it_works_them():
    """The unseen bakery: an oven (a door, an interior and a button) and a drawer cabinet on a two-arm
    platform. Each stands on the outer side of the arm whose table holds what goes into it, clear of
    every table; that arm reaches it (the catalogue's Skill.reach and the robot agree) and bakes and
    files there; the other arm is refused. The initial scene shows exactly the initial state (an
    ``on`` predicate an arm fits, ``Lies(object, counter)``, is not said of the arms)."""
    from cabto.core import PolicyRef
    from cabto.plugins import PluginRegistry
    from cabto.plugins.interfaces import PolicyFailure
    from cabto.sim.pybullet.scene import _clear_of

    registry = PluginRegistry(entry_points=False)
    ts = load_taskset(DATA / "dev_bakery.yaml")
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        spec = sim.spec
        oven, drawer = spec.objects["oven"], spec.objects["knife_drawer"]
        assert oven.xy[1] > spec.arms["lefty"][1] > 0 > spec.arms["righty"][1] > drawer.xy[1]
        tables = [o for o in spec.objects.values() if o.kind is Kind.SURFACE]
        assert _clear_of(oven, tables + [drawer]) and _clear_of(drawer, tables)
        assert "oven" in spec.reach["lefty"] and "oven" not in spec.reach["righty"]
        assert "knife_drawer" in spec.reach["righty"] and "knife_drawer" not in spec.reach["lefty"]
        pt = registry.create("policy", "scripted")
        skills = {s.name: s for s in pt.skills(ts)}
        assert dict(skills["open"].reach) == {"lefty": ("left_counter", "oven"), "righty": ("knife_drawer", "right_counter")}
        sim.reset(ts.init)
        assert sim.observe() == ts.init

        def run(name, *args):
            for _ in pt.execute(sim, PolicyRef("scripted", name, skills[name].defaults()), args, 12000):
                pass

        with pytest.raises(PolicyFailure, match="outside righty's workspace"):
            run("open", "righty", "oven")
        for step in (("open", "lefty", "oven"), ("pick", "lefty", "bun", "left_counter"), ("put_in", "lefty", "bun", "oven"),
                     ("close", "lefty", "oven"), ("press", "lefty", "oven"), ("open", "righty", "knife_drawer"),
                     ("pick", "righty", "knife", "right_counter"), ("put_in", "righty", "knife", "knife_drawer"),
                     ("close", "righty", "knife_drawer")):
            run(*step)
        assert {parse_atom(a) for a in ("Inside(bun, oven)", "Shut(oven)", "Baking(oven)", "Inside(knife, knife_drawer)",
                                         "Shut(knife_drawer)", "Free(lefty)", "Free(righty)")} <= sim.observe()
    finally:
        sim.close()


@pytest.mark.parametrize("held", ["lefty", "oven", "left_counter"])
def test_nothing_holds_an_arm_a_fixture_or_a_table(held):
    """Holds(hand, object) admits Holds(righty, lefty) by type, but no arm holds an arm, an oven or a
    counter: such a start is unrealisable, with the reason (it used to be arranged and observed, and
    consistency checks ran from it)."""
    from cabto.plugins import PluginRegistry
    from cabto.plugins.interfaces import UnrealizableState

    ts = load_taskset(DATA / "dev_bakery.yaml")
    sim = PluginRegistry(entry_points=False).create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        with pytest.raises(UnrealizableState, match=f"{held} is an? [a-z]+: no arm holds it"):
            sim.reset(frozenset({parse_atom(f"Holds(righty, {held})")}) | (ts.init - {parse_atom("Free(righty)")}))
    finally:
        sim.close()


def test_fixtures_no_atom_ties_to_their_arm_are_a_warning_of_cabto_scene(cli, tmp_path):
    """Without Works(lefty, oven), no model of opening or filling the oven can say that lefty alone
    may: `cabto scene` says so, and what to state; with the atoms (the bakery as it is) it is silent."""
    from cabto.scene import scene_warnings

    text = (DATA / "dev_bakery.yaml").read_text()
    bare = text.replace("  - Works(lefty, oven)\n", "").replace("  - Works(righty, knife_drawer)\n", "")
    assert bare != text
    path = tmp_path / "bare_bakery.yaml"
    path.write_text(bare)
    code, out, err = cli("scene", path, "--json")
    assert code == 0, err
    warnings = json.loads(out)["warnings"]
    assert len(warnings) == 1 and "oven beside lefty, knife_drawer beside righty" in warnings[0]
    assert "Works(lefty, oven)" in warnings[0]
    ts = load_taskset(DATA / "dev_bakery.yaml")
    assert scene_warnings(ts, classify(ts)) == []


def test_another_typings_preconditions_are_borrowed_only_where_they_apply():
    """The biolab: opening the centrifuge (a machine) was learned with Stopped(?c) among its
    preconditions; a probe of opening the cold store borrows that start, but Stopped takes a machine,
    and no start can have Stopped(cryo): it asks for the rest (the simulator spent 400 draws on
    each such probe)."""
    from cabto.lm.sam import Group, Learner
    from cabto.plugins import PluginRegistry

    ts = load_taskset(DATA / "dev_biolab.yaml")
    pt = PluginRegistry(entry_points=False).create("policy", "scripted")
    lr = Learner(ts, [("scripted", s) for s in pt.skills(ts)])
    g = Group("scripted", "open", ("machine",), frozenset({parse_atom("Ajar(?c)")}), frozenset({parse_atom("Sealed(?c)")}))
    g.add_start(frozenset(map(parse_atom, ("Idle()", "Sealed(?c)", "Stopped(?c)"))))
    lr.groups[g.key] = g
    lr.changed_predicates |= {"Ajar", "Sealed", "Spinning", "Stopped"}  # seen to change (pressed, opened)
    asked = []
    lr.discover(lambda probes: asked.extend(probes) or [], per_typing=4)
    borrowed = [pr for pr in asked if pr.skill == "open" and pr.args == ("cryo",) and parse_atom("Sealed(cryo)") in pr.required]
    assert borrowed and all(not ts.vocabulary.invalid_atoms(pr.required) for pr in asked)


def test_a_handover_starts_from_what_a_pick_of_another_item_left_with_the_other_hand_as_it_began():
    """Among a dozen items a pick was seen of one: a handover of another is tried from the state the
    pick's group makes of that very item (held by the arm that picked), the other arm's hand empty
    as initially, first; not from a binding that shares only the arm, nor with the other hand's state lost."""
    from cabto.evaluation.scaled import dual_split_k
    from cabto.lm.sam import Learner
    from cabto.plugins.interfaces import Probe, Transition
    from cabto.policies.scripted import catalogue

    ts = dual_split_k(12)
    learner = Learner(ts, [("scripted", s) for s in catalogue(ts)], seed=3)
    lifted = {parse_atom("IsHolding(left_franka, i0)")}
    gone = {parse_atom("On(i0, left_table)"), parse_atom("IsHandEmpty(left_franka)")}
    probe = Probe("scripted", "pick", ("left_franka", "i0", "left_table"))
    learner.observe([Transition(probe, ts.init, (ts.init - gone) | lifted)])
    assert len(learner.groups) == 1
    for item in ("i5", "i9", "i11"):
        args = ("left_franka", "right_franka", item)
        starts = learner._requirements("handover", args)
        # exploration tries those relating the most of the probe's objects
        overlap = [len(set(args) & {x for a in r for x in a.args}) for r in starts]
        best = [r for r, k in zip(starts, overlap) if k == max(overlap, default=0)]
        assert best, item
        for start in best:
            assert parse_atom(f"IsHolding(left_franka, {item})") in start
            assert parse_atom("IsHandEmpty(right_franka)") in start
            assert parse_atom("IsHandEmpty(left_franka)") not in start
            assert not any(a.predicate == "IsHolding" and a.args[1] != item for a in start)


@pytest.mark.parametrize("make, k", [("dual_cover_k", 9), ("dual_cover_k", 12), ("dual_split_k", 12)])
def test_a_dozen_places_on_a_two_arm_table_lie_on_it_within_that_arms_reach_without_overlaps(make, k):
    """More places than two rows of a dual-arm table hold: the table grows deeper (a third row),
    each row spans what lies both on the table and within the arm's reach."""
    import math

    from cabto.evaluation import scaled
    from cabto.sim.pybullet.scene import REACH_OUT, build_spec

    ts = getattr(scaled, make)(k)
    spec = build_spec(ts)
    places = [o for o in ts.objects if o.name.startswith("p")]
    assert len(places) == k
    for j, place in enumerate(places):
        q = spec.objects[place.name]
        side = "right" if place.description.endswith("on the right table") else "left"
        table = spec.objects[q.support]
        assert q.support == f"{side}_table"
        assert abs(q.xy[0] - table.xy[0]) + q.half[0] <= table.half[0] + 1e-9
        assert abs(q.xy[1] - table.xy[1]) + q.half[1] <= table.half[1] + 1e-9
        assert math.dist(q.xy, spec.arms[f"{side}_franka"]) <= REACH_OUT
        for other in places[:j]:
            r = spec.objects[other.name]
            assert abs(q.xy[0] - r.xy[0]) > q.half[0] + r.half[0] or abs(q.xy[1] - r.xy[1]) > q.half[1] + r.half[1]


@pytest.mark.slow
def test_two_arms_hand_a_dozen_items_onto_a_dozen_places_on_the_other_arms_table_and_deploy(tmp_path):
    from cabto.evaluation.scaled import dual_cover_k

    goals = _ground_and_run(tmp_path, dual_cover_k(12))
    assert sum(a.startswith("Handover") for a in goals["all"]["actions"]) == 12


@pytest.mark.slow
def test_two_arms_share_a_dozen_items_between_places_on_both_tables_and_deploy(tmp_path):
    """Half the places on each arm's table (typed by side): items for the right table are handed
    over, the others placed by the left arm itself."""
    from cabto.evaluation.scaled import dual_split_k

    goals = _ground_and_run(tmp_path, dual_split_k(12))
    assert sum(a.startswith("Handover") for a in goals["all"]["actions"]) == 6


def test_a_start_the_simulator_arranged_once_can_be_borrowed_and_its_static_atom_tested():
    """Pour's only pick seen so far began with the bottle drawn empty (IsEmpty never changed yet):
    the simulator arranged that start, so a pour may start from what the pick left, and dropping
    IsEmpty(?x) from the pick's preconditions is tried from a start where the bottle is not empty
    (as initially). CanGrasp, true initially for every binding it is tried with, is not."""
    from cabto.lm.sam import Learner
    from cabto.plugins.interfaces import Probe, Transition
    from cabto.policies.scripted import catalogue

    ts = load_taskset(resolve_taskset_path("pour"))
    learner = Learner(ts, [("scripted", s) for s in catalogue(ts)], seed=0)
    before = (ts.init - {parse_atom("IsFull(left_milk)")}) | {parse_atom("IsEmpty(left_milk)")}
    after = (before - {parse_atom("On(left_milk, left_table)"), parse_atom("IsHandEmpty(left_franka)")}) \
        | {parse_atom("IsHolding(left_franka, left_milk)")}
    learner.observe([Transition(Probe("scripted", "pick", ("left_franka", "left_milk", "left_table")), before, after)])
    starts = learner._requirements("pour", ("left_franka", "left_milk", "left_cup", "left_table"))
    assert starts and all(parse_atom("IsHolding(left_franka, left_milk)") in s for s in starts)
    sent = []
    learner.drop_one(lambda probes: sent.extend(probes) or [])
    dropped = {a for pr in sent for a in pr.forbidden}
    assert parse_atom("IsEmpty(left_milk)") in dropped
    assert not any(a.predicate == "CanGrasp" for a in dropped)
    for pr in sent:
        if parse_atom("IsEmpty(left_milk)") in pr.forbidden:
            assert parse_atom("IsEmpty(left_milk)") not in pr.required


def test_a_handover_start_among_a_dozen_items_and_a_table_full_of_places_is_realised():
    """Dual-Cover-12: the left arm holding one item, the right hand empty. Free draws of the eleven
    others rarely fit (stacks, the right table full of places); the sampler falls back to keeping
    most of them where they began, and the state is laid out and observed as drawn."""
    import random

    from cabto.evaluation.scaled import dual_cover_k
    from cabto.io.taskset import dump_taskset
    from cabto.plugins import PluginRegistry

    ts = parse_taskset(dump_taskset(dual_cover_k(12)), "dual-cover-12.yaml")
    sim = PluginRegistry(entry_points=False).create("simulator", "pybullet")
    sim.load(ts, seed=0)
    try:
        for item, seed in (("i4", 1), ("i9", 2)):
            want = frozenset(map(parse_atom, (f"IsHolding(left_franka, {item})", "IsHandEmpty(right_franka)",
                                              "On(left_franka, left_table)")))
            state = sim.sample_state(want, random.Random(seed))
            sim.reset(state)
            assert want <= sim.observe() and state <= sim.observe()
    finally:
        sim.close()


def test_a_place_on_the_shared_table_starts_from_what_a_pick_at_the_arms_own_table_left():
    """Storage: the left arm was seen picking its lego from its own table. A place on the center
    table (both arms reach it) borrows that pick's outcome, the arm still at its own table; not a
    pick from the center table, which no arm stands at."""
    from cabto.lm.sam import Learner
    from cabto.plugins.interfaces import Probe, Transition
    from cabto.policies.scripted import catalogue

    ts = load_taskset(resolve_taskset_path("storage"))
    learner = Learner(ts, [("scripted", s) for s in catalogue(ts)], seed=0)
    after = (ts.init - {parse_atom("On(left_lego, left_table)"), parse_atom("IsHandEmpty(left_franka)")}) \
        | {parse_atom("IsHolding(left_franka, left_lego)")}
    learner.observe([Transition(Probe("scripted", "pick", ("left_franka", "left_lego", "left_table")), ts.init, after)])
    starts = learner._requirements("place", ("left_franka", "left_lego", "center_table"))
    held = [s for s in starts if parse_atom("IsHolding(left_franka, left_lego)") in s]
    assert held
    for s in held:
        assert parse_atom("On(left_franka, left_table)") in s and parse_atom("On(left_franka, center_table)") not in s


def test_a_borrowed_start_relating_the_probes_objects_in_one_atom_is_preferred():
    """For taking the book out of the fridge: the book in the fridge, not the fridge closed with the
    book on the table (both mention both objects)."""
    from cabto.lm.sam import most_related

    starts = [frozenset(map(parse_atom, s)) for s in (("IsClosed(fridge)", "IsHandEmpty()", "On(book, table)"),
                                                      ("In(book, fridge)", "IsOpened(fridge)", "IsHandEmpty()"),
                                                      ("IsOpened(fridge)", "IsHandEmpty()"))]
    assert most_related(("book", "fridge"), starts) == [starts[1]]
    assert most_related(("book", "fridge"), []) == []


def test_places_no_model_can_tell_apart_are_a_warning_of_cabto_scene(cli, tmp_path):
    """Dual-Split-12 with one place type: the places on the left arm's table and those on the right
    arm's are alike to any STRIPS model; `cabto scene` says so and what to declare. Typed by side,
    there is nothing to say."""
    from cabto.evaluation.scaled import dual_split_k
    from cabto.io.taskset import dump_taskset

    for typed in (False, True):
        path = tmp_path / f"split-{typed}.yaml"
        path.write_text(dump_taskset(dual_split_k(12, typed=typed)))
        code, out, err = cli("scene", path, "--json")
        assert code == 0, err
        warnings = json.loads(out)["warnings"]
        if typed:
            assert warnings == []
            continue
        assert len(warnings) == 1
        assert warnings[0].startswith("places of type 'place' lie on tables that different arms reach (p6, p7, p8 "
                                      "... on left_table (left_franka); p0, p1, p2 ... on right_table (right_franka))")
        assert "give each table's places a type of their own" in warnings[0]
        code, out, err = cli("scene", path)
        assert "warnings:\n  places of type 'place'" in out


def test_places_an_atom_relates_to_their_arm_are_no_warning():
    """Dual-Split-4 with one place type, and an initial atom saying which arm reaches each place: a
    model can tell them apart (its precondition), so there is nothing to warn of."""
    from cabto.core import Atom, Parameter, Predicate
    from cabto.evaluation.scaled import dual_split_k
    from cabto.scene import classify, scene_warnings

    ts = dual_split_k(4, typed=False)
    assert scene_warnings(ts, classify(ts))
    reaches = Predicate("Reaches", (Parameter("r", "robot"), Parameter("p", "place")), "the arm reaches the place")
    arm = {o.name: ("right_franka" if o.description.endswith("right table") else "left_franka")
           for o in ts.objects if o.type == "place"}
    ts = replace(ts, predicates=ts.predicates + (reaches,),
                 init=ts.init | {Atom("Reaches", (a, p)) for p, a in arm.items()}).validate()
    assert scene_warnings(ts, classify(ts)) == []


@pytest.mark.slow
def test_a_run_that_falls_short_on_places_no_model_tells_apart_says_why(cli, tmp_path):
    from cabto.evaluation.scaled import dual_split_k
    from cabto.io.taskset import dump_taskset

    path = tmp_path / "split.yaml"
    path.write_text(dump_taskset(dual_split_k(4, typed=False)))
    code, out, err = cli("ground", path, "--out", tmp_path / "g", "-q")
    assert code == 3, err
    assert "fell short: the scene: places of type 'place' lie on tables that different arms reach" in out + err
    rep = json.loads((tmp_path / "g" / "report.json").read_text())
    assert any(w.startswith("the scene: places of type 'place'") for w in rep["fell_short"])


@pytest.mark.parametrize("path, needs", [
    (DATA / "dev_greenhouse.yaml", ("Toting(?x)", "SetOn(?to, ?s)")),
    (DATA / "dev_biolab.yaml", ("Gripping(?x)", "Sits(?to, ?s)")),
    (Path(resolve_taskset_path("pour")), ("IsHolding(?r, ?x)", "On(?to, ?s)")),
])
def test_the_pour_says_what_it_refuses_without_in_the_task_sets_own_words(path, needs):
    """Skill.needs: the held source and the cup standing on ?s, in whatever predicates the task set
    uses for holding and standing (an arm parameter where the platform has one); the skills that
    refuse nothing of the kind need nothing."""
    from cabto.policies.scripted import catalogue

    skills = {s.name: s for s in catalogue(load_taskset(path))}
    assert tuple(map(str, skills["pour"].needs)) == needs
    assert skills["pick"].needs == () and skills["place"].needs == ()


def test_exploration_starts_a_skill_from_what_it_needs_where_nothing_learned_says_more():
    """The greenhouse before anything is learned: of the pour's random starts, those discovery and
    the goal's targeting choose have the can (or planter) held and the other standing on the
    bench named; the goal's atom stays forbidden. Without Skill.needs no start asks for both
    (in a whole grounding, none of 38 pour probes had both, and the pour went unlearned)."""
    from cabto.lm.sam import Learner
    from cabto.policies.scripted import catalogue

    ts = load_taskset(DATA / "dev_greenhouse.yaml")
    wanted = parse_atom("Moist(planter)")

    def pour_probes(skills):
        lr = Learner(ts, [("scripted", s) for s in skills])
        found, aimed = [], []
        lr.discover(lambda probes: found.extend(probes) or [], per_typing=8)
        lr.targeted(lambda probes: aimed.extend(probes) or [], [wanted], per_atom=6)
        return [pr for pr in found if pr.skill == "pour"], [pr for pr in aimed if pr.skill == "pour"]

    def needed(pr):
        x, to, s = pr.args
        return {parse_atom(f"Toting({x})"), parse_atom(f"SetOn({to}, {s})")} <= pr.required

    found, aimed = pour_probes(catalogue(ts))
    assert sum(map(needed, found)) >= 2 and sum(map(needed, aimed)) >= 2
    assert all(pr.forbidden == {wanted} and wanted not in pr.required for pr in aimed)
    found, aimed = pour_probes([replace(s, needs=()) for s in catalogue(ts)])
    assert not any(map(needed, found + aimed))


def _one_predicate_set(pred_yaml: str, objects: str, init: str) -> "object":
    text = f"""version: 1
name: t
platform: single-arm
types: {{item: object, box: object, furniture: object}}
objects: {objects}
predicates:
  HandEmpty: {{args: [], meaning: the gripper holds nothing}}
  Holding: {{args: [item], meaning: the gripper holds the item}}
  {pred_yaml}
init: {init}
goals: {{g: ["Holding(a)"]}}
"""
    return parse_taskset(text, "t.yaml")


@pytest.mark.parametrize("pred, flipped", [
    ("Supports: {args: [furniture, item], meaning: the item lies on top of the furniture}", True),
    ("Supports: {args: [furniture, item], meaning: the furniture supports the item}", True),
    ("Supports: {args: [furniture, item]}", True),
    ("Bears: {args: [furniture, item], meaning: it bears the other}", True),
    ("Rests: {args: [item, furniture], meaning: the item lies on the furniture}", False),
    ("On: {args: [item, furniture], meaning: the furniture supports the item}", False),
    ("On: {args: [item, furniture]}", False),
])
def test_an_on_predicate_that_names_the_support_first_is_read_the_other_way_round(pred, flipped):
    """Which argument rests: the type the meaning names first is its subject (the resting thing for
    "lies on", the support for "supports"); without types in the meaning, a name or verb of support
    says the support comes first. The desk is a surface and the book an item either way."""
    from cabto.scene.orientation import canonical, reversed_predicates

    name = pred.split(":")[0]
    atom = f"{name}(desk, a)" if flipped else f"{name}(a, desk)"
    ts = _one_predicate_set(pred, "{a: {type: item}, desk: {type: furniture}}", f'["HandEmpty()", "{atom}"]')
    assert reversed_predicates(ts) == ({name} if flipped else set())
    kinds = classify(ts)
    assert kinds["desk"] == Kind.SURFACE and kinds["a"] == Kind.ITEM
    c = canonical(ts)
    assert parse_atom(f"{name}(a, desk)") in c.init
    assert canonical(c) is c and reversed_predicates(c) == frozenset()  # canonical is canonical


def test_the_task_sets_that_name_the_support_or_the_thing_held_first_are_read_so():
    from cabto.scene.orientation import reversed_predicates

    found = {Path(s).stem: sorted(reversed_predicates(load_taskset(s))) for s in SETS
             if reversed_predicates(load_taskset(s))}
    assert found == {"dev_library": ["Supports"], "dev_bar": ["Contains", "Supports"],
                     "dev_passive": ["Encloses", "HeldBy", "Supports", "TendedBy"],
                     "dev_watchmaker": ["Cradles", "Keeps"], "dev_cave": ["Wielded"], "dev_chartroom": ["Upholds"],
                     "dev_apothecary": ["Harbours", "Hoisted", "Upholds"]}


def test_the_simulator_speaks_the_task_sets_own_argument_order_at_its_boundary():
    """Inside, the world is the canonical task set (Supports(book, desk)); observe, reset and
    sample_state, and the atoms an unrealisable start names, are in the task set's order."""
    import random

    from cabto.plugins import PluginRegistry

    ts = load_taskset(DATA / "dev_library.yaml")
    sim = PluginRegistry(entry_points=False).create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        assert sim.observe() == ts.init
        want = frozenset(map(parse_atom, ["Supports(shelf, atlas)", "SlidOut(catalogue)", "FiledIn(card_a, catalogue)"]))
        state = sim.sample_state(want, random.Random(3))
        assert want <= state and parse_atom("Supports(atlas, shelf)") not in state
        sim.fresh()  # a unit of work rebuilds the scene: still the task set's own order
        sim.reset(state)
        assert want <= sim.observe()
        from cabto.plugins.interfaces import UnrealizableState

        with pytest.raises(UnrealizableState) as e:
            sim.sample_state(frozenset(map(parse_atom, ["Supports(shelf, atlas)", "Supports(desk, atlas)"])),
                             random.Random(0))
        assert {str(a) for a in e.value.atoms} <= {"Supports(shelf, atlas)", "Supports(desk, atlas)"}
    finally:
        sim.close()


def test_roles_in_the_words_of_a_drawer_that_slides_and_an_arm_that_is_idle():
    """"pulled out" / "pushed in" are a drawer's open and closed; "the arm's gripper holds
    nothing" said of the arm that a two-argument holding predicate names first is its hand empty."""
    from cabto.scene.roles import predicate_roles

    roles = predicate_roles(load_taskset(DATA / "dev_library.yaml"))
    assert roles["SlidOut"] == "open" and roles["SlidIn"] == "closed"
    assert roles["Idle"] == "handempty" and roles["Carries"] == "holding" and roles["Supports"] == "on"


def test_a_single_arm_the_task_set_names_is_every_skills_first_parameter():
    """Carries(arm, book) changes with every pick: a model over the skill's arguments must name
    the arm, so on one arm too the catalogue gives each skill an arm parameter (only that arm)."""
    from cabto.policies.scripted import catalogue

    skills = catalogue(load_taskset(DATA / "dev_library.yaml"))
    assert skills and all(s.parameters[0].type == "manipulator" and s.objects[0] == ("arm",) for s in skills)
    cover = catalogue(load_taskset(resolve_taskset_path("cover")))
    assert all(s.parameters[0].name != "r" for s in cover)  # no arm object: no arm parameter


def test_a_tray_that_things_only_stand_on_is_a_surface_and_a_bin_things_are_in_a_box():
    """The bar's serving tray (typed like the counter, things stand on it, nothing is in it) is a
    table, whatever its name; the library's repair bin, which things go into, is a box."""
    assert classify(load_taskset(DATA / "dev_bar.yaml"))["tray"] == Kind.SURFACE
    assert classify(load_taskset(DATA / "dev_library.yaml"))["repair_bin"] == Kind.BOX


def test_a_spot_said_to_be_empty_is_a_place_on_the_desk_its_description_names():
    """The unseen mailroom's pigeonholes: things lie on them and Vacant(slot) says one is empty, so
    they are places (they were taken for tables, and the initial state could not be realised), and
    each lies on the desk its description names (the dispatch desk, at the right arm), not the
    first table."""
    from cabto.scene.layout import place_tables
    from cabto.sim.pybullet.scene import build_spec

    ts = load_taskset(DATA / "dev_mailroom.yaml")
    kinds = explain_kinds(ts)
    slots = [n for n in kinds if n.startswith("slot_")]
    assert slots and all(kinds[n][0] == Kind.PLACE for n in slots)
    assert place_tables(ts, classify(ts)) == {n: "dispatch" for n in slots}
    spec = build_spec(ts)
    assert all(spec.objects[n].support == "dispatch" and spec.objects[n].xy[1] < 0 for n in slots)
    # the evidence alone, under names that say nothing: still places, said to be empty
    text = (DATA / "dev_mailroom.yaml").read_text().replace("a pigeonhole on", "a hole on")
    for i in range(1, 5):
        text = text.replace(f"slot_{i}", f"h{i}").replace("slot:", "hole:").replace("[slot]", "[hole]")
        text = text.replace("type: slot", "type: hole").replace("letter, slot]", "letter, hole]")
    plain = explain_kinds(parse_taskset(text, "plain.yaml"))
    assert all(plain[f"h{i}"][0] == Kind.PLACE and "empty" in plain[f"h{i}"][1] for i in range(1, 5))
