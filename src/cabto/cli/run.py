"""``cabto run``: deploy a grounded system, ticking each goal's BT on the robot in simulation."""

from __future__ import annotations

from pathlib import Path

import typer

from cabto.cli import FELL_SHORT
from cabto.cli.app import app, err_console, parse_options, registry


@app.command("run")
def run_cmd(
    taskset: str = typer.Argument(..., help="A task-set file or the name of a built-in task set."),
    system: Path = typer.Option(..., "--system", help="The system.json that cabto ground wrote."),
    goal: list[str] | None = typer.Option(None, "--goal", help="Goal to run (repeatable; default: all)."),
    goal_atoms: list[str] | None = typer.Option(
        None, "--goal-atoms", metavar="ATOMS",
        help="A goal given as atoms, e.g. \"On(a, place_b), On(c, place_d)\" (repeatable; with no --goal, "
             "only these run): a goal the task set does not name, planned on the grounded models."),
    planner: str = typer.Option("auto", "--planner", help="Planner of each goal's BT and of every replan: auto "
                                "(the default), bt-expansion, fast-downward, or a plugin's planner."),
    plan_time: float = typer.Option(60.0, "--plan-time", min=0.01, help="Seconds per planner call."),
    seed: int = typer.Option(0, "--seed", help="Seed of the scene layout and of the disturbance."),
    disturb: bool = typer.Option(False, "--disturb", help="Undo an effect or move an object once, mid-run, "
                                 "at a seeded moment, to show the reactive BT recovering."),
    out: str | None = typer.Option(None, "--out", help="Where run.json and the images go (default: "
                                       "SYSTEM_DIR/run/seed-N[-disturb])."),
    sim: str = typer.Option("pybullet", "--sim", help="Simulator."),
    sim_option: list[str] | None = typer.Option(None, "--sim-option", metavar="KEY=VALUE"),
    policy_option: list[str] | None = typer.Option(None, "--policy-option", metavar="KEY=VALUE",
                                                      help="Option for the system's policy types (repeatable)."),
    frames: bool = typer.Option(True, "--frames/--no-frames", help="An image at the start of each action."),
    force: bool = typer.Option(False, "--force", help="Write into a folder that holds files cabto did not write."),
) -> None:
    """Deploy a grounded system: tick each goal's BT on the robot in simulation and report."""
    from cabto.deploy import run_goals
    from cabto.io.taskset import resolve_taskset_path

    path = resolve_taskset_path(taskset)
    registry()
    if out is None:  # (an empty --out is refused, not taken for the default)
        out = str(Path(system).parent / "run" / (f"seed-{seed}" + ("-disturb" if disturb else "")))
    rep = run_goals(path, system, goals=list(dict.fromkeys(goal or ())) or None, seed=seed, disturb=disturb,
                    out=out, simulator=sim, simulator_options=parse_options(sim_option, "--sim-option"),
                    policy_options=parse_options(policy_option, "--policy-option"), frames=frames,
                    goal_atoms=list(goal_atoms or ()) or None, planner=planner, plan_time=plan_time, force=force)
    console = err_console()
    for g in rep["goals"]:
        if "atoms" in g:
            console.print(f"{g['goal']} = {', '.join(g['atoms'])}", markup=False, soft_wrap=True)
        extra = f", {len(g['disturbances'])} disturbance(s), {g['recoveries']} recovered" if g["disturbances"] else ""
        console.print(f"{g['goal']}: {'reached' if g['success'] else 'FAILED'} in {g['ticks']} ticks, "
                      f"{g['sim_seconds']:.1f} s simulated, {g['wall_s']:.1f} s wall, {len(g['actions'])} actions"
                      + extra + ("" if g["success"] else f" ({g['reason']})"), markup=False, soft_wrap=True)
        for note in g.get("notes", ()):
            console.print(f"  note: {note}", markup=False, soft_wrap=True)
    typer.echo(str(Path(out) / "run.json"))
    if rep["success_rate"] < 1.0:
        raise typer.Exit(FELL_SHORT)
