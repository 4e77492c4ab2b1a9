"""``cabto scene``: what the simulator will build for a task set, and why, before anything runs."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Optional

import typer

from cabto.cli.app import app, load_taskset_arg, registry


@app.command("scene")
def scene_cmd(
    taskset: str = typer.Argument(..., help="A task-set file or the name of a built-in task set."),
    sim: str = typer.Option("pybullet", "--sim", help="The simulator whose scene to describe."),
    as_json: bool = typer.Option(False, "--json", help="Print the description as JSON."),
    png: Optional[Path] = typer.Option(None, "--png", help="Also render the initial scene to this PNG file."),
) -> None:
    """Each object's kind and the evidence for it, positions and sizes, each arm's reach, each
    predicate's role; --png renders the initial scene."""
    from cabto.errors import InputError
    from cabto.io.files import write_atomic
    from cabto.io.taskset import resolve_taskset_path
    from cabto.plugins.interfaces import UnrealizableState

    ts = load_taskset_arg(taskset)
    simulator = registry().create("simulator", sim)
    where = str(resolve_taskset_path(taskset))
    try:
        desc = simulator.describe(ts)
    except InputError as e:  # a declaration the scene contradicts: say in which file
        raise e.located(file=where) from None
    # The initial state is built too (as `cabto ground` would): a scene that cannot be is said here,
    # after the reading is shown (what was read is what the user needs to mend it).
    failure: InputError | None = None
    try:
        simulator.load(ts, seed=0)
        if png is not None:
            write_atomic(png, simulator.render(640, 480))
            desc["image"] = str(png)
    except InputError as e:
        failure = e.located(file=where)
    except UnrealizableState as e:
        failure = e.init_error(sim, where, "check what each object stands on, or declare its kind: or position:")
    finally:
        simulator.close()
    if as_json:
        if failure is not None:
            desc["error"] = failure.format()
        typer.echo(json.dumps(desc, indent=2))
        if failure is not None:
            raise typer.Exit(1)
        return
    typer.echo("\n".join(_lines(desc, sim, png)))
    if failure is not None:
        raise failure


def _lines(desc: dict, sim: str, png) -> list[str]:
    """``cabto scene``'s text: objects, reach, predicates with the reading's evidence, questions."""
    lines = [f"scene of task set {desc['taskset']!r} ({desc['platform']}, simulator {sim})", "", "objects:"]
    width = max(len(n) for n in desc["objects"])
    for name, o in desc["objects"].items():
        at = ""
        if "position_m" in o:
            at = f" at ({o['position_m'][0]:.2f}, {o['position_m'][1]:.2f})"
        if "stands_on" in o:
            at += f" on {o['stands_on']}"
        size = f", {' x '.join(f'{v:.3f}' for v in o['size_m'])} m" if "size_m" in o else ""
        size += f", holds {o['holds']}" if "holds" in o else ""
        sure = f" [{o['confidence']}]" if o.get("confidence") and o["confidence"] != "sure" else ""
        lines.append(f"  {name:<{width}}  {o['kind']:<9} {o['evidence']}{sure}{at}{size}")
    if desc["arms"]:
        lines += ["", "reach:"] + [f"  {a}: {', '.join(r) or 'nothing'}" for a, r in desc["arms"].items()]
    lines += ["", "predicates:"]
    reading = desc.get("reading", {})
    for p, role in desc["predicates"].items():
        note = {"static": "static (holds exactly as the initial state says)",
                "unobservable": "NOT observable: effects on it cannot be verified",
                "unknown": "not recognised, and no goal names it"}.get(role, f"observed as {role}")
        r = reading.get(p)
        if r is not None and r["role"] and role not in ("static", "unknown", "unobservable"):
            note = f"read as {r['role']}"
        if p in desc.get("support_first", ()):
            note += " (the support, container or thing held first)"
        if r is not None:
            note += f" [{r['confidence']}: {'; '.join(r['evidence'])}]"
        lines.append(f"  {p}: {note}")
    if desc.get("questions"):
        lines += ["", "to settle what the reader is unsure of, add:"]
        for q in desc["questions"]:
            lines.append(f"  {'ERROR ' if q['blocking'] else ''}{q['field']}: {q['line']}  ({q['about']}: {q['inferred']})")
    if desc.get("warnings"):
        lines += ["", "warnings:"] + [f"  {w}" for w in desc["warnings"]]
    if png is not None and "image" in desc:
        lines += ["", f"image: {png}"]
    return lines
