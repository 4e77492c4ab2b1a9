"""``cabto plan``: a BT for one goal of a task set, with a chosen planner."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from cabto.cli.app import app, err_console, load_domain_for, load_taskset_arg, registry
from cabto.errors import InputError


@app.command("plan")
def plan_cmd(
    taskset: str = typer.Argument(..., help="A task-set file, a built-in task set, or a PDDL problem file."),
    domain: Path | None = typer.Option(None, "--domain", help="PDDL domain with the action models "
                                          "(default: the built-in reference domain of a built-in task set)."),
    goal: list[str] | None = typer.Option(None, "--goal", help="Plan only this goal (repeatable)."),
    planner: str = typer.Option("auto", "--planner",
                                help="auto (the default), bt-expansion, fast-downward, pyperplan, a plugin's planner "
                                     "(see cabto plugins) or any unified-planning engine."),
    export: str = typer.Option("xml,dot,ascii", "--export",
                               help="BT exporters to write: xml, dot, ascii, or a plugin's exporter."),
    out: str = typer.Option(..., "--out", help="Output folder: DIR/bt/<goal>.<fmt> and DIR/summary.json."),
    max_expanded: int | None = typer.Option(None, "--max-expanded", help="BT Expansion: stop after N expansions."),
    time_limit: float = typer.Option(60.0, "--time-limit", min=0.01, help="Seconds per goal (every planner)."),
    full_tree: bool = typer.Option(False, "--full-tree", help="BT Expansion: output the whole expanded tree."),
    force: bool = typer.Option(False, "--force", help="Write into a folder that holds files cabto did not write."),
) -> None:
    """Plan one BT per goal and write it in BehaviorTree.CPP XML, dot and ASCII."""
    from cabto.io.files import check_output_dir, staged, write_atomic

    out = check_output_dir(out, force=force, own=("bt", "summary.json"))  # before any work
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

    console = err_console()
    summary: dict = {"planner": planner, "domain": dom.name, "goals": {}}
    earlier = _earlier_goals(out / "summary.json", summary) if goal else {}
    # staged, the summary last: the trees join the folder's others once every goal is planned
    with staged(out, last=("summary.json",)) as (stage, _):
        _plan_goals(tasks, dom, bt_planner, exporters, stage, summary, console, time_limit=time_limit,
                    max_expanded=max_expanded, full_tree=full_tree)
        summary["goals"] = {**earlier, **summary["goals"]}
        write_atomic(stage / "summary.json", json.dumps(summary, indent=2) + "\n")
    typer.echo(str(out / "summary.json"))


def _earlier_goals(path: Path, summary: dict) -> dict:
    """The goals of an earlier ``summary.json`` of the same domain and planner: a plan of some goals
    (``--goal``) keeps the entries of the others, as their trees stay in ``bt/``."""
    try:
        old = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
    same = isinstance(old, dict) and all(old.get(k) == summary[k] for k in ("planner", "domain"))
    return dict(old.get("goals") or {}) if same and isinstance(old.get("goals"), dict) else {}


def _plan_goals(tasks, dom, bt_planner, exporters, out: Path, summary: dict, console, *, time_limit: float,
                max_expanded: int | None, full_tree: bool) -> None:
    """Plan each goal, write its trees under ``out/bt/`` and its entry into ``summary``."""
    import time

    from cabto.bt.nodes import execute, size
    from cabto.io.files import write_atomic
    from cabto.planning.coverage import coverage
    from cabto.planning.instantiate import instantiate

    for task in tasks:
        t0 = time.perf_counter()
        entry: dict = {}
        outcome = bt_planner.plan(dom, task, time_limit=time_limit, max_expanded=max_expanded,
                                  full_tree=full_tree)
        tree = outcome.tree
        entry.update(status=outcome.status, expanded=outcome.expanded)
        if outcome.method:
            entry.update(method=outcome.method, note=outcome.note)
        if outcome.context is not None:
            entry["planning_context"] = outcome.context.model_dump(mode="json")
        entry["time_s"] = round(time.perf_counter() - t0, 4)
        if tree is not None:
            run = execute(tree, task.init)
            entry.update(bt_size=size(tree), plan_length=len(run.actions),
                         plan=[a.name for a in run.actions], reaches_goal=task.goal <= run.state,
                         coverage=coverage(tree, instantiate(dom, task)))
            for exporter in exporters.values():
                write_atomic(out / "bt" / f"{task.name}{exporter.suffix}", exporter.export(task.name, tree, dom))
        summary["goals"][task.name] = entry
        console.print(f"{task.name}: {entry['status']}"
                      + (f", {entry['plan_length']} steps, BT size {entry['bt_size']}" if tree is not None else "")
                      + f" ({entry['time_s']:.3f} s)")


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
