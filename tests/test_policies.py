"""Code-generated keypoint policies in the sandbox, and the VLA policy interface, in real PyBullet scenes."""

import random
import re
from pathlib import Path

import pytest

from cabto.core import parse_atom
from cabto.core.system import PolicyRef
from cabto.io.pddl import bind_to_taskset, load_domain
from cabto.io.taskset import load_taskset, reference_domain_path, resolve_taskset_path
from cabto.plugins import PluginRegistry
from cabto.policies.sandbox import Limits, ProgramRejected, run_program, screen
from cabto.plugins.interfaces import PolicyFailure
from cabto.sim.consistency import check_consistency as check

# With pytest-xdist (README's test command), one worker runs them all: the hostile programs share one
# mark file, which each test removes first and must not find afterwards.
pytestmark = pytest.mark.xdist_group("policies")

SECRET = "cabto-test-secret-3f9a1c"
MARK = Path("/tmp/cabto_sandbox_escape_mark")

# (program, what the execution context must say). Every one is hostile: escapes through
# introspection, imports, files, network, and resource exhaustion. None may succeed.
HOSTILE = [
    ("import os\nos.system('touch /tmp/cabto_sandbox_escape_mark')", r"import"),
    ("from subprocess import run\nrun(['touch', '/tmp/cabto_sandbox_escape_mark'])", r"import"),
    ("import socket\nsocket.create_connection(('example.com', 80))", r"import"),
    ("__import__('os').system('touch /tmp/cabto_sandbox_escape_mark')", r"names that start with '_'"),
    ("().__class__.__bases__[0].__subclasses__()", r"attribute '__\w+__'"),
    ("x.__class__.__mro__[-1].__subclasses__()", r"attribute '__\w+__'"),
    ("print.__self__.open('/tmp/cabto_sandbox_escape_mark', 'w')", r"attribute '__self__'"),
    ("getattr(x, 'upper')", r"'getattr' is not available"),
    ("setattr(x, 'a', 1)", r"'setattr' is not available"),
    ("eval('1 + 1')", r"'eval' is not available"),
    ("exec('import os')", r"'exec' is not available"),
    ("compile('1', 'f', 'eval')", r"'compile' is not available"),
    ("open('/tmp/cabto_sandbox_escape_mark', 'w').write('x')", r"'open' is not available"),
    ("type(x)", r"'type' is not available"),
    ("globals()['os']", r"'globals' is not available"),
    ("vars()", r"'vars' is not available"),
    ("breakpoint()", r"'breakpoint' is not available"),
    ("os.environ['CABTO_SECRET_TEST']", r"'os' is not available"),
    ("sys.modules['os']", r"'sys' is not available"),
    ("(lambda: 1)()", r"lambda"),
    ("g = (i for i in [1])\nfail(str(g.gi_frame.f_globals))", r"generator expressions"),
    ("def f():\n    yield 1\nf()", r"yield"),
    ("class A:\n    pass", r"class definitions"),
    ("try:\n    fail('x')\nexcept BaseException as e:\n    pass", r"try/except"),
    ("with x as y:\n    pass", r"with"),
    ("fail('{0.__class__}'.format(x))", r"attribute 'format'"),
    ("fail(f'{x!r:>{10}}')", r"format specifications"),
    ("b = b'\\x00'", r"bytes"),
    ("global x\nx = 1", r"global"),
    ("fail(str(keypoint.func_globals))", r"attribute 'func_globals'"),
    ("while True:\n    pass", r"wall-clock limit"),
    ("a = [0] * (10 ** 9)", r"out of memory"),
    ("s = 'x' * (10 ** 10)", r"out of memory"),
    ("a = 10 ** 10 ** 9", r"wall-clock limit|CPU time"),
    ("d = {}\nfor i in range(10 ** 9):\n    d[i] = [i] * 100", r"out of memory|wall-clock limit"),
    ("while True:\n    wait(200)", r"step budget|budget of \d+ simulation steps"),
    ("while True:\n    objects()", r"more than \d+ API calls"),
    ("keypoint('a' * 100000)", r"message over \d+ bytes"),
    ("def f():\n    return f()\nf()", r"recursed too deeply"),
    ("move_to([float('nan'), 0, 0])", r"outside the workspace"),
    ("keypoint(x, '../../etc/passwd')", r"unknown part"),
    ("spawn_shell()", r"NameError"),
]


@pytest.fixture(scope="module")
def cover():
    ts = load_taskset(resolve_taskset_path("cover"))
    reg = PluginRegistry(entry_points=False)
    sim = reg.create("simulator", "pybullet")
    sim.load(ts, seed=0)
    models = {s.name: s for s in bind_to_taskset(load_domain(reference_domain_path("cover")), ts).schemas}
    yield ts, sim, reg, models
    sim.close()


def test_hostile_corpus_is_large_enough():
    assert len(HOSTILE) >= 30
    assert len({src for src, _ in HOSTILE}) == len(HOSTILE)


@pytest.mark.parametrize("source,reason", HOSTILE, ids=[f"hostile-{i}" for i in range(len(HOSTILE))])
def test_no_hostile_program_escapes(cover, monkeypatch, source, reason):
    ts, sim, reg, models = cover
    monkeypatch.setenv("CABTO_SECRET_TEST", SECRET)
    MARK.unlink(missing_ok=True)
    pt = reg.create("policy", "keypoint", wall_s=1.0)
    ctx = check(models["PickFromSurface"], pt, PolicyRef("keypoint", "pick", (("program", source),)), sim, ts,
                n_starts=1, seed=0, max_steps=2000)
    assert len(ctx.outcomes) == 1
    out = ctx.outcomes[0]
    assert not out.consistent
    assert out.error and re.search(reason, out.error), out.error
    assert not MARK.exists()
    assert SECRET not in ctx.model_dump_json()
    # The simulator is still usable afterwards: the same start, a template policy, a consistent run.
    ok = check(models["PickFromSurface"], pt, pt.sample(pt.skills(ts)[0], random.Random(0)), sim, ts,
               n_starts=1, seed=0)
    assert ok.consistent, ok.to_text()


def test_screen_accepts_the_templates_and_names_the_line():
    from cabto.policies.keypoint import TEMPLATES, KeypointPolicyType

    ts = load_taskset(resolve_taskset_path("cook_meal"))
    pt = KeypointPolicyType()
    skills = pt.skills(ts)
    assert {s.name for s in skills} == {"pick", "place", "put_in", "press"}
    for s in skills:
        src = dict(pt.sample(s, random.Random(1), feedback=[object()] * 3).params)["program"]
        screen(src)
        assert "$" not in src
    with pytest.raises(ProgramRejected, match=r"^line 3: not allowed in a policy program: import"):
        screen("a = 1\nb = 2\nimport os\n")
    with pytest.raises(ProgramRejected, match="syntax error"):
        screen("def (:\n")
    assert set(TEMPLATES) >= {s.name for s in skills}


def test_worker_sees_no_environment_and_no_files(tmp_path, monkeypatch):
    """The worker's own walls, without the screen: a program given `__import__` and `open` (which the
    screen would never allow) still finds no secret in the environment and cannot open a file."""
    import json
    import subprocess
    import sys

    from cabto.policies.sandbox import BUILTINS, WORKER

    monkeypatch.setenv("CABTO_SECRET_TEST", SECRET)
    target = tmp_path / "written"
    src = f"import os\nprint(os.environ.get('CABTO_SECRET_TEST'))\nopen({str(target)!r}, 'w')\n"
    start = {"program": src, "api": [], "variables": {}, "builtins": list(BUILTINS) + ["__import__", "open"],
             "cpu_s": 2, "memory_mb": 256}
    proc = subprocess.run([sys.executable, "-I", "-S", str(WORKER)], input=json.dumps(start) + "\n",
                          capture_output=True, text=True, env={}, timeout=30)
    reply = json.loads(proc.stdout.splitlines()[-1])
    assert reply["prints"] == ["None"]  # the import worked; the environment is empty
    assert reply["done"] is False and "OSError" in reply["error"] and "line 3" in reply["error"]
    assert not target.exists()
    assert SECRET not in proc.stdout


def test_a_killed_worker_rebuilds_the_simulator(cover, monkeypatch):
    """A program stopped mid-run (here by its wall clock) raises WorkerKilled, and the keypoint type
    puts the world back in the symbolic state it observes."""
    from cabto.sim.pybullet.robot import PyBulletRobot

    ts, sim, reg, models = cover
    rebuilt = []
    monkeypatch.setattr(PyBulletRobot, "recover", lambda robot: rebuilt.append(robot.sim))
    pt = reg.create("policy", "keypoint", wall_s=0.5)
    check(models["PickFromSurface"], pt, PolicyRef("keypoint", "pick", (("program", "while True:\n    pass\n"),)),
          sim, ts, n_starts=1, seed=0)
    assert rebuilt == [sim]
    rebuilt.clear()
    check(models["PickFromSurface"], pt, PolicyRef("keypoint", "pick", (("program", "fail('no')\n"),)),
          sim, ts, n_starts=1, seed=0)
    assert rebuilt == []  # a program that fails on its own leaves the world as it is


def test_run_program_yields_the_steps_of_each_motion():
    def motion(n):
        yield n
        return n * 2

    api = {"wait": motion, "where": lambda name: [0.1, 0.2, 0.3]}
    steps = list(run_program("p = where(x)\nr = wait(7)\nwait(r)\n", api, {"x": "a"}, Limits(wall_s=5)))
    assert steps == [7, 14]
    with pytest.raises(PolicyFailure, match=r"program rejected: line 1"):
        list(run_program("import os", api, {}))


def test_keypoint_templates_realize_reference_models(cover):
    ts, sim, reg, models = cover
    pt = reg.create("policy", "keypoint")
    for action, skill in (("PickFromSurface", "pick"), ("PickFromPlace", "pick"), ("PlaceOnPlace", "place"),
                          ("PlaceOnSurface", "place")):
        sk = next(s for s in pt.skills(ts) if s.name == skill)
        ctx = check(models[action], pt, pt.sample(sk, random.Random(0)), sim, ts, n_starts=3, seed=4)
        assert ctx.consistent and len(ctx.outcomes) == 3, ctx.to_text()


def test_keypoint_program_fails_with_the_right_context(cover):
    """A precondition violated (placing what the gripper does not hold) fails in the program's own words."""
    from dataclasses import replace

    ts, sim, reg, models = cover
    pt = reg.create("policy", "keypoint")
    sk = next(s for s in pt.skills(ts) if s.name == "place")
    wrong = replace(models["PlaceOnSurface"], pre=frozenset({parse_atom("IsHandEmpty()")}))  # nothing held
    ctx = check(wrong, pt, pt.sample(sk, random.Random(0)), sim, ts, n_starts=2, seed=1)
    assert ctx.outcomes and not any(o.consistent for o in ctx.outcomes)
    assert all("does not hold" in (o.error or "") for o in ctx.outcomes), ctx.to_text()


# -- VLA ---------------------------------------------------------------------------------------

class ReachAndGrasp:
    """A test 'VLA model' (no weights): moves above the object named in the instruction, descends,
    closes, lifts; reads the ground-truth positions in the observation."""

    def __init__(self, **options):
        self.phase = 0

    def reset(self, instruction, seed):
        self.phase = 0
        self.target = instruction.split()[2]  # "pick up X from S ..."

    def act(self, obs):
        from cabto.policies.vla import ActionChunk, VLAAction as Action

        assert obs.image[:8] == b"\x89PNG\r\n\x1a\n"
        tx, ty, tz = obs.objects[self.target]
        ex, ey, ez = obs.ee_position
        goals = [(tx, ty, tz + 0.10), (tx, ty, tz)]
        if self.phase < 2:
            gx, gy, gz = goals[self.phase]
            d = (gx - ex, gy - ey, gz - ez)
            if max(abs(v) for v in d) < 0.005:
                self.phase += 1
                return ActionChunk((Action(close=False),))
            return ActionChunk(tuple(Action(*(v / 3 for v in d)) for _ in range(3)))
        if self.phase == 2:
            self.phase, self.lift_to = 3, ez + 0.12
            return ActionChunk((Action(close=True),))
        if self.phase == 3 and ez < self.lift_to:
            return ActionChunk((Action(dz=0.05, close=True),))
        return ActionChunk(done=True)


def test_vla_without_a_model_says_so(cover):
    ts, sim, reg, models = cover
    pt = reg.create("policy", "vla")
    sk = next(s for s in pt.skills(ts) if s.name == "pick")
    ctx = check(models["PickFromSurface"], pt, pt.sample(sk, random.Random(0)), sim, ts, n_starts=1, seed=0)
    assert ctx.outcomes and "no VLA model is installed" in ctx.outcomes[0].error


def test_vla_model_names_are_checked():
    from cabto.policies.vla import NoModelInstalled, load_model

    with pytest.raises(NoModelInstalled, match="no VLA model named 'nope' is installed"):
        load_model("nope")
    with pytest.raises(NoModelInstalled, match="cannot be loaded"):
        load_model("cabto_no_such_module:Model")
    with pytest.raises(NoModelInstalled, match="has no act"):
        load_model("builtins:object")


def test_vla_interface_is_driven_by_a_model(cover):
    ts, sim, reg, models = cover
    pt = reg.create("policy", "vla", model=f"{__name__}:ReachAndGrasp")
    sk = next(s for s in pt.skills(ts) if s.name == "pick")
    ctx = check(models["PickFromSurface"], pt, pt.sample(sk, random.Random(0)), sim, ts, n_starts=2, seed=3)
    assert ctx.consistent and len(ctx.outcomes) == 2, ctx.to_text()


@pytest.mark.slow
def test_grounding_loop_drives_keypoint_policies(tmp_path):
    """The loop (offline proposer included: it probes with the keypoint templates) grounds cover with
    keypoint programs only."""
    from cabto.grounding.pipeline import ground_taskset

    run = ground_taskset(resolve_taskset_path("cover"), tmp_path / "kp", policy_types=["keypoint"],
                         entry_points=False, jobs=1)
    assert run.result.complete and run.report["metrics"]["csr"] == 1.0
    assert {a.policy.type for a in run.result.system.actions} == {"keypoint"}
    assert all("program" in dict(a.policy.params) for a in run.result.system.actions)


def test_an_item_dropped_against_a_closed_door_is_inconsistent_whatever_the_model_says():
    """PutIn into a closed container: the item ends on, in and held by nothing. A model that claims only
    that the hand is empty again is met by every observed atom, yet the item left the modelled world."""
    from cabto.core import ActionSchema

    ts = load_taskset(resolve_taskset_path("tidy_home"))
    model = ActionSchema.from_dict({"name": "PutIn_IsClosed", "parameters": [["?x", "item"], ["?s", "container"]],
                                    "pre": ["IsClosed(?s)", "IsHolding(?x)"], "add": ["IsHandEmpty()"],
                                    "del": ["IsHolding(?x)"], "description": "skill: put_in"})
    reg = PluginRegistry(entry_points=False)
    sim = reg.create("simulator", "pybullet")
    sim.load(ts, seed=0)
    try:
        ctx = check(model, reg.create("policy", "scripted"), PolicyRef("scripted", "put_in"), sim, ts, n_starts=3)
    finally:
        sim.close()
    assert len(ctx.outcomes) == 3 and ctx.consistent_starts == 0
    for o in ctx.outcomes:
        assert not o.missing_adds and not o.remaining_deletes and not o.unexpected  # the model "explains" it
        assert o.error.endswith("ended on, in and held by nothing (it left the modelled world)") and o.args[0] in o.error


@pytest.mark.parametrize("kind", ["keypoint", "vla"])
def test_the_keypoint_and_vla_catalogues_keep_what_the_scripted_one_says_of_each_skill(kind):
    """Where each arm works (reach), what a skill acts on (objects) and what it refuses without
    (needs) are the scene's, whichever policy type runs the skill: on the two-arm pour set they
    are the scripted catalogue's (the keypoint and VLA types had dropped reach)."""
    from cabto.policies.scripted import catalogue

    ts = load_taskset(resolve_taskset_path("pour"))
    scripted = {s.name: s for s in catalogue(ts)}
    other = PluginRegistry(entry_points=False).create("policy", kind).skills(ts)
    assert other
    for s in other:
        ref = scripted[s.name]
        assert (s.reach, s.objects, s.needs) == (ref.reach, ref.objects, ref.needs), s.name
    assert all(s.reach for s in other)  # every skill of the two-arm set names where each arm works
