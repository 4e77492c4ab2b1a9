"""Commands about files: the built-in task sets, schemas, validation, export and import."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import typer

from cabto.cli.app import (
    app,
    err_console,
    export_app,
    import_app,
    load_domain_for,
    load_taskset_arg,
    schema_app,
)
from cabto.errors import CabtoError, InputError

# -- tasksets / schema ---------------------------------------------------------

@app.command("tasksets")
def tasksets_cmd() -> None:
    """List the built-in task sets, one per line."""
    from cabto.io.taskset import (
        builtin_taskset_dir,
        builtin_taskset_names,
        load_taskset,
    )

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
        model = P.load_pddl(dpath, [path], negative_goals=True)
        t = model.tasks[0]
        negated = sorted(model.negative_goals.get(t.name, ()))
        added = ", ".join(sorted({f"not_{a.predicate}" for a in negated}))
        return (f"PDDL problem {t.name!r} for domain {model.domain.name!r}: {len(t.objects)} objects, {len(t.goal)} goal "
                f"atoms" + (f" and {len(negated)} negated (cabto import pddl asks each through a predicate it adds: "
                            f"{added})" if negated else ""))
    if path.suffix == ".pddl" or text.lstrip().startswith("("):
        raise InputError("not a PDDL domain or problem: expected '(define (domain ...' or '(define (problem ...'",
                         file=str(path), line=1)
    from cabto.io.taskset import parse_taskset

    ts = parse_taskset(text, str(path))
    return f"task set {ts.name!r}: {len(ts.objects)} objects, {len(ts.goals)} goals"


@app.command("validate")
def validate_cmd(paths: list[Path] = typer.Argument(..., help="Task-set files (.yaml) and PDDL files.")) -> None:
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


@export_app.command("pddl")
def export_pddl(
    taskset: str = typer.Argument(..., help="A task-set file or the name of a built-in task set."),
    domain: Path | None = typer.Option(None, "--domain", help="PDDL domain with the action models "
                                          "(default: the built-in reference domain of a built-in task set)."),
    out: str = typer.Option(..., "--out", help="Output folder: DIR/domain.pddl and DIR/problems/<goal>.pddl."),
    force: bool = typer.Option(False, "--force", help="Write into a folder that holds files cabto did not write."),
) -> None:
    """Write a task set's domain and one PDDL problem per goal."""
    from cabto.io.files import check_output_dir, staged
    from cabto.io.pddl import write_pddl

    out = check_output_dir(out, force=force, own=("domain.pddl", "problems"))  # before any work
    ts = load_taskset_arg(taskset)
    dom = load_domain_for(ts, domain)
    # staged: the problems replace the folder's earlier ones, the domain last, or nothing changes
    with staged(out, last=("domain.pddl",)) as (stage, moved):
        written = write_pddl(dom, ts.tasks(), stage)
    for p in written:
        typer.echo(str(moved.get(p, p)))
    err_console().print(f"wrote {len(written)} files to {out}")


@import_app.command("pddl")
def import_pddl(
    domain: Path = typer.Argument(..., help="PDDL domain file."),
    problems: list[Path] = typer.Argument(..., help="PDDL problem files; they become the task set's goals."),
    out: str = typer.Option(..., "--out", help="The task-set file to write (.yaml)."),
    name: str | None = typer.Option(None, "--name", help="Task-set name (default: the first problem's name)."),
    platform: str = typer.Option("single-arm", "--platform", help="single-arm, dual-arm or mobile."),
    robot_state: bool = typer.Option(True, "--robot-state/--no-robot-state",
                                     help="Add predicates for what the hand holds where the domain has none."),
    force: bool = typer.Option(False, "--force", help="Replace the --out file if it exists."),
) -> None:
    """Make a task-set file from a PDDL domain and problems sharing one initial state."""
    from cabto.io.files import check_output_file
    from cabto.io.pddl import load_pddl, taskset_from_pddl
    from cabto.io.taskset import save_taskset

    if platform not in ("single-arm", "dual-arm", "mobile"):
        raise typer.BadParameter("expected single-arm, dual-arm or mobile", param_hint="--platform")
    out = check_output_file(out, force=force)  # before any work
    model = load_pddl(domain, problems, negative_goals=True)
    from cabto.scene.robot_state import added_predicates

    ts = taskset_from_pddl(model, name=name, platform=platform, file=str(problems[0]), robot_state=robot_state)
    save_taskset(ts, out)
    typer.echo(str(out))
    err_console().print(f"task set {ts.name!r}: {len(ts.objects)} objects, {len(ts.goals)} goals")
    added = added_predicates(ts)
    if added:
        err_console().print(f"no predicate of the domain says what the hand holds: added {', '.join(added)} "
                            "(observed like any other, exported with a comment)")
    for goal, atoms in (ts.scene_dict().get("negated_goals") or {}).items():
        err_console().print(f"goal {goal}: {', '.join(atoms)}: each asked as a predicate of its own (added, "
                            "observed as the negation)")
    for n in ts.scene_dict().get("stated_empty_hands") or []:
        err_console().print(f"no atom of {n} in the initial state, and no hand holds anything: the hands start empty "
                            f"({n} added to init)")
    for n, m in (ts.scene_dict().get("unobserved_restatements") or {}).items():
        err_console().print(f"{n} restates {m} and no atom of the problems uses it: not observed (declared "
                            f"scene: roles: {n}: none in {out}; delete that line to observe it)")
    generated = ts.scene_dict().get("generated_meanings") or []
    if generated:
        err_console().print(f"{len(generated)} predicates have no meaning; one was generated from each name "
                            f"({', '.join(generated[:4])}{' ...' if len(generated) > 4 else ''}): `cabto scene` shows how "
                            "each is read")
