"""The plugin system: registration, precedence, entry-point discovery, disabling, broken plugins."""

import importlib
import importlib.metadata as md
import json
import random
import re
import textwrap
from pathlib import Path

import pytest

from cabto.core import parse_atom
from cabto.io.taskset import load_taskset, resolve_taskset_path
from cabto.plugins import (
    Planner,
    PlanOutcome,
    PluginError,
    PluginRegistry,
    PolicyFailure,
    Registration,
    UnrealizableState,
    hookimpl,
)
from cabto.plugins.registry import DISABLE_ENV

REPO = Path(__file__).resolve().parent.parent


def example_installed() -> md.Distribution:
    try:
        return md.distribution("cabto-example")
    except md.PackageNotFoundError:
        pytest.fail("the example plugin is not installed: pip install plugins/cabto-example (.ci/run does)")


def make_dist(site: Path, dist: str, module: str, source: str, ep_name: str | None = None) -> None:
    """A real installed distribution (dist-info with entry_points.txt) on a sys.path folder."""
    info = site / f"{dist}-1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(f"[cabto]\n{ep_name or dist} = {module}\n")
    (site / f"{module}.py").write_text(textwrap.dedent(source))


@pytest.fixture
def site(tmp_path, monkeypatch):
    d = tmp_path / "site"
    d.mkdir()
    monkeypatch.syspath_prepend(str(d))
    importlib.invalidate_caches()
    yield d
    importlib.invalidate_caches()


# -- built-ins -----------------------------------------------------------------

def test_builtins_register_through_the_hooks():
    reg = PluginRegistry(entry_points=False)
    assert reg.names("planner") == ["auto", "bt-expansion", "fast-downward", "pyperplan"]
    assert reg.names("exporter") == ["ascii", "dot", "xml"]
    e = reg.get("planner")  # the default
    assert e.name == "auto" and e.provider.builtin and e.provider.plugin == "cabto.planners"
    assert reg.problems == []
    assert isinstance(reg.create("planner", "fast-downward"), Planner)


def test_unknown_name_lists_what_is_available():
    reg = PluginRegistry(entry_points=False)
    with pytest.raises(PluginError, match=r"no planner named 'nope' \(available: auto, bt-expansion, fast-downward"):
        reg.get("planner", "nope")
    with pytest.raises(PluginError, match="no simulator named 'x' \\(no simulator is installed\\)"):
        PluginRegistry(entry_points=False, builtins=False).get("simulator", "x")
    with pytest.raises(PluginError, match="unknown plugin kind"):
        reg.get("robot", "x")
    with pytest.raises(PluginError, match="no default exporter; name one"):
        reg.get("exporter")


# -- the example plugin, through its real entry point -----------------------------

def test_example_plugin_is_discovered_through_its_entry_point():
    dist = example_installed()
    eps = [ep for ep in dist.entry_points if ep.group == "cabto"]
    assert [(ep.name, ep.value) for ep in eps] == [("example", "cabto_example.plugin")]
    reg = PluginRegistry()
    for kind, name in (("simulator", "symbolic"), ("policy", "domain-action"), ("lm", "pddl-oracle")):
        e = reg.get(kind, name)
        assert e.provider.plugin == "example"
        assert (e.provider.distribution, e.provider.version) == ("cabto-example", dist.version)
    assert reg.get("simulator", "symbolic").registration.capabilities == {"symbolic"}


def test_example_plugin_is_selectable_and_works():
    example_installed()
    reg = PluginRegistry()
    ts = load_taskset(resolve_taskset_path("cover"))
    sim = reg.create("simulator", "symbolic")
    policies = reg.create("policy", "domain-action")
    lm = reg.create("lm", "pddl-oracle")
    assert policies.supports(sim)
    sim.load(ts, seed=0)
    assert sim.observe() == ts.init
    skills = {s.name: s for s in policies.skills(ts)}
    assert skills, "the cover domain's actions are the skills"
    from cabto.plugins import ProposalRequest

    models = lm.propose_models(ProposalRequest(ts, tuple(skills.values())))
    assert {m.name for m in models} == set(skills)
    # Execute a plan found by BT Expansion on the proposed models, step by step, in the simulator.
    from cabto.bt.nodes import execute
    from cabto.planning.expansion import bt_expansion
    from cabto.planning.instantiate import instantiate

    task = ts.task("hard")
    res = bt_expansion(instantiate(ts.domain(models), task))
    assert res.solved
    for action in execute(res.tree, task.init).actions:
        schema_name, args = action.schema, action.args
        ref = policies.sample(skills[schema_name], random.Random(0))
        assert sum(policies.execute(sim, ref, args, max_steps=10)) == 1
    assert task.goal <= sim.observe()
    # A policy whose preconditions do not hold fails with a reason, not a crash.
    sim.reset(ts.init)
    first = execute(res.tree, task.init).actions[-1]
    with pytest.raises(PolicyFailure, match="cannot run here"):
        list(policies.execute(sim, policies.sample(skills[first.schema], random.Random(0)), first.args, 10))
    with pytest.raises(UnrealizableState):
        sim.reset(frozenset({parse_atom("On(nothing, nowhere)")}))
    state = sim.sample_state(frozenset(task.goal), random.Random(1))
    assert task.goal <= state


def test_cli_lists_plugins_with_providers(cli):
    dist = example_installed()
    code, out, err = cli("plugins")
    assert code == 0, err
    line = next(ln for ln in out.splitlines() if ln.split()[:2] == ["simulator", "symbolic"])
    assert f"cabto-example {dist.version} (example)" in line
    assert re.search(r"planner\s+auto \*\s+the default: BT Expansion", out)
    assert "built-in (cabto.planners)" in out
    code, out, _ = cli("plugins", "--json", "--kind", "lm")
    rows = json.loads(out)["registrations"]
    assert [(r["kind"], r["name"], r["provider"]) for r in rows] == [
        ("lm", "litellm", "built-in"), ("lm", "offline", "built-in"),
        ("lm", "pddl-oracle", f"cabto-example {dist.version}")]
    code, out, err = cli("plugins", "--kind", "robots")
    assert code == 2 and "unknown kind" in err


def test_disable_plugin_by_option_and_environment(cli, monkeypatch):
    example_installed()
    code, out, err = cli("--disable-plugin", "example", "plugins")
    assert code == 0 and "symbolic" not in out and "bt-expansion" in out
    monkeypatch.setenv(DISABLE_ENV, "example, cabto.exporters")
    code, out, _ = cli("plugins", "--json")
    names = {r["name"] for r in json.loads(out)["registrations"]}
    assert "symbolic" not in names and "xml" not in names and "bt-expansion" in names
    reg = PluginRegistry(disabled=["example"])
    with pytest.raises(PluginError, match="disabled plugins: example"):
        reg.get("simulator", "symbolic")
    code, out, err = cli("--disable-plugin", "no-such-plugin", "plugins")
    assert code == 0 and "--disable-plugin no-such-plugin: no plugin has this name" in err


# -- precedence ------------------------------------------------------------------

class FirstActionPlanner(Planner):
    def plan(self, domain, task, **kw):
        return PlanOutcome("unsolvable")


def test_third_party_takes_precedence_over_a_builtin(site, cli):
    make_dist(site, "fancy-planner", "fancy_planner_mod", """
        from cabto.plugins import Registration, hookimpl, Planner, PlanOutcome

        class Never(Planner):
            def plan(self, domain, task, **kw):
                return PlanOutcome("refused by fancy")

        @hookimpl
        def cabto_planners():
            return [Registration("planner", "auto", Never, "a replacement of the default planner")]
    """, ep_name="fancy")
    reg = PluginRegistry()
    e = reg.get("planner", "auto")
    assert e.provider.distribution == "fancy-planner"
    assert [p.plugin for p in e.shadowed] == ["cabto.planners"]
    assert reg.create("planner").plan(None, None).status == "refused by fancy"
    code, out, err = cli("plugins")
    assert "replaces cabto.planners (built-in)" in out
    # The replacement is what `cabto plan` runs; disabling it brings the built-in back.
    code, out, err = cli("plan", "cover", "--goal", "easy", "--out", str(site / "o"))
    assert code == 0 and "easy: refused by fancy" in err
    code, out, err = cli("--disable-plugin", "fancy", "plan", "cover", "--goal", "easy", "--out", str(site / "o"))
    assert code == 0 and "easy: solved" in err


def test_in_process_plugins_and_name_clash():
    class P:
        @hookimpl
        def cabto_planners(self):
            return [Registration("planner", "first-action", FirstActionPlanner, "test planner")]

    reg = PluginRegistry(entry_points=False, plugins=[("mine", P()), ("mine", P())])
    assert reg.get("planner", "first-action").provider.plugin == "mine"
    assert len(reg.problems) == 1 and "the plugin name 'mine' is already taken" in str(reg.problems[0])


# -- broken plugins ---------------------------------------------------------------

BROKEN = {
    "import-error": ("import nonexistent_module_xyz\n", r"failed to import: ModuleNotFoundError: No module named 'nonexistent_module_xyz'"),
    "hook-raises": ("""
        from cabto.plugins import hookimpl
        @hookimpl
        def cabto_simulators():
            raise RuntimeError("no licence")
    """, r"cabto_simulators\(\) failed: RuntimeError: no licence"),
    "wrong-return": ("""
        from cabto.plugins import hookimpl
        @hookimpl
        def cabto_simulators():
            return {"name": "sim"}
    """, r"cabto_simulators\(\) returned dict; expected a list of Registration"),
    "wrong-item": ("""
        from cabto.plugins import hookimpl
        @hookimpl
        def cabto_simulators():
            return [("simulator", "sim")]
    """, r"returned a tuple .*expected cabto.plugins.Registration"),
    "wrong-kind": ("""
        from cabto.plugins import hookimpl, Registration
        @hookimpl
        def cabto_simulators():
            return [Registration("planner", "p", lambda: None, "misfiled")]
    """, r"returned 'p' of kind 'planner'; this hook registers kind 'simulator'"),
    "missing-method": ("""
        from cabto.plugins import hookimpl, Registration
        class HalfSim:
            def load(self, taskset, seed=0): pass
            def observe(self): return frozenset()
        @hookimpl
        def cabto_simulators():
            return [Registration("simulator", "half", HalfSim, "half a simulator")]
    """, r"simulator 'half': class HalfSim does not implement close\(\), observable_predicates\(\), render\(\), "
         r"reset\(\), sample_state\(\), steps\(\) of Simulator"),
    "bad-registration": ("""
        from cabto.plugins import hookimpl, Registration
        @hookimpl
        def cabto_lm_backends():
            return [Registration("lm", "9lives", object, "bad name")]
    """, r"cabto_lm_backends\(\) failed: PluginError: registration name '9lives'"),
    "typo-hook": ("""
        from cabto.plugins import hookimpl
        @hookimpl
        def cabto_simulator():
            return []
    """, r"defines cabto_simulator\(\), which is not a cabto hook"),
    "bad-signature": ("""
        from cabto.plugins import hookimpl
        @hookimpl
        def cabto_planners(taskset):
            return []
    """, r"cannot be registered: .*cabto_planners.*taskset"),
}


@pytest.mark.parametrize("case", sorted(BROKEN))
def test_broken_plugin_is_one_clear_problem(site, case):
    source, message = BROKEN[case]
    module = "broken_" + case.replace("-", "_")
    make_dist(site, f"broken-{case}", module, source, ep_name=case)
    reg = PluginRegistry()
    mine = [p for p in reg.problems if p.provider.plugin == case]
    assert len(mine) == 1, reg.problems
    text = str(mine[0])
    assert text.startswith(f"plugin '{case}' (distribution broken-{case} 1.0): ")
    assert re.search(message, text), text
    # Everything else still works.
    assert reg.names("planner") == ["auto", "bt-expansion", "fast-downward", "pyperplan"]


def test_broken_plugin_does_not_take_down_other_commands(site, cli, tmp_path):
    make_dist(site, "broken-x", "broken_x_mod", "raise ImportError('libfoo.so not found')\n", ep_name="brokenx")
    code, out, err = cli("plan", "cover", "--goal", "easy", "--out", str(tmp_path / "o"))
    assert code == 0, err
    assert "warning: plugin 'brokenx' (distribution broken-x 1.0): failed to import: ImportError: libfoo.so" in err
    assert (tmp_path / "o" / "bt" / "easy.xml").is_file()
    code, out, err = cli("validate", str(REPO / "tasksets" / "cover.yaml"))
    assert code == 0 and "brokenx" not in err, "commands that need no plugin do not load them"
    code, out, err = cli("plugins")
    assert code == 0 and "bt-expansion" in out and "brokenx" in err
    code, out, err = cli("--disable-plugin", "brokenx", "plugins")
    assert code == 0 and "brokenx" not in err


def test_factory_result_is_checked_against_its_interface():
    class Bad:
        pass

    class P:
        @hookimpl
        def cabto_simulators(self):
            return [Registration("simulator", "bad", lambda: Bad(), "returns the wrong thing"),
                    Registration("simulator", "boom", lambda: 1 / 0, "fails to build"),
                    Registration("simulator", "opts", lambda: Bad(), "takes no options")]

    reg = PluginRegistry(entry_points=False, plugins=[("p", P())])
    with pytest.raises(PluginError, match=r"simulator 'bad' of plugin 'p' .* made a Bad, which lacks close\(\)"):
        reg.create("simulator", "bad")
    with pytest.raises(PluginError, match="could not be created: ZeroDivisionError"):
        reg.create("simulator", "boom")
    with pytest.raises(PluginError, match=r"does not accept these options \(gravity\)"):
        reg.create("simulator", "opts", gravity=1)


def test_registration_fields_are_validated():
    with pytest.raises(PluginError, match="kind 'robot' is not one of"):
        Registration("robot", "x", object, "d")
    with pytest.raises(PluginError, match="is not callable"):
        Registration("lm", "x", 3, "d")
    with pytest.raises(PluginError, match="one non-empty line"):
        Registration("lm", "x", object, "two\nlines")
    with pytest.raises(PluginError, match="collection of strings"):
        Registration("lm", "x", object, "d", capabilities="vision")
    assert Registration("lm", "x", object, "d", capabilities=["a"]).capabilities == frozenset({"a"})


# -- the tutorial stays true --------------------------------------------------------

def test_plugin_tutorial_code_is_the_example_plugins():
    doc = (REPO / "docs" / "plugins.md").read_text()
    blocks = re.findall(r"<!-- file: (\S+) -->\n```\w*\n(.*?)```", doc, re.S)
    assert len(blocks) >= 3
    for path, code in blocks:
        source = (REPO / path).read_text()
        assert code in source, f"docs/plugins.md shows code that is not in {path}"
