"""Commands of the ``cabto`` CLI (typer)."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import List, Optional

import typer

from cabto import __version__
from cabto.errors import CabtoError, InputError

app = typer.Typer(
    name="cabto",
    help="Ground behavior-tree systems for robot manipulation (CABTO, AAAI 2026).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)
export_app = typer.Typer(help="Export a task set (and action models) to other formats.", no_args_is_help=True)
import_app = typer.Typer(help="Import other formats into cabto task sets.", no_args_is_help=True)
schema_app = typer.Typer(help="Print the JSON Schema of a cabto file format.", no_args_is_help=True)
app.add_typer(export_app, name="export")
app.add_typer(import_app, name="import")
app.add_typer(schema_app, name="schema")


def _err():
    from rich.console import Console

    return Console(stderr=True, highlight=False)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"cabto {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Show the version."),
    debug: bool = typer.Option(False, "--debug", help="Show tracebacks for errors."),
    disable_plugin: Optional[List[str]] = typer.Option(
        None, "--disable-plugin", metavar="NAME",
        help="Do not load the plugin NAME (repeatable; also CABTO_DISABLE_PLUGINS=NAME,NAME)."),
) -> None:
    """cabto: complete and consistent BT systems from task sets."""
    global _disabled, _registry
    # Only remembered here: the plugin machinery is imported by the commands that use it, so
    # commands without plugins start without it. Resetting also serves in-process callers.
    _disabled = tuple(disable_plugin or ())
    _registry = None


_disabled: tuple[str, ...] = ()
_registry = None


def registry():
    """This invocation's plugin registry (built on first use), with one warning on stderr for
    each plugin that failed to load."""
    global _registry
    if _registry is None:
        from cabto.plugins.registry import PluginRegistry, disabled_from_env

        _registry = PluginRegistry(disabled=disabled_from_env() + _disabled)
        for problem in _registry.problems:
            print(f"warning: {problem}", file=sys.stderr)
    return _registry


# -- tasksets / schema ---------------------------------------------------------

@app.command("tasksets")
def tasksets_cmd() -> None:
    """List the built-in task sets, one per line."""
    from cabto.io.taskset import builtin_taskset_dir, builtin_taskset_names, load_taskset

    for name in builtin_taskset_names():
        ts = load_taskset(builtin_taskset_dir() / f"{name}.yaml")
        first = " ".join(ts.description.split())
        first = first.split(". ")[0].rstrip(".")
        typer.echo(f"{name:<10} {ts.platform.value:<10} {len(ts.objects):>2} objects "
                   f"{len(ts.goals)} goals  {first}")


@schema_app.command("taskset")
def schema_taskset() -> None:
    """Print the JSON Schema of task-set files."""
    from cabto.io.taskset import taskset_json_schema

    typer.echo(json.dumps(taskset_json_schema(), indent=2))


# -- validate ------------------------------------------------------------------

def _validate_one(path: Path, domains: dict[str, tuple[Path, str]]) -> str:
    from cabto.io.files import read_text

    if path.suffix in (".yaml", ".yml"):
        from cabto.io.taskset import load_taskset

        ts = load_taskset(path)
        return f"task set {ts.name!r}: {len(ts.objects)} objects, {len(ts.predicates)} predicates, {len(ts.goals)} goals"
    text = read_text(path, "file")
    from cabto.io import pddl as P

    kind = P.pddl_file_kind(text)
    if kind == "domain":
        d = P.parse_domain(text, str(path))
        return f"PDDL domain {d.name!r}: {len(d.predicates)} predicates, {len(d.schemas)} actions"
    if kind == "problem":
        dname = P.domain_name_of_problem(text)
        found = domains.get(dname or "")
        if found is None and (path.parent / "domain.pddl").is_file():
            dpath = path.parent / "domain.pddl"
            found = (dpath, read_text(dpath, "PDDL domain file"))
        if found is None:
            raise InputError(f"no domain for this problem (domain {dname!r}); give its domain file too", file=str(path))
        dpath, dtext = found
        model = P.load_pddl(dpath, [path])
        t = model.tasks[0]
        return f"PDDL problem {t.name!r} for domain {model.domain.name!r}: {len(t.objects)} objects, {len(t.goal)} goal atoms"
    if path.suffix == ".pddl" or text.lstrip().startswith("("):
        raise InputError("not a PDDL domain or problem: expected '(define (domain ...' or '(define (problem ...'",
                         file=str(path), line=1)
    from cabto.io.taskset import parse_taskset

    ts = parse_taskset(text, str(path))
    return f"task set {ts.name!r}: {len(ts.objects)} objects, {len(ts.goals)} goals"


@app.command("validate")
def validate_cmd(paths: List[Path] = typer.Argument(..., help="Task-set files (.yaml) and PDDL files.")) -> None:
    """Check task-set and PDDL files; one line per file. Exit 1 if any is invalid.

    A PDDL problem is checked against a domain file given alongside it (matched
    by the domain's name) or the domain.pddl in its folder.
    """
    from cabto.io.files import read_text

    domains: dict[str, tuple[Path, str]] = {}
    for p in paths:
        if p.suffix == ".pddl" and p.is_file():
            try:
                text = read_text(p)
            except CabtoError:
                continue
            from cabto.io.pddl import domain_name_of, pddl_file_kind

            if pddl_file_kind(text) == "domain":
                domains[domain_name_of(text)] = (p, text)
    failed = 0
    for p in paths:
        try:
            typer.echo(f"ok: {p}: {_validate_one(p, domains)}")
        except CabtoError as e:
            failed += 1
            print(f"error: {e.located(file=str(p)).format()}", file=sys.stderr)
    if failed:
        raise typer.Exit(1)


# -- export / import -----------------------------------------------------------

def load_taskset_arg(spec: str):
    from cabto.io.taskset import load_taskset, resolve_taskset_path

    return load_taskset(resolve_taskset_path(spec))


def load_domain_for(ts, domain: Optional[Path]):
    """The action models for ``ts``: a PDDL domain file, or the built-in reference domain."""
    from cabto.io.pddl import bind_to_taskset, load_domain
    from cabto.io.taskset import reference_domain_path

    if domain is None:
        domain = reference_domain_path(ts.name)
        if domain is None:
            raise InputError(f"task set {ts.name!r} has no reference domain; give one with --domain")
    return bind_to_taskset(load_domain(domain), ts, file=str(domain))


@export_app.command("pddl")
def export_pddl(
    taskset: str = typer.Argument(..., help="A task-set file or the name of a built-in task set."),
    domain: Optional[Path] = typer.Option(None, "--domain", help="PDDL domain with the action models "
                                          "(default: the built-in reference domain of a built-in task set)."),
    out: Path = typer.Option(..., "--out", help="Output folder: DIR/domain.pddl and DIR/problems/<goal>.pddl."),
) -> None:
    """Write a task set's domain and one PDDL problem per goal."""
    from cabto.io.pddl import write_pddl

    ts = load_taskset_arg(taskset)
    dom = load_domain_for(ts, domain)
    written = write_pddl(dom, ts.tasks(), out)
    for p in written:
        typer.echo(str(p))
    _err().print(f"wrote {len(written)} files to {out}")


@import_app.command("pddl")
def import_pddl(
    domain: Path = typer.Argument(..., help="PDDL domain file."),
    problems: List[Path] = typer.Argument(..., help="PDDL problem files; they become the task set's goals."),
    out: Path = typer.Option(..., "--out", help="The task-set file to write (.yaml)."),
    name: Optional[str] = typer.Option(None, "--name", help="Task-set name (default: the domain's name)."),
    platform: str = typer.Option("single-arm", "--platform", help="single-arm, dual-arm or mobile."),
) -> None:
    """Make a task-set file from a PDDL domain and problems sharing one initial state."""
    from cabto.io.pddl import load_pddl, taskset_from_pddl
    from cabto.io.taskset import save_taskset

    if platform not in ("single-arm", "dual-arm", "mobile"):
        raise typer.BadParameter("expected single-arm, dual-arm or mobile", param_hint="--platform")
    model = load_pddl(domain, problems)
    ts = taskset_from_pddl(model, name=name, platform=platform, file=str(problems[0]))
    save_taskset(ts, out)
    typer.echo(str(out))
    _err().print(f"task set {ts.name!r}: {len(ts.objects)} objects, {len(ts.goals)} goals")


# -- plan ----------------------------------------------------------------------

@app.command("plan")
def plan_cmd(
    taskset: str = typer.Argument(..., help="A task-set file, a built-in task set, or a PDDL problem file."),
    domain: Optional[Path] = typer.Option(None, "--domain", help="PDDL domain with the action models "
                                          "(default: the built-in reference domain of a built-in task set)."),
    goal: Optional[List[str]] = typer.Option(None, "--goal", help="Plan only this goal (repeatable)."),
    planner: str = typer.Option("bt-expansion", "--planner",
                                help="bt-expansion, fast-downward, pyperplan, a plugin's planner "
                                     "(see cabto plugins) or any unified-planning engine."),
    export: str = typer.Option("xml,dot,ascii", "--export",
                               help="BT exporters to write: xml, dot, ascii, or a plugin's exporter."),
    out: Path = typer.Option(..., "--out", help="Output folder: DIR/bt/<goal>.<fmt> and DIR/summary.json."),
    max_expanded: Optional[int] = typer.Option(None, "--max-expanded", help="BT Expansion: stop after N expansions."),
    time_limit: Optional[float] = typer.Option(None, "--time-limit", help="Seconds per goal."),
    full_tree: bool = typer.Option(False, "--full-tree", help="BT Expansion: output the whole expanded tree."),
) -> None:
    """Plan one BT per goal and write it in BehaviorTree.CPP XML, dot and ASCII."""
    import time

    from cabto.bt.nodes import execute, size
    from cabto.io.files import write_atomic

    reg = registry()
    formats = list(dict.fromkeys(f.strip() for f in export.split(",") if f.strip()))
    known = reg.names("exporter")
    bad = [f for f in formats if f not in known]
    if bad:
        raise typer.BadParameter(f"unknown format {bad[0]!r}; expected {', '.join(known) or 'an exporter, but none is enabled'}",
                                 param_hint="--export")
    exporters = {f: reg.create("exporter", f) for f in formats}
    bt_planner = _planner(reg, planner)
    if taskset.endswith(".pddl"):
        from cabto.io.pddl import load_pddl

        if domain is None:
            raise InputError("a PDDL problem needs its domain: give --domain DOMAIN.pddl", file=taskset)
        model = load_pddl(domain, [taskset])
        dom, tasks = model.domain, list(model.tasks)
    else:
        ts = load_taskset_arg(taskset)
        dom = load_domain_for(ts, domain)
        tasks = ts.tasks()
    if goal:
        names = {t.name for t in tasks}
        for g in goal:
            if g not in names:
                raise InputError(f"no goal {g!r} (goals: {', '.join(sorted(names))})", field="--goal")
        tasks = [t for t in tasks if t.name in goal]

    console = _err()
    summary: dict = {"planner": planner, "domain": dom.name, "goals": {}}
    for task in tasks:
        t0 = time.perf_counter()
        entry: dict = {}
        outcome = bt_planner.plan(dom, task, time_limit=time_limit, max_expanded=max_expanded,
                                  full_tree=full_tree)
        tree = outcome.tree
        entry.update(status=outcome.status, expanded=outcome.expanded)
        if outcome.context is not None:
            entry["planning_context"] = outcome.context.model_dump(mode="json")
        entry["time_s"] = round(time.perf_counter() - t0, 4)
        if tree is not None:
            run = execute(tree, task.init)
            entry.update(bt_size=size(tree), plan_length=len(run.actions),
                         plan=[a.name for a in run.actions], reaches_goal=task.goal <= run.state)
            for exporter in exporters.values():
                write_atomic(out / "bt" / f"{task.name}{exporter.suffix}", exporter.export(task.name, tree, dom))
        summary["goals"][task.name] = entry
        console.print(f"{task.name}: {entry['status']}"
                      + (f", {entry['plan_length']} steps, BT size {entry['bt_size']}" if tree is not None else "")
                      + f" ({entry['time_s']:.3f} s)")
    write_atomic(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    typer.echo(str(out / "summary.json"))


def _planner(reg, name: str):
    """A registered planner, or any unified-planning engine compiled to BTs."""
    if name in reg.names("planner"):
        return reg.create("planner", name)
    from cabto.planning.compile import available_engines
    from cabto.plugins.builtin import ClassicalPlanner

    if name in available_engines():
        return ClassicalPlanner(name)
    raise InputError(f"unknown planner {name!r}; available: {', '.join(reg.names('planner'))}, "
                     f"or a unified-planning engine: {', '.join(available_engines())}", field="--planner")


# -- ground --------------------------------------------------------------------

def _options(pairs: Optional[List[str]], flag: str) -> dict:
    """``KEY=VALUE`` pairs (numbers and true/false parsed) into a dict."""
    out: dict = {}
    for item in pairs or ():
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise typer.BadParameter(f"expected KEY=VALUE, got {item!r}", param_hint=flag)
        v: object = value
        for conv in (int, float):
            try:
                v = conv(value)
                break
            except ValueError:
                pass
        if value.lower() in ("true", "false"):
            v = value.lower() == "true"
        out[key.strip()] = v
    return out


def _lm_choice(reg, lm: str, lm_option, base_url, cache_only) -> tuple[str, dict]:
    """``--lm`` names a registered backend or is a litellm model string (then the litellm backend)."""
    options = _options(lm_option, "--lm-option")
    if lm not in reg.names("lm"):
        if "/" not in lm:
            raise InputError(f"no LM backend named {lm!r} (available: {', '.join(reg.names('lm'))}; or a "
                             "litellm model string such as openai/gpt-4o)", field="--lm")
        lm, options = "litellm", {**options, "model": lm}
    if base_url:
        options["base_url"] = base_url
    if cache_only:
        options["cache_only"] = True
    return lm, options


@app.command("ground")
def ground_cmd(
    taskset: str = typer.Argument(..., help="A task-set file or the name of a built-in task set."),
    out: Path = typer.Option(..., "--out", help="Run directory: domain.pddl, problems/, bt/, system.json, "
                                                "report.json, report.md and the journal."),
    lm: str = typer.Option("offline", "--lm", help="LM backend: offline (no network), a plugin's backend, or "
                           "any litellm model string (openai/gpt-4o, anthropic/..., ollama/llama3)."),
    lm_option: Optional[List[str]] = typer.Option(None, "--lm-option", metavar="KEY=VALUE",
                                                  help="Option for the LM backend (repeatable)."),
    lm_base_url: Optional[str] = typer.Option(None, "--lm-base-url", help="An OpenAI-compatible server for "
                                              "the litellm backend (e.g. http://localhost:8000/v1)."),
    lm_cache_only: bool = typer.Option(False, "--lm-cache-only", help="Answer LM requests from the cache "
                                       "only; fail fast instead of calling out."),
    sim: str = typer.Option("pybullet", "--sim", help="Simulator: pybullet or a plugin's simulator."),
    sim_option: Optional[List[str]] = typer.Option(None, "--sim-option", metavar="KEY=VALUE",
                                                   help="Option for the simulator (repeatable)."),
    policy: Optional[List[str]] = typer.Option(None, "--policy", help="Policy type (repeatable; default: "
                                               "every installed one that runs in the simulator, except the "
                                               "opt-in keypoint and vla types)."),
    policy_option: Optional[List[str]] = typer.Option(None, "--policy-option", metavar="KEY=VALUE",
                                                      help="Option for every chosen policy type (repeatable)."),
    seed: int = typer.Option(0, "--seed", help="Seed: the same seed gives the same result."),
    export: str = typer.Option("pddl,bt", "--export", help="What to write besides the report: pddl, bt."),
    jobs: int = typer.Option(1, "--jobs", min=1, help="Simulator workers (processes or Ray actors)."),
    executor: str = typer.Option("auto", "--executor", help="Where simulator work runs: auto (in-process for "
                                 "one job, else a process pool), in-process, pool, or ray (pip install 'cabto[ray]')."),
    ray_address: Optional[str] = typer.Option(None, "--ray-address", help="An existing Ray cluster "
                                              "(default: start Ray locally with --jobs CPUs)."),
    unit_timeout: Optional[float] = typer.Option(None, "--unit-timeout", min=0.1, help="Seconds one unit may "
                                                 "run before its worker is replaced and the unit retried."),
    retries: int = typer.Option(2, "--retries", min=0, help="Retries of a unit whose worker crashed or hung."),
    resume: bool = typer.Option(False, "--resume", help="Continue an interrupted run from its journal."),
    n_max: int = typer.Option(3, "--n-max", min=1, help="Policy attempts per action model (N_max)."),
    starts: int = typer.Option(5, "--starts", min=1, help="Sampled starts per consistency check."),
    min_rate: float = typer.Option(0.8, "--min-rate", min=0.0, max=1.0,
                                   help="Share of consistent starts that makes an action consistent."),
    max_fc: int = typer.Option(5, "--max-fc", min=0, help="Most planning-context feedback cycles."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress on stderr."),
) -> None:
    """Ground a complete and consistent BT system for a task set (CABTO) and export it."""
    from cabto.grounding.loop import GroundingConfig
    from cabto.grounding.outputs import EXPORTS
    from cabto.grounding.run import ground_taskset
    from cabto.io.taskset import resolve_taskset_path

    from cabto.grounding.executor import EXECUTORS

    if executor not in EXECUTORS:
        raise typer.BadParameter(f"expected one of {', '.join(EXECUTORS)}", param_hint="--executor")
    exports = [e.strip() for e in export.split(",") if e.strip()]
    bad = [e for e in exports if e not in EXPORTS]
    if bad:
        raise typer.BadParameter(f"unknown export {bad[0]!r}; expected {', '.join(EXPORTS)}", param_hint="--export")
    path = resolve_taskset_path(taskset)
    reg = registry()  # warnings about broken plugins, once
    lm, lm_options = _lm_choice(reg, lm, lm_option, lm_base_url, lm_cache_only)
    console = _err()

    def progress(phase: str, msg: str) -> None:
        if not quiet:
            console.print(f"[{phase}] {msg}", markup=False)

    config = GroundingConfig(seed=seed, n_max=n_max, n_starts=starts, min_rate=min_rate, max_fc=max_fc)
    popts = _options(policy_option, "--policy-option")
    names = list(dict.fromkeys(policy or ())) or None
    try:
        run = ground_taskset(
            path, out, lm=lm, lm_options=lm_options, simulator=sim,
            simulator_options=_options(sim_option, "--sim-option"), policy_types=names,
            policy_options={n: popts for n in (names or reg.names("policy"))} if popts else None,
            config=config, jobs=jobs, exports=exports, resume=resume,
            disabled=tuple(reg.disabled), progress=progress, executor=executor, ray_address=ray_address,
            unit_timeout=unit_timeout, retries=retries)
    except KeyboardInterrupt:
        console.print(f"interrupted: what was verified is in {out / 'journal.jsonl'}; "
                      "rerun the same command with --resume to continue", markup=False)
        raise typer.Exit(130)
    m = run.report["metrics"]
    console.print(f"{run.result.taskset.name}: ASR {m['asr']:.0%}, CSR {m['csr']:.0%}, FC {m['fc']}, "
                  f"{m['acts']} actions, {m['conds']} condition predicates; "
                  f"{run.report['time_s']['total']:.1f} s", markup=False)
    typer.echo(str(Path(out) / "report.json"))
    if run.report["fell_short"]:
        for why in run.report["fell_short"]:
            console.print(f"fell short: {why}", markup=False, soft_wrap=True)
        raise typer.Exit(2)


# -- plugins -------------------------------------------------------------------

@app.command("run")
def run_cmd(
    taskset: str = typer.Argument(..., help="A task-set file or the name of a built-in task set."),
    system: Path = typer.Option(..., "--system", help="The system.json that cabto ground wrote."),
    goal: Optional[List[str]] = typer.Option(None, "--goal", help="Goal to run (repeatable; default: all)."),
    seed: int = typer.Option(0, "--seed", help="Seed of the scene layout and of the disturbance."),
    disturb: bool = typer.Option(False, "--disturb", help="Undo an effect or move an object once, mid-run, "
                                 "at a seeded moment, to show the reactive BT recovering."),
    out: Optional[Path] = typer.Option(None, "--out", help="Where run.json and the images go (default: "
                                       "SYSTEM_DIR/run/seed-N[-disturb])."),
    sim: str = typer.Option("pybullet", "--sim", help="Simulator."),
    sim_option: Optional[List[str]] = typer.Option(None, "--sim-option", metavar="KEY=VALUE"),
    policy_option: Optional[List[str]] = typer.Option(None, "--policy-option", metavar="KEY=VALUE",
                                                      help="Option for the system's policy types (repeatable)."),
    frames: bool = typer.Option(True, "--frames/--no-frames", help="An image at the start of each action."),
) -> None:
    """Deploy a grounded system: tick each goal's BT on the robot in simulation and report."""
    from cabto.deploy import run_goals
    from cabto.io.taskset import resolve_taskset_path

    path = resolve_taskset_path(taskset)
    registry()
    out = out or Path(system).parent / "run" / (f"seed-{seed}" + ("-disturb" if disturb else ""))
    rep = run_goals(path, system, goals=list(dict.fromkeys(goal or ())) or None, seed=seed, disturb=disturb,
                    out=out, simulator=sim, simulator_options=_options(sim_option, "--sim-option"),
                    policy_options=_options(policy_option, "--policy-option"), frames=frames)
    console = _err()
    for g in rep["goals"]:
        extra = f", {len(g['disturbances'])} disturbance(s), {g['recoveries']} recovered" if g["disturbances"] else ""
        console.print(f"{g['goal']}: {'reached' if g['success'] else 'FAILED'} in {g['ticks']} ticks, "
                      f"{g['sim_seconds']:.1f} s simulated, {g['wall_s']:.1f} s wall, {len(g['actions'])} actions"
                      + extra + ("" if g["success"] else f" ({g['reason']})"), markup=False, soft_wrap=True)
    typer.echo(str(out / "run.json"))
    if rep["success_rate"] < 1.0:
        raise typer.Exit(2)


@app.command("bench")
def bench_cmd(
    tasksets: Optional[List[str]] = typer.Argument(None, help="Task sets (files or built-in names; default: "
                                                   "the paper's seven)."),
    out: Path = typer.Option(..., "--out", help="Directory for report.md, report.json, report.html and the runs."),
    lm: str = typer.Option("offline", "--lm", help="LM backend or litellm model string (as for ground)."),
    lm_option: Optional[List[str]] = typer.Option(None, "--lm-option", metavar="KEY=VALUE"),
    lm_base_url: Optional[str] = typer.Option(None, "--lm-base-url"),
    lm_cache_only: bool = typer.Option(False, "--lm-cache-only"),
    trials: int = typer.Option(1, "--trials", "-k", min=1, help="Trials (seeds) per task set and setting."),
    seed: int = typer.Option(0, "--seed", help="First seed; trial k uses seed+k."),
    tables: str = typer.Option(",".join(("proposal", "policies", "refinement", "domains", "deploy")), "--tables",
                               help="Which tables: proposal, policies, refinement, domains, deploy."),
    policy: Optional[List[str]] = typer.Option(None, "--policy", help="Policy types compared in Table 2 "
                                               "(default: every installed one)."),
    defects: int = typer.Option(2, "--defects", min=0, help="Injected defects per kind and task set (Table 3)."),
    starts: int = typer.Option(5, "--starts", min=1, help="Sampled starts per consistency check."),
    jobs: int = typer.Option(1, "--jobs", min=1),
    executor: str = typer.Option("auto", "--executor", help="auto, in-process, pool or ray."),
    ray_address: Optional[str] = typer.Option(None, "--ray-address"),
    unit_timeout: Optional[float] = typer.Option(None, "--unit-timeout", min=0.1),
    retries: int = typer.Option(2, "--retries", min=0),
    resume: bool = typer.Option(False, "--resume", help="Continue an interrupted bench from its journals."),
    images: bool = typer.Option(True, "--images/--no-images", help="Check images and deployment frames in "
                                "report.html."),
    quiet: bool = typer.Option(False, "--quiet", "-q"),
) -> None:
    """Evaluate grounding the way the paper does (Tables 1-3), compare with the reference domains, deploy."""
    from cabto.evaluation.bench import TABLES, BenchConfig, run_bench
    from cabto.grounding.executor import EXECUTORS
    from cabto.io.taskset import resolve_taskset_path

    if executor not in EXECUTORS:
        raise typer.BadParameter(f"expected one of {', '.join(EXECUTORS)}", param_hint="--executor")
    chosen = tuple(t.strip() for t in tables.split(",") if t.strip())
    bad = [t for t in chosen if t not in TABLES]
    if bad:
        raise typer.BadParameter(f"unknown table {bad[0]!r}; expected {', '.join(TABLES)}", param_hint="--tables")
    names = list(tasksets or ["cover", "blocks", "handover", "storage", "pour", "tidy_home", "cook_meal"])
    paths = [str(resolve_taskset_path(t)) for t in names]
    reg = registry()
    lm, lm_options = _lm_choice(reg, lm, lm_option, lm_base_url, lm_cache_only)
    console = _err()

    def progress(phase: str, msg: str) -> None:
        if not quiet:
            console.print(f"[{phase}] {msg}", markup=False, soft_wrap=True)

    cfg = BenchConfig(tasksets=paths, trials=trials, seed=seed, lm=lm, lm_options=lm_options, tables=chosen,
                      policy_types=list(dict.fromkeys(policy or ())) or None, defects=defects, n_starts=starts,
                      jobs=jobs, executor=executor, ray_address=ray_address, unit_timeout=unit_timeout,
                      retries=retries, resume=resume, entry_points=True, images=images)
    rep = run_bench(cfg, out, progress)
    s = rep["summary"]
    if "feedback" in s:
        console.print(f"Table 1: ASR {s['feedback']['asr']:.0%}, CSR {s['feedback']['csr']:.0%} with feedback; "
                      f"{s.get('no_feedback', {}).get('csr', 0):.0%} CSR without", markup=False, soft_wrap=True)
    typer.echo(str(Path(out) / "report.json"))


@app.command("plugins")
def plugins_cmd(
    kind: Optional[str] = typer.Option(None, "--kind", help="Only this kind: lm, policy, simulator, planner, exporter."),
    as_json: bool = typer.Option(False, "--json", help="Print JSON instead of a table."),
) -> None:
    """List every registration of every plugin: kind, name, description, provider.

    Plugins that failed to load are reported on stderr, one line each, naming
    the plugin and its distribution; the rest are listed.
    """
    from cabto.plugins.registry import DEFAULTS, HOOKS

    if kind is not None and kind not in HOOKS:
        raise typer.BadParameter(f"unknown kind {kind!r}; expected {', '.join(HOOKS)}", param_hint="--kind")
    reg = registry()
    for name in reg.unknown_disabled:
        print(f"warning: --disable-plugin {name}: no plugin has this name "
              f"(plugins: {', '.join(sorted(reg.plugins))})", file=sys.stderr)
    rows = []
    for e in reg.entries(kind):
        rows.append({
            "kind": e.kind, "name": e.name, "description": e.registration.description,
            "provider": str(e.provider), "plugin": e.provider.plugin,
            "capabilities": sorted(e.registration.capabilities),
            "default": DEFAULTS.get(e.kind) == e.name,
            "shadows": [f"{p.plugin} ({p})" for p in e.shadowed],
        })
    if as_json:
        typer.echo(json.dumps({"registrations": rows, "problems": [str(p) for p in reg.problems],
                               "disabled": list(reg.disabled)}, indent=2))
        return
    from rich.console import Console
    from rich.table import Table

    table = Table(box=None, pad_edge=False, show_edge=False)
    for col in ("kind", "name", "description", "provider"):
        table.add_column(col, overflow="fold")
    for r in rows:
        name = r["name"] + (" *" if r["default"] else "")
        desc = r["description"]
        if r["capabilities"]:
            desc += f" [{', '.join(r['capabilities'])}]"
        if r["shadows"]:
            desc += f" (replaces {', '.join(r['shadows'])})"
        table.add_row(r["kind"], name, desc, f"{r['provider']} ({r['plugin']})")
    console = Console(width=None if sys.stdout.isatty() else 160, highlight=False, markup=False)
    console.print(table)
    console.print("* the default of its kind")
