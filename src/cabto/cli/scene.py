"""``cabto scene``: what the simulator will build for a task set, and why, before anything runs."""

from __future__ import annotations

import json

import typer

from cabto.cli.app import app, lm_choice, load_taskset_arg, registry


@app.command("scene")
def scene_cmd(
    taskset: str = typer.Argument(..., help="A task-set file or the name of a built-in task set."),
    sim: str = typer.Option("pybullet", "--sim", help="The simulator whose scene to describe."),
    as_json: bool = typer.Option(False, "--json", help="Print the description as JSON."),
    png: str | None = typer.Option(None, "--png", help="Also render the initial scene to this PNG file."),
    lm: str = typer.Option("offline", "--lm", help="A language model that reads the task set beside the "
                           "offline reader (any litellm model string, e.g. openai/gpt-4o); offline: none."),
    lm_option: list[str] | None = typer.Option(None, "--lm-option", metavar="KEY=VALUE",
                                                  help="An option of the LM backend (repeatable)."),
    lm_base_url: str | None = typer.Option(None, "--lm-base-url", help="An OpenAI-compatible server."),
    lm_cache_only: bool = typer.Option(False, "--lm-cache-only", help="Answer from the LM cache only."),
) -> None:
    """Each object's kind and the evidence for it, positions and sizes, each arm's reach, each
    predicate's role; --png renders the initial scene; --lm MODEL shows a model's reading beside
    the offline one, which was used and why."""
    from cabto.errors import InputError
    from cabto.io.files import check_output_file, write_atomic
    from cabto.io.taskset import resolve_taskset_path
    from cabto.plugins.interfaces import UnrealizableState

    if png is not None:  # before any work; a render replaces the image of an earlier one
        png = check_output_file(png, what="--png", force=True)
    ts = load_taskset_arg(taskset)
    reg = registry()
    where = str(resolve_taskset_path(taskset))
    second = None
    if lm != "offline":
        from cabto.scene.reading.second import second_reading

        name, options = lm_choice(reg, lm, lm_option, lm_base_url, lm_cache_only)
        try:
            second = second_reading(ts, reg.create("lm", name, **options))
        except InputError as e:
            raise e.located(file=where) from None
        if second is not None and second.declares:
            ts = second.taskset
    simulator = reg.create("simulator", sim)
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
    if second is not None:
        desc["second_reading"] = second.to_dict()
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
    if desc.get("second_reading"):
        lines += _second_lines(desc["second_reading"])
    if desc.get("questions"):
        lines += ["", "to settle what the reader is unsure of, add:"]
        for q in desc["questions"]:
            lines.append(f"  {'ERROR ' if q['blocking'] else ''}{q['field']}: {q['line']}  ({q['about']}: {q['inferred']})")
    if desc.get("warnings"):
        lines += ["", "warnings:"] + [f"  {w}" for w in desc["warnings"]]
    if png is not None and "image" in desc:
        lines += ["", f"image: {png}"]
    return lines


def _second_lines(second: dict) -> list[str]:
    """Both readings of each item, which was used and why, and the lines that settle a disagreement."""
    who = second["reader"]
    rows = second["rows"]
    lines = ["", f"two readers ({len(second['taken'])} of {len(rows)} items taken from {who}):"]
    width = max((len(r["field"]) for r in rows), default=0)
    for r in rows:
        lm = r["lm"] if r["lm"] is not None else "(none)"
        because = f" ({r['lm_reason']})" if r["lm_reason"] else ""
        lines.append(f"  {r['field']:<{width}}  offline: {r['offline']} [{r['offline_confidence']}]; "
                     f"{who}: {lm}{because} -> {r['used']}: {r['why']}")
    apart = [x for r in rows for x in r["lines"]]
    if apart:
        lines += ["", "to settle where the two readers disagree, add one of:"] + [f"  {x}" for x in apart]
    if second["contradictions"]:
        lines += ["", f"what the atoms contradicted in {who}'s reading (the offline reading kept):"]
        lines += [f"  {c}" for c in second["contradictions"]]
    if second.get("notes"):
        lines += ["", "notes:"] + [f"  {n}" for n in second["notes"]]
    return lines
