"""The PyBullet simulator (real physics, DIRECT mode): observation, reset, skills, consistency checks."""

import contextlib
import math
import random
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pybullet as p
import pytest

from cabto.errors import InputError

from cabto.core import parse_atom
from cabto.io.pddl import bind_to_taskset, load_domain
from cabto.io.taskset import load_taskset, parse_taskset, reference_domain_path, resolve_taskset_path
from cabto.plugins import PluginRegistry, UnrealizableState
from cabto.plugins.interfaces import PolicyFailure
from cabto.sim.consistency import check_consistency as check
from cabto.sim.pybullet import fixtures as FX

BUILT = ["cover", "blocks", "handover", "storage", "pour", "tidy_home", "cook_meal"]

# Which scripted skill realizes each reference action (the reference domains are ground truth
# for tests only; the grounding loop never reads them).
SKILL_OF = {"PickFromSurface": "pick", "PickFromPlace": "pick", "PlaceOnPlace": "place", "PlaceOnSurface": "place",
            "Pick": "pick", "Unstack": "pick", "PutDown": "place", "Stack": "stack", "Put": "place",
            "Handover": "handover", "PutIn": "put_in", "LiftTogether": "lift_together",
            "PlaceTogetherOnCenterTable": "place_together(?l, ?r, ?b, center_table)",
            "PutOnCenterTable": "place(?r, ?x, center_table)",
            "PlaceTogetherOnBoxBoard": "place_together(?l, ?r, ?b, box_board)", "PourHalf": "pour", "PourRest": "pour",
            "PourHalfTopUp": "pour", "PourRestTopUp": "pour", "PourHalfOverflow": "pour", "PourRestOverflow": "pour", "TakeOut": "pick",
            "Open": "open", "Close": "close", "SwitchOn": "press", "SwitchOff": "press", "SwitchOnAppliance": "press"}


def A(*texts):
    return frozenset(parse_atom(t) for t in texts)


@pytest.fixture(scope="module")
def registry():
    return PluginRegistry(entry_points=False)


@pytest.fixture(scope="module")
def sims(registry):
    made = {}

    def get(name):
        if name not in made:
            ts = load_taskset(resolve_taskset_path(name))
            sim = registry.create("simulator", "pybullet")
            sim.load(ts, seed=0)
            made[name] = (ts, sim)
        return made[name]

    yield get
    for _, sim in made.values():
        sim.close()


def reference(ts):
    """The reference models, each described with the skill call that realizes it (SKILL_OF)."""
    return {s.name: replace(s, description=f"skill: {SKILL_OF[s.name]}") if s.name in SKILL_OF else s
            for s in bind_to_taskset(load_domain(reference_domain_path(ts.name)), ts).schemas}


def policy_for(registry, ts, skill):
    pt = registry.create("policy", "scripted")
    sk = next(s for s in pt.skills(ts) if s.name == skill)
    return pt, pt.sample(sk, random.Random(0))


def cid(sim):
    return sim.world.cid


# -- observation ------------------------------------------------------------------

@pytest.mark.parametrize("name", BUILT)
def test_initial_scene_shows_exactly_the_initial_state(sims, name):
    ts, sim = sims(name)
    sim.reset(ts.init)
    assert sim.observe() == ts.init


def test_on_place_and_on_table_and_in_the_air(sims):
    ts, sim = sims("cover")
    sim.reset(ts.init)
    a = sim.body("a")
    px, py = sim.spec.objects["place_a"].xy
    p.resetBasePositionAndOrientation(a, (px, py, 0.021), (0, 0, 0, 1), physicsClientId=cid(sim))
    sim.world.step(30)
    obs = sim.observe()
    assert A("On(a, place_a)") <= obs
    assert not A("On(a, table)", "IsEmpty(place_a)") & obs
    # Just outside the place's square: on the table, and the place is empty again.
    p.resetBasePositionAndOrientation(a, (px, py + 0.07, 0.021), (0, 0, 0, 1), physicsClientId=cid(sim))
    sim.world.step(30)
    obs = sim.observe()
    assert A("On(a, table)", "IsEmpty(place_a)") <= obs and not A("On(a, place_a)") & obs
    # Held high in the air by nothing (a frozen body): on nothing at all.
    p.changeDynamics(a, -1, mass=0, physicsClientId=cid(sim))
    p.resetBasePositionAndOrientation(a, (px, py, 0.2), (0, 0, 0, 1), physicsClientId=cid(sim))
    obs = sim.observe()
    p.changeDynamics(a, -1, mass=sim.spec.objects["a"].mass, physicsClientId=cid(sim))
    assert not {x for x in obs if "a" in x.args}


def test_clear_and_stacks(sims):
    ts, sim = sims("blocks")
    state = sim.sample_state(A("On(a, b)", "On(b, c)"), random.Random(3))
    sim.reset(state)
    obs = sim.observe()
    assert A("On(a, b)", "On(b, c)", "Clear(a)") <= obs
    assert not A("Clear(b)", "Clear(c)") & obs
    held = sim.sample_state(A("IsHolding(d)"), random.Random(0))
    sim.reset(held)
    obs = sim.observe()
    assert A("IsHolding(d)") <= obs and not A("Clear(d)", "IsHandEmpty()") & obs
    assert not {x for x in obs if x.predicate == "On" and x.args[0] == "d"}


def test_two_arms_hold_and_reach(sims):
    ts, sim = sims("handover")
    state = sim.sample_state(A("IsHolding(right_franka, left_box1)"), random.Random(0))
    sim.reset(state)
    obs = sim.observe()
    assert A("IsHolding(right_franka, left_box1)", "On(left_franka, left_table)", "On(right_franka, right_table)") <= obs
    assert not A("IsHandEmpty(right_franka)") & obs
    assert not A("On(left_franka, right_table)") & obs, "reach is what the scene says"


# -- reset -------------------------------------------------------------------------

@pytest.mark.parametrize("name", BUILT)
def test_reset_round_trips_sampled_states(sims, name):
    ts, sim = sims(name)
    rng = random.Random(7)
    for _ in range(12):
        s = sim.sample_state(frozenset(), rng)
        sim.reset(s)
        assert sim.observe() == s


def test_unrealizable_states_are_clear_errors(sims):
    ts, sim = sims("cover")
    with pytest.raises(UnrealizableState) as e:
        sim.reset(A("On(a, place_a)", "On(b, place_a)"))
    assert "one thing" in e.value.reason and parse_atom("On(b, place_a)") in e.value.atoms
    with pytest.raises(UnrealizableState, match="two places"):
        sim.reset(A("On(a, place_a)", "On(a, place_b)"))
    ts, sim = sims("blocks")
    with pytest.raises(UnrealizableState, match="cycle"):
        sim.reset(A("On(a, b)", "On(b, a)"))
    with pytest.raises(UnrealizableState, match="vocabulary"):
        sim.reset(A("On(a, nowhere)"))
    with pytest.raises(UnrealizableState):
        sim.sample_state(A("IsHolding(a)", "IsHolding(b)"), random.Random(0))
    # where an arm reaches is fixed by the scene: asked for elsewhere, sampling says so at once
    ts, sim = sims("storage")
    far = next(s for s in sim.spec.observed_reach["left_franka"] ^ sim.spec.observed_reach["right_franka"]
               if s not in sim.spec.observed_reach["left_franka"])
    with pytest.raises(UnrealizableState, match="does not reach") as e:
        sim.sample_state(A(f"On(left_franka, {far})"), random.Random(0))
    assert list(e.value.atoms) == [parse_atom(f"On(left_franka, {far})")]


def test_two_arms_carry_what_one_gripper_cannot(registry, sims):
    ts, sim = sims("storage")
    with pytest.raises(UnrealizableState, match="too big for one gripper"):
        sim.reset(A("IsHolding(left_franka, center_big_box)", "IsHandEmpty(right_franka)"))
    state = sim.sample_state(A("IsHolding(left_franka, center_big_box)", "IsHolding(right_franka, center_big_box)"),
                             random.Random(0))
    sim.reset(state)
    assert sim.observe() == state
    # One arm alone cannot pick the big box: its fingers close on air.
    pt, pol = policy_for(registry, ts, "pick")
    one_arm = replace(reference(ts)["Pick"], pre=A("IsHandEmpty(?r)", "On(?x, ?s)"))
    ctx = check(one_arm, pt, pol, sim, ts, n_starts=1, bindings=[("left_franka", "center_big_box", "center_table")])
    assert len(ctx.outcomes) == 1 and "closed without grasping" in ctx.outcomes[0].error


def test_fill_levels_are_counted_particles(sims):
    ts, sim = sims("pour")
    state = sim.sample_state(A("IsHalfFull(left_cup)", "IsHalfFull(left_milk)", "IsEmpty(right_milk)"), random.Random(2))
    sim.reset(state)
    counts = sim.fill_counts()
    assert counts["left_cup"] == counts["left_milk"] == sim.spec.capacity // 2 and counts["right_milk"] == 0
    assert A("IsHalfFull(left_cup)", "IsHalfFull(left_milk)", "IsEmpty(right_milk)") <= sim.observe()
    with pytest.raises(UnrealizableState, match="liquid for 24 particles"):
        sim.reset(A("IsFull(left_cup)", "IsFull(right_cup)", "IsFull(left_milk)", "IsFull(right_milk)",
                    "IsFull(left_cup)"))
    # A held bottle stays upright in a side grasp and keeps its liquid.
    held = sim.sample_state(A("IsHolding(right_franka, right_milk)", "IsFull(right_milk)"), random.Random(0))
    sim.reset(held)
    sim.world.step(120)
    assert sim.fill_counts()["right_milk"] == sim.spec.capacity


def test_vessels_are_picked_and_put_upright(registry, sims):
    """From the task set's own initial scene: pick the milk, put it back, liquid kept."""
    ts, sim = sims("pour")
    sim.reset(ts.init)
    for action, skill, args in (("Pick", "pick", ("left_franka", "left_milk", "left_table")),
                                ("Put", "place", ("left_franka", "left_milk", "left_table"))):
        pt, pol = policy_for(registry, ts, skill)
        g = reference(ts)[action].ground(list(args))
        before = sim.observe()
        assert g.applicable(before)
        for _ in pt.execute(sim, pol, args, 6000):
            pass
        assert sim.observe() == g.apply(before), action
    assert sim.fill_counts()["left_milk"] == sim.spec.capacity


def test_a_mobile_robot_pours_milk_from_a_jug_into_a_mug_and_turns_it_back_upright(registry):
    """The unseen kitchen (mobile base): a real pick, then the pour; the turn back is solved step by step
    near the last configuration (one IK solution for the upright pose lay across the wrist's limit and
    swung the jug down through the mug)."""
    from pathlib import Path

    from cabto.core import PolicyRef

    ts = load_taskset(Path(__file__).resolve().parent / "data" / "dev_kitchen.yaml")
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        pt = registry.create("policy", "scripted")
        skills = {s.name: s for s in pt.skills(ts)}
        sim.reset(ts.init)
        for name, args in (("pick", ("jug", "counter")), ("pour", ("jug", "mug", "counter"))):
            for _ in pt.execute(sim, PolicyRef("scripted", name, skills[name].defaults()), args, 12000):
                pass
        counts, cap = sim.fill_counts(), sim.spec.capacity
        assert counts["mug"] >= cap // 4 and counts["jug"] >= cap // 4, counts  # both about half full
        assert A("HalfOfMilk(mug)", "Atop(mug, counter)", "Holds(jug)") <= sim.observe()
    finally:
        sim.close()


def _run_skills(registry, ts, sim, steps):
    from cabto.core import PolicyRef

    pt = registry.create("policy", "scripted")
    skills = {s.name: s for s in pt.skills(ts)}
    for name, *args in steps:
        for _ in pt.execute(sim, PolicyRef("scripted", name, skills[name].defaults()), tuple(args), 12000):
            pass


def test_a_mobile_robot_carries_a_full_jug_to_another_table_without_spilling(registry):
    # driving with a held vessel: it is brought in upright along lines, not swung home in joint space
    # (which emptied the jug), and a mug standing beside the jug is picked without knocking it over
    ts = load_taskset(Path(__file__).resolve().parent / "data" / "dev_kitchen.yaml")
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        sim.reset(ts.init)
        _run_skills(registry, ts, sim, [("pick", "mug", "counter"), ("place", "mug", "dining_table"),
                                        ("pick", "jug", "counter"), ("pour", "jug", "mug", "dining_table")])
        assert A("Atop(mug, dining_table)", "HalfOfMilk(mug)", "HalfOfMilk(jug)", "Holds(jug)") <= sim.observe()
        assert sum(sim.fill_counts().values()) == sim.spec.capacity  # nothing spilled on the way
    finally:
        sim.close()


@pytest.mark.parametrize("platform", ["single-arm", "mobile"])
def test_a_drawer_slides_open_and_shut_and_what_is_in_it_rides_with_it(registry, platform):
    text = (Path(__file__).resolve().parent / "data" / "dev_filing.yaml").read_text()
    ts = parse_taskset(text.replace("platform: single-arm", f"platform: {platform}"), "filing.yaml")
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        assert sim.spec.objects["cabinet"].kind.value == "drawer"
        sim.reset(ts.init)
        _run_skills(registry, ts, sim, [("open", "cabinet")])
        assert A("PulledOut(cabinet)") <= sim.observe()
        assert sim.lid_angle("cabinet") > 0.9 * FX.DrawerGeometry(sim.spec.objects["cabinet"].half).travel
        _run_skills(registry, ts, sim, [("pick", "invoices", "desk"), ("put_in", "invoices", "cabinet")])
        assert A("Filed(invoices, cabinet)", "PulledOut(cabinet)", "Free()") <= sim.observe()
        out = p.getBasePositionAndOrientation(sim.body("invoices"), physicsClientId=sim.world.cid)[0]
        _run_skills(registry, ts, sim, [("close", "cabinet")])
        assert A("Filed(invoices, cabinet)", "PushedIn(cabinet)") <= sim.observe()
        shut = p.getBasePositionAndOrientation(sim.body("invoices"), physicsClientId=sim.world.cid)[0]
        travel = FX.DrawerGeometry(sim.spec.objects["cabinet"].half).travel
        assert math.dist(out[:2], shut[:2]) == pytest.approx(travel, abs=0.03)  # it rode in with the drawer
        # a shut drawer takes nothing in: the folder lands on the cabinet's top, not in it
        _run_skills(registry, ts, sim, [("pick", "receipts", "desk")])
        with contextlib.suppress(PolicyFailure):
            _run_skills(registry, ts, sim, [("put_in", "receipts", "cabinet")])
        assert not A("Filed(receipts, cabinet)") <= sim.observe()
        # and one that is pulled out again gives back what is in it
        sim.reset(A("Free()", "Filed(invoices, cabinet)", "PushedIn(cabinet)", "Lies(receipts, desk)",
                    "Lies(stapler, desk)"))
        _run_skills(registry, ts, sim, [("open", "cabinet"), ("pick", "invoices", "cabinet")])
        assert A("Carrying(invoices)", "PulledOut(cabinet)") <= sim.observe()
    finally:
        sim.close()


def test_a_pick_between_close_neighbours_opens_its_fingers_where_there_is_room(registry):
    # b and c stand 2.2 cm either side of a along y: fingers opening along y would come down on them
    text = resolve_taskset_path("cover").read_text().replace(
        "items: {a: [0.4, -0.15], b: [0.4, 0.0], c: [0.4, 0.15]}", "items: {a: [0.45, 0.0], b: [0.45, 0.062], c: [0.45, -0.062]}")
    ts = parse_taskset(text, "cover.yaml")
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        sim.reset(ts.init)
        where = {n: p.getBasePositionAndOrientation(sim.body(n), physicsClientId=sim.world.cid)[0] for n in "bc"}
        assert math.dist(where["b"][:2], where["c"][:2]) == pytest.approx(0.124, abs=1e-3)
        _run_skills(registry, ts, sim, [("pick", "a", "table")])
        assert A("IsHolding(a)", "On(b, table)", "On(c, table)") <= sim.observe()
        for n in "bc":
            now = p.getBasePositionAndOrientation(sim.body(n), physicsClientId=sim.world.cid)[0]
            assert math.dist(now, where[n]) < 0.003, n  # untouched
    finally:
        sim.close()


def test_pouring_half_a_bottle(registry, sims):
    ts, sim = sims("pour")
    pt, pol = policy_for(registry, ts, "pour")
    ctx = check(reference(ts)["PourHalf"], pt, pol, sim, ts, n_starts=1, seed=1,
                bindings=[("right_franka", "right_milk", "right_cup", "right_table")])
    assert ctx.consistent, ctx.to_text()
    assert A("IsHalfFull(right_cup)", "IsHalfFull(right_milk)") <= frozenset(map(parse_atom, ctx.outcomes[0].final))


def test_pouring_the_rest_empties_the_source_into_the_cup(registry, sims):
    # the amount (half a full bottle) is all a half-full bottle holds: it pours until nothing is left
    ts, sim = sims("pour")
    pt, pol = policy_for(registry, ts, "pour")
    ctx = check(reference(ts)["PourRest"], pt, pol, sim, ts, n_starts=2, seed=3,
                bindings=[("left_franka", "left_milk", "left_cup", "left_table")])
    assert ctx.consistent, ctx.to_text()
    counts = sim.fill_counts()
    assert counts["left_milk"] == 0 and counts["left_cup"] >= sim.spec.capacity // 2 - 1


def test_an_arm_remembers_its_ik_answers_and_its_refusals(registry):
    """The IK memo of an arm (one scene): asked again from the same joints, the same answer, and an
    unreachable pose refused again with the same message, joints where they were."""
    from cabto.plugins.interfaces import PolicyFailure
    from cabto.sim.pybullet.panda import DOWN

    ts = load_taskset(resolve_taskset_path("cover"))
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0, meshes=False)
        arm = next(iter(sim.arms.values()))
        here = arm.ee_pose()[0]
        near = (here[0] + 0.05, here[1] + 0.05, here[2] - 0.1)
        start = arm.joints()
        assert arm.ik(near, DOWN) == arm.ik(near, DOWN) and arm.joints() == start
        msgs = []
        for _ in range(2):
            with pytest.raises(PolicyFailure, match="out of reach") as e:
                arm.ik((here[0] + 3.0, here[1], here[2]), DOWN)
            msgs.append(e.value.reason)
        assert msgs[0] == msgs[1] and arm.joints() == start
        assert len(arm._ik_memo) == 2  # one answer, one refusal
    finally:
        sim.close()


@pytest.mark.parametrize("name", ["pour", "cover"])
def test_a_reset_ends_where_it_ends_in_a_new_scene_whatever_the_reset_before(registry, name):
    """Resting things and the liquid sleep after a reset (they cost nothing until touched); the next
    reset must wake them before it moves them, or what the last skill did not touch hangs where it
    is put (found in review: cups 0.8 mm above the table, liquid frozen on its placement grid)."""
    ts = load_taskset(resolve_taskset_path(name))
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0, meshes=False)
        other = sim.sample_state(frozenset(), random.Random(5))
        assert other != ts.init

        def reset_to_other() -> list:
            sim._sampled = False  # the layout from the state alone, as a reset on its own
            sim.reset(other)
            cid = sim.world.cid
            return [p.getBasePositionAndOrientation(b, physicsClientId=cid)
                    for b in sorted(sim.world.names) + list(sim.particles)]

        sim.fresh()
        alone = reset_to_other()
        sim.fresh()
        sim.reset(ts.init)
        assert reset_to_other() == alone  # bitwise
    finally:
        sim.close()


def test_a_picked_bottle_pours_half_without_spilling(registry):
    """The chain deployment runs: a real pick (not a reset into the hand), then the pour, each on a
    scene of its own laid out by a deployment seed (the module's shared scene is laid out by whatever
    ran before: the outcome depended on the order the tests ran in). In most layouts nothing spills;
    measured over 30 layouts: 5 lose one or two particles of twelve, 6 in all (1 in these 10; before
    resting things slept after a reset, 8 and 9 of 30, 4 in these 10)."""
    from cabto.core import PolicyRef

    ts = load_taskset(resolve_taskset_path("pour"))
    pt = registry.create("policy", "scripted")
    skills = {s.name: s for s in pt.skills(ts)}
    lost = []
    for seed in range(10):
        sim = registry.create("simulator", "pybullet")
        try:
            sim.load(ts, seed=0)
            sim.reset(ts.init)
            sim.jitter(random.Random(f"start:{seed}"))
            for name, args in (("pick", ("left_franka", "left_milk", "left_table")),
                               ("pour", ("left_franka", "left_milk", "left_cup", "left_table"))):
                for _ in pt.execute(sim, PolicyRef("scripted", name, skills[name].defaults()), args, 6000):
                    pass
            counts, cap = sim.fill_counts(), sim.spec.capacity
        finally:
            sim.close()
        lost.append(cap - counts["left_milk"] - counts["left_cup"])
        assert cap // 4 <= counts["left_cup"] <= 3 * cap // 4 and cap // 4 <= counts["left_milk"] <= 3 * cap // 4
    assert sum(1 for n in lost if n) <= 4 and max(lost) <= 2 and sum(lost) <= 5, lost


def test_a_picked_cup_pours_into_a_cup_beside_it_without_knocking_it_over(registry):
    """The greenhouse's watering can and planter are both cup-sized: the first tilt turns the can
    about the hand in steps. Solved at once, the tilted pose was another arm configuration, and the
    joint-space move there swung the can down through the planter (3 of these 4 layouts knocked it
    off the bench and poured onto the floor). A pour may lose a drop: over 36 layouts one particle of
    twelve was lost in 10 and never more, and one poured a quarter instead of half (5 and none of 36
    before resting things slept after a reset; these four: one drop in one)."""
    from cabto.core import PolicyRef

    ts = load_taskset(Path(__file__).resolve().parent / "data" / "dev_greenhouse.yaml")
    pt = registry.create("policy", "scripted")
    skills = {s.name: s for s in pt.skills(ts)}
    lost = []
    for seed in (0, 1, 2, 4):
        sim = registry.create("simulator", "pybullet")
        try:
            sim.load(ts, seed=seed)
            sim.reset(ts.init)
            sim.jitter(random.Random(f"start:{seed}"))
            for name, args in (("pick", ("can", "trolley")), ("pour", ("can", "planter", "potting_bench"))):
                for _ in pt.execute(sim, PolicyRef("scripted", name, skills[name].defaults()), args, 8000):
                    pass
            assert A("Moist(planter)", "Moist(can)", "SetOn(planter, potting_bench)") <= sim.observe(), seed
            lost.append(sim.spec.capacity - sum(sim.fill_counts().values()))
        finally:
            sim.close()
    assert max(lost) <= 1 and sum(lost) <= 1, lost  # at most a drop, in one layout of the four


def test_scenes_that_cannot_be_built_are_clear_errors(registry):
    ts = load_taskset(resolve_taskset_path("cover"))
    sim = registry.create("simulator", "pybullet")
    from cabto.core.tasks import Platform

    with pytest.raises(InputError, match="the dual-arm platform needs two arm objects, but the reading found 0") as e:
        sim.load(replace(ts, platform=Platform.DUAL_ARM))
    assert "kind: arm" in str(e.value)  # the line that settles it


def test_lids_and_buttons(sims):
    ts, sim = sims("cook_meal")
    sim.reset(sim.sample_state(A("IsOpened(oven)", "IsClosed(microwave)", "IsSwitchedOn(radio)"), random.Random(0)))
    assert sim.lid_angle("oven") >= 1.0 and abs(sim.lid_angle("microwave")) < 0.08
    obs = sim.observe()
    assert A("IsOpened(oven)", "IsClosed(microwave)", "IsSwitchedOn(radio)") <= obs
    assert not A("IsClosed(oven)", "IsOpened(microwave)", "IsSwitchedOff(radio)") & obs
    # Pushing the radio's button down (by hand, here) latches it off; released, it stays off.
    body, joint = sim.buttons["radio"]
    p.resetJointState(body, joint, -0.011, physicsClientId=cid(sim))
    sim.world.step(1)
    p.resetJointState(body, joint, 0.0, physicsClientId=cid(sim))
    sim.world.step(30)
    assert A("IsSwitchedOff(radio)") <= sim.observe()
    # Halfway open is neither open nor closed.
    p.resetJointState(sim.chests["oven"], 0, 0.5, physicsClientId=cid(sim))
    assert not {a for a in sim.observe() if a.args == ("oven",) and a.predicate in ("IsOpened", "IsClosed")}


def test_an_appliance_with_its_door_open_does_not_switch_on_and_a_full_gripper_presses_nothing(registry, sims):
    """What the cook_meal reference says and the simulator now shows: the oven's interlock keeps it
    off while its door is open (it still switches off), and the press needs an empty gripper."""
    ts, sim = sims("cook_meal")
    pt, pol = policy_for(registry, ts, "press")
    on_off = reference(ts)["SwitchOnAppliance"]
    open_door = replace(on_off, pre=(on_off.pre - A("IsClosed(?a)")) | A("IsOpened(?a)"))
    ctx = check(open_door, pt, pol, sim, ts, n_starts=1, seed=0, bindings=[("oven",)])
    assert ctx.outcomes[0].missing_adds == ["IsSwitchedOn(oven)"] and ctx.outcomes[0].error is None, ctx.to_text()
    ctx = check(reference(ts)["SwitchOff"], pt, pol, sim, ts, n_starts=1, seed=0, bindings=[("oven",)])
    assert ctx.consistent, ctx.to_text()
    off = reference(ts)["SwitchOn"]
    holding = replace(off, pre=(off.pre - A("IsHandEmpty()")) | A("IsHolding(pie)"))
    ctx = check(holding, pt, pol, sim, ts, n_starts=1, seed=0, bindings=[("light",)])
    assert "needs an empty gripper" in ctx.outcomes[0].error and A("IsHolding(pie)") <= sim.observe()


def test_things_inside_a_chest(sims):
    ts, sim = sims("tidy_home")
    state = sim.sample_state(A("In(book, fridge)", "In(pen, fridge)", "IsClosed(fridge)"), random.Random(1))
    sim.reset(state)
    assert A("In(book, fridge)", "In(pen, fridge)", "IsClosed(fridge)") <= sim.observe()
    sim.reset(A("In(book, fridge)", "In(pen, fridge)", "In(banana, fridge)", "IsClosed(fridge)", "IsHandEmpty()",
                "IsClosed(cabinet)"))
    assert A("In(book, fridge)", "In(pen, fridge)", "In(banana, fridge)") <= sim.observe()  # three fit


def test_render_is_a_png(sims):
    ts, sim = sims("cover")
    png = sim.render(64, 48)
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and int.from_bytes(png[16:20], "big") == 64


# -- skills and consistency checks -----------------------------------------------------------

@pytest.mark.parametrize("name,action", [(n, a) for n in BUILT for a in
                                         {"cover": ["PickFromSurface", "PickFromPlace", "PlaceOnPlace", "PlaceOnSurface"],
                                          "blocks": ["Pick", "Unstack", "PutDown", "Stack"],
                                          "handover": ["Pick", "Put", "Handover"],
                                          "storage": ["PutIn", "LiftTogether", "Handover", "Pick", "Put",
                                                      "PutOnCenterTable",
                                                      "PlaceTogetherOnCenterTable", "PlaceTogetherOnBoxBoard"],
                                          "pour": ["PourHalfTopUp", "PourRestTopUp", "PourHalfOverflow",
                                                   "PourRestOverflow"],
                                          "tidy_home": ["Pick", "Put", "PutIn", "TakeOut", "Open", "Close"],
                                          "cook_meal": ["PutIn", "TakeOut", "Open", "Close", "SwitchOnAppliance", "SwitchOn",
                                                        "SwitchOff"]}[n]])
def test_each_skill_realizes_its_reference_model(registry, sims, name, action):
    ts, sim = sims(name)
    model = reference(ts)[action]
    pt, pol = policy_for(registry, ts, SKILL_OF[action].split("(")[0])
    pour = [("left_franka", "left_milk", "left_cup", "left_table"), ("right_franka", "right_milk", "right_cup", "right_table")]
    bindings = {"LiftTogether": [("left_franka", "right_franka", "center_big_box", "center_table")],
                **{a: pour for a in ("PourHalfTopUp", "PourRestTopUp", "PourHalfOverflow", "PourRestOverflow")},
                "Handover": [("left_franka", "right_franka", "left_lego")] if name == "storage" else None,
                "PlaceTogetherOnCenterTable": [("left_franka", "right_franka", "center_big_box")],
                "PlaceTogetherOnBoxBoard": [("left_franka", "right_franka", "center_big_box")]}.get(action)
    ctx = check(model, pt, pol, sim, ts, n_starts=2, seed=11, bindings=bindings and bindings * 2)
    assert len(ctx.outcomes) == 2 and ctx.consistent, ctx.to_text()
    assert all(o.steps > 0 for o in ctx.outcomes)


def test_two_arms_place_together_only_where_both_reach(registry, sims):
    """Why the storage reference places the big box on the center table or the box board only: each
    arm works at its own side table and the center table (the task set's reach), so a side table is
    outside the other arm's workspace."""
    from cabto.core import Parameter

    ts, sim = sims("storage")
    pt, pol = policy_for(registry, ts, "place_together")
    on_center = reference(ts)["PlaceTogetherOnCenterTable"]
    anywhere = replace(on_center, name="PlaceTogether", parameters=on_center.parameters + (Parameter("?s", "surface"),),
                       add=A("On(?b, ?s)", "IsHandEmpty(?l)", "IsHandEmpty(?r)"), description="skill: place_together")
    box = ("left_franka", "right_franka", "center_big_box")
    ctx = check(anywhere, pt, pol, sim, ts, n_starts=4, seed=0,
                bindings=[box + ("left_table",), box + ("right_table",)] * 2)
    # a side table is outside the other arm's workspace (the task set's reach: the edge of its IK reach,
    # where a placement there would succeed now and then)
    assert len(ctx.outcomes) == 4 and ctx.consistent_starts == 0, ctx.to_text()
    assert all("outside" in o.error and "workspace" in o.error for o in ctx.outcomes), ctx.to_text()
    ctx = check(anywhere, pt, pol, sim, ts, n_starts=1, seed=5, bindings=[box + ("center_table",)])
    assert ctx.consistent, ctx.to_text()


def test_an_arm_puts_down_where_it_reaches_but_may_not_reach_what_stands_on_the_shared_table(registry, sims):
    """Storage's center table is shared: an arm puts an item down at a spot it reaches (6 of 6), but an
    item standing there may be beyond its reach (why the reference has no picking from it)."""
    ts, sim = sims("storage")
    ref = reference(ts)
    both = [("right_franka", "right_lego"), ("left_franka", "left_lego")] * 3
    pt, pol = policy_for(registry, ts, "place")
    ctx = check(ref["PutOnCenterTable"], pt, pol, sim, ts, n_starts=6, seed=11, bindings=both)
    assert ctx.consistent_starts == 6, ctx.to_text()
    pt, pol = policy_for(registry, ts, "pick")
    anywhere = replace(ref["Pick"], pre=ref["Pick"].pre - A("On(?r, ?s)"), description="skill: pick")
    ctx = check(anywhere, pt, pol, sim, ts, n_starts=6, seed=11, bindings=[b + ("center_table",) for b in both])
    failed = [o for o in ctx.outcomes if not o.consistent]
    assert failed and all("out of reach" in o.error for o in failed), ctx.to_text()


def test_an_arm_works_only_at_its_own_table(registry, sims):
    """Pour: On(left_franka, left_table) is the left arm's workspace; the right arm's bottle and table
    are outside it (even where the IK would stretch to the table's edge), and nothing moves."""
    from cabto.core import PolicyRef

    ts, sim = sims("pour")
    pt = registry.create("policy", "scripted")
    skills = {s.name: s for s in pt.skills(ts)}
    for skill, args, why in (("pick", ("left_franka", "right_milk", "right_table"), "right_milk is on right_table"),
                             ("pick", ("right_franka", "left_milk", "left_table"), "left_milk is on left_table")):
        sim.reset(ts.init)
        before = sim.observe()
        with pytest.raises(PolicyFailure, match=f"{why}, outside {args[0]}'s workspace"):
            for _ in pt.execute(sim, PolicyRef("scripted", skill, skills[skill].defaults()), args, 6000):
                pass
        assert sim.observe() == before


def test_policy_arguments_are_checked(registry, sims):
    from cabto.core import PolicyRef
    from cabto.plugins import PolicyFailure

    ts, sim = sims("handover")
    pt = registry.create("policy", "scripted")
    cases = [(PolicyRef("scripted", "fly"), ("left_franka",), "no scripted skill named 'fly'"),
             (PolicyRef("scripted", "pick"), ("left_franka", "left_box1"), "pick takes 2 object"),
             (PolicyRef("scripted", "pick"), ("left_franka", "ghost", "left_table"), "no object 'ghost'"),
             (PolicyRef("scripted", "handover"), ("left_franka", "left_franka", "left_box1"), "two different arms"),
             (PolicyRef("scripted", "handover"), ("left_franka", "left_box1"), "takes two arms")]
    for ref, args, message in cases:
        with pytest.raises(PolicyFailure, match=message):
            list(pt.execute(sim, ref, args, 100))
    assert sim.world.budget is None, "the step budget is cleared after a failure"


def test_violated_precondition_fails_with_the_reason(registry, sims):
    ts, sim = sims("cover")
    pt, pol = policy_for(registry, ts, "place")
    wrong = replace(reference(ts)["PlaceOnPlace"], pre=A("IsHandEmpty()", "IsEmpty(?p)"))  # not holding ?x
    ctx = check(wrong, pt, pol, sim, ts, n_starts=2, seed=0)
    assert not ctx.consistent
    assert all(o.error and "does not hold" in o.error for o in ctx.outcomes)
    assert "does not hold" in ctx.to_text()


def test_putting_into_a_closed_container_fails_with_the_reason(registry, sims):
    ts, sim = sims("tidy_home")
    pt, pol = policy_for(registry, ts, "put_in")
    careless = replace(reference(ts)["PutIn"], pre=A("IsHolding(?x)"))  # forgets IsOpened(?c)
    ctx = check(careless, pt, pol, sim, ts, n_starts=6, seed=2, bindings=[("book", "fridge")] * 6)
    closed = [o for o in ctx.outcomes if "IsClosed(fridge)" in o.start]
    opened = [o for o in ctx.outcomes if "IsOpened(fridge)" in o.start]
    assert closed and opened, "the sampled starts vary the lid"
    for o in closed:  # the book lands on the lid: the execution context says what went wrong
        assert not o.consistent and o.missing_adds == ["In(book, fridge)"]
    assert all(o.consistent for o in opened), ctx.to_text()
    assert "expected but not observed: In(book, fridge)" in ctx.to_text()


def test_a_missing_delete_is_caught(registry, sims):
    ts, sim = sims("blocks")
    pt, pol = policy_for(registry, ts, "pick")
    right = reference(ts)["Pick"]
    wrong = replace(right, delete=right.delete - A("On(?x, ?s)"))
    ctx = check(wrong, pt, pol, sim, ts, n_starts=2, seed=4)
    assert ctx.consistent_starts == 0
    for o in ctx.outcomes:
        assert o.error is None and o.unexpected == [f"-On({o.args[0]}, {o.args[1]})"]
    wrong_add = replace(right, add=right.add | A("Clear(?x)"))
    ctx = check(wrong_add, pt, pol, sim, ts, n_starts=1, seed=4)
    assert ctx.outcomes[0].missing_adds == [f"Clear({ctx.outcomes[0].args[0]})"]


def test_images_in_the_execution_context(registry, sims):
    ts, sim = sims("cover")
    pt, pol = policy_for(registry, ts, "pick")
    ctx = check(reference(ts)["PickFromSurface"], pt, pol, sim, ts, n_starts=1, images=True)
    import base64

    o = ctx.outcomes[0]
    assert base64.b64decode(o.before_png)[:4] == b"\x89PNG" and o.before_png != o.after_png


# -- determinism ------------------------------------------------------------------------------

DIGEST = """
import hashlib, json, random, sys
from cabto.io.pddl import bind_to_taskset, load_domain
from cabto.io.taskset import load_taskset, reference_domain_path, resolve_taskset_path
from cabto.plugins import PluginRegistry
from cabto.sim.consistency import check_consistency as check
import pybullet as p
reg = PluginRegistry(entry_points=False)
ts = load_taskset(resolve_taskset_path("blocks"))
sim = reg.create("simulator", "pybullet"); sim.load(ts, seed=5)
pt = reg.create("policy", "scripted")
skills = {s.name: s for s in pt.skills(ts)}
dom = {s.name: s for s in bind_to_taskset(load_domain(reference_domain_path("blocks")), ts).schemas}
out = []
for action, skill in (("Stack", "stack"), ("Unstack", "pick")):
    ctx = check(dom[action], pt, pt.sample(skills[skill], random.Random(1)), sim, ts, n_starts=2, seed=9)
    out.append(ctx.model_dump(exclude={"time_s"}))
poses = [p.getBasePositionAndOrientation(sim.body(n), physicsClientId=sim.world.cid) for n in "abcd"]
print(hashlib.sha256((json.dumps(out, sort_keys=True) + repr(poses)).encode()).hexdigest())
"""


@pytest.mark.slow
def test_same_seed_is_bitwise_identical_in_process_and_in_a_fresh_one():
    runs = [subprocess.run([sys.executable, "-c", DIGEST], capture_output=True, text=True, check=True).stdout.split()[-1]
            for _ in range(2)]
    ns: dict = {}
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        exec(DIGEST, ns)
    assert runs[0] == runs[1] == buf.getvalue().split()[-1]


def test_builtins_are_plugins(registry):
    sim = registry.get("simulator")
    assert sim.name == "pybullet" and sim.provider.plugin == "cabto.pybullet"
    assert registry.get("policy").name == "scripted"
    ts = load_taskset(resolve_taskset_path("blocks"))
    skills = {s.name: [str(x) for x in s.parameters] for s in registry.create("policy", "scripted").skills(ts)}
    assert skills == {"pick": ["x - block", "s - support"], "place": ["x - block", "s - surface"],
                      "stack": ["x - block", "s - block"]}


def test_predicate_roles_come_from_meanings_or_else_names():
    from cabto.scene.english import read_clause, split_name

    def role(name, arity, meaning=""):
        cue = read_clause(meaning, arity) if meaning else None
        if cue is None or cue.role is None:
            cue = read_clause(split_name(name), arity)
        return cue.role if cue is not None else None

    assert role("IsHolding", 1) == "holding" and role("At", 2) == "on"
    assert role("GripperFree", 0) == "handempty" and role("Vacant", 1) == "empty"
    assert role("Q", 0, "the gripper holds nothing") == "handempty"
    assert role("Q", 1, "the robot holds the item") == "holding"
    assert role("Q", 1, "nothing lies on the tray") == "empty"
    assert role("Q", 2, "the item rests on the shelf") == "on"
    assert role("Q", 2, "the toy lies inside the basket") == "in"
    assert role("Q", 1, "the drawer is open") == "open"
    assert role("Q", 1, "a colour") is None
    # a device's state, and a grip, in words no built-in set uses
    assert role("Q", 1, "the gripper grips the labware") == "holding"
    assert role("Gripping", 1) == "holding" and role("Running", 1) == "switchedon"
    assert role("Q", 1, "the centrifuge runs") == "switchedon"
    assert role("Q", 1, "the centrifuge is off") == "switchedoff"
    assert role("Q", 1, "the fan is switched on") == "switchedon"
    cue = read_clause("the pump is not running", 1)  # negated: what holds when it does not run
    assert cue.role == "switchedon" and cue.negated


def test_a_pour_into_a_cup_not_standing_on_the_surface_it_names_is_refused(registry):
    """pour(?x, ?to, ?s) pours into ?to standing on ?s: a tube in a cold-store drawer is refused
    before anything moves (the pour failed out of reach there, and the successes elsewhere taught a
    model without Sits(?to, ?s)); on the bench it pours."""
    import random

    ts = load_taskset(Path(__file__).resolve().parent / "data" / "dev_biolab.yaml")
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        sim.reset(sim.sample_state(A("Gripping(flask)", "Brimming(flask)", "Dry(tube)", "Loaded(tube, cryo)",
                                     "Ajar(cryo)"), random.Random(0)))
        before = sim.observe()
        with pytest.raises(PolicyFailure, match="tube does not stand on rack_bench"):
            _run_skills(registry, ts, sim, [("pour", "flask", "tube", "rack_bench")])
        assert sim.observe() == before
        sim.reset(sim.sample_state(A("Gripping(flask)", "Brimming(flask)", "Dry(tube)", "Sits(tube, rack_bench)"),
                                   random.Random(0)))
        _run_skills(registry, ts, sim, [("pour", "flask", "tube", "rack_bench")])
        assert A("PartFilled(tube)", "PartFilled(flask)") <= sim.observe()
    finally:
        sim.close()


@pytest.mark.parametrize("seed", range(3))
def test_a_put_in_leaves_a_running_appliance_running_and_its_lid_where_it_was(registry, seed):
    """The unseen biolab: a vial put into a running centrifuge with its door open. Carried in at its
    rim's height the vial pressed the button beside the opening (the centrifuge switched off at every
    put-in), and a hand turned across the opening nudged the open lid so far that closing it was out
    of reach; now the centrifuge runs on, the lid stays where it was, and it closes again."""
    import random

    ts = load_taskset(Path(__file__).resolve().parent / "data" / "dev_biolab.yaml")
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        sim.reset(sim.sample_state(A("Ajar(centrifuge)", "Spinning(centrifuge)", "Gripping(vial_2)"), random.Random(seed)))
        angle = sim.lid_angle("centrifuge")
        _run_skills(registry, ts, sim, [("put_in", "vial_2", "centrifuge")])
        assert A("Loaded(vial_2, centrifuge)", "Spinning(centrifuge)", "Ajar(centrifuge)", "Idle()") <= sim.observe()
        assert sim.lid_angle("centrifuge") == pytest.approx(angle, abs=0.03)
        _run_skills(registry, ts, sim, [("close", "centrifuge")])
        assert A("Loaded(vial_2, centrifuge)", "Sealed(centrifuge)", "Spinning(centrifuge)") <= sim.observe()
    finally:
        sim.close()


@pytest.mark.parametrize("seed", range(8))
def test_a_flask_picked_from_a_crowded_bench_leaves_everything_else_standing(registry, seed):
    """The unseen biolab: a flask among vials and a box of tips on one bench, beside a centrifuge.
    The side grasp's whole way in is checked against the neighbours and the fixtures, and turned to
    either side where it would touch one (in one deployment layout of eight the wrist swept the box
    of tips off the bench; turned without looking at the fixtures, it opened the centrifuge's door):
    after the pick everything else is as it was, in each seed's deployment layout."""
    from cabto.deploy.goals import _start

    ts = load_taskset(Path(__file__).resolve().parent / "data" / "dev_biolab.yaml")
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=seed)
        _start(sim, ts.init, seed)
        before = sim.observe()
        _run_skills(registry, ts, sim, [("pick", "flask", "rack_bench")])
        after = sim.observe()
        assert before - after == A("Idle()", "Sits(flask, rack_bench)") and after - before == A("Gripping(flask)")
    finally:
        sim.close()


@pytest.mark.parametrize("seed", range(8))
def test_a_teapot_picked_from_a_crowded_bar_leaves_the_things_beside_it_standing(registry, seed):
    """The unseen cafe: a teapot, a croissant and a spoon on one bar. Vessels are laid out first and
    the others keep out of the side-grasping hand's way (in three of eight deployments of the
    cafe's last goal the hand swept the croissant or the spoon off the bar, and the run could not
    go on): after the pick, both still stand on the bar, in each seed's deployment layout."""
    from cabto.deploy.goals import _start

    ts = load_taskset(Path(__file__).resolve().parent / "data" / "dev_cafe.yaml")
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=seed)
        _start(sim, ts.init, seed)
        assert A("Placed(croissant, bar)", "Placed(spoon, bar)") <= sim.observe()
        _run_skills(registry, ts, sim, [("pick", "teapot", "bar")])
        assert A("Carrying(teapot)", "Placed(croissant, bar)", "Placed(spoon, bar)") <= sim.observe()
    finally:
        sim.close()


def test_a_mobile_robot_the_task_set_names_picks_and_places_with_atoms_that_name_it(registry):
    """The greenhouse said of its robot by name (HandsFree(rover), Toting(rover, basil)): the robot
    is every skill's first argument, and what it does is observed in those atoms."""
    from cabto.core import PolicyRef

    text = (Path(__file__).resolve().parent / "data" / "dev_greenhouse.yaml").read_text()
    for old, new in (("  device: object\n", "  device: object\n  bot: object\n"),
                     ("objects:\n", "objects:\n  rover: {type: bot, description: the mobile robot}\n"),
                     ("HandsFree: {args: []", "HandsFree: {args: [bot]"), ("Toting: {args: [thing]", "Toting: {args: [bot, thing]"),
                     ("- HandsFree()", "- HandsFree(rover)")):
        assert old in text
        text = text.replace(old, new)
    ts = parse_taskset(text, "greenhouse.yaml")
    pt = registry.create("policy", "scripted")
    skills = {s.name: s for s in pt.skills(ts)}
    assert all(s.parameters[0].type == "bot" for s in skills.values())
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        for name, args in (("pick", ("rover", "basil", "rack")), ("place", ("rover", "basil", "potting_bench"))):
            for _ in pt.execute(sim, PolicyRef("scripted", name, skills[name].defaults()), args, 8000):
                pass
            if name == "pick":
                assert A("Toting(rover, basil)") <= sim.observe() and not A("HandsFree(rover)") & sim.observe()
        assert A("HandsFree(rover)", "SetOn(basil, potting_bench)") <= sim.observe()
    finally:
        sim.close()


def test_a_chest_holds_what_a_goal_puts_in_it_and_free_draws_leave_it_room(registry):
    """The unseen pharmacy's cooler, which a goal fills with four packs: with three inside, a fourth
    is put in beside them (a chest was "full" at two). A sampled start puts at most one fewer than
    the cooler holds there unless the start asks for more, so a put-in that a model allows is not
    refused for want of room that none of the task set's predicates can say (one probe start in
    three filled the cooler, and the put-in's consistency checks failed); a fifth is refused."""
    ts = load_taskset(Path(__file__).resolve().parent / "data" / "dev_pharmacy.yaml")
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        assert len(sim.chest_slots("cooler")) == 4
        sim.reset(sim.sample_state(A("Ajar(cooler)", "Clutches(picker, pack_1)", "Chilled(pack_2, cooler)",
                                     "Chilled(pack_3, cooler)", "Chilled(pack_4, cooler)"), random.Random(0)))
        _run_skills(registry, ts, sim, [("put_in", "picker", "pack_1", "cooler")])
        assert A(*(f"Chilled(pack_{i}, cooler)" for i in range(1, 5)), "Unoccupied(picker)") <= sim.observe()
        inside = [sum(1 for a in sim.sample_state(A("Ajar(cooler)", "Clutches(picker, pack_1)"), random.Random(s))
                      if a.predicate == "Chilled") for s in range(40)]
        assert max(inside) == 3 and min(inside) == 0  # free draws do go in, and leave a slot
        full = sim.sample_state(A(*(f"Chilled(pack_{i}, cooler)" for i in (2, 3, 4, 5))), random.Random(0))
        assert sum(1 for a in full if a.predicate == "Chilled") == 4  # asked for, it is filled
        with pytest.raises(UnrealizableState, match="cooler is full"):
            sim.reset(A(*(f"Chilled(pack_{i}, cooler)" for i in (1, 2, 3, 4, 5))))
        # a put-in into the full cooler is refused before anything moves
        sim.reset(sim.sample_state(A("Ajar(cooler)", "Clutches(picker, pack_5)",
                                     *(f"Chilled(pack_{i}, cooler)" for i in (1, 2, 3, 4))), random.Random(0)))
        with pytest.raises(PolicyFailure, match="cooler is full"):
            _run_skills(registry, ts, sim, [("put_in", "picker", "pack_5", "cooler")])
        assert A("Clutches(picker, pack_5)") <= sim.observe()
    finally:
        sim.close()


def test_a_chest_a_goal_fills_with_five_is_built_wider_and_each_is_picked_and_put_in(registry):
    """A goal that puts five packs into the cooler: it is built wider than the three-thing chest, for
    a row of five a hand's thickness apart and as far from its walls as the outer two of three, and
    each of the five is taken out of the full cooler, and the fifth put in beside the other four
    (nearer the walls, a top-down pick from the chest closed on nothing)."""
    text = (Path(__file__).resolve().parent / "data" / "dev_pharmacy.yaml").read_text().replace(
        '  cold: ["Chilled(pack_7, cooler)",', '  five: ["Chilled(pack_1, cooler)", "Chilled(pack_2, cooler)", '
        '"Chilled(pack_3, cooler)", "Chilled(pack_4, cooler)", "Chilled(pack_5, cooler)"]\n'
        '  cold: ["Chilled(pack_7, cooler)",')
    ts = parse_taskset(text, "five.yaml")
    five = A(*(f"Chilled(pack_{i}, cooler)" for i in range(1, 6)))
    sim = registry.create("simulator", "pybullet")
    try:
        sim.load(ts, seed=0)
        assert len(sim.chest_slots("cooler")) == 5 and sim.spec.objects["cooler"].half[1] > 0.2
        assert sim.describe(ts)["objects"]["cooler"]["holds"] == 5  # cabto scene says so
        for x in ("pack_1", "pack_2", "pack_3", "pack_4", "pack_5"):  # every spot of the row, its ends too
            sim.reset(sim.sample_state(five | A("Ajar(cooler)", "Unoccupied(picker)"), random.Random(0)))
            _run_skills(registry, ts, sim, [("pick", "picker", x, "cooler")])
            assert parse_atom(f"Clutches(picker, {x})") in sim.observe(), x
        sim.reset(sim.sample_state((five - A("Chilled(pack_5, cooler)")) | A("Ajar(cooler)", "Clutches(picker, pack_5)"),
                                   random.Random(0)))
        _run_skills(registry, ts, sim, [("put_in", "picker", "pack_5", "cooler")])
        assert five <= sim.observe()
    finally:
        sim.close()
