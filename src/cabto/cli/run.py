"""``cabto run``: deploy a grounded system, ticking each goal's BT on the robot in simulation."""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from cabto.cli import FELL_SHORT
from cabto.cli.app import app, err_console, parse_options, registry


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
                    out=out, simulator=sim, simulator_options=parse_options(sim_option, "--sim-option"),
                    policy_options=parse_options(policy_option, "--policy-option"), frames=frames)
    console = err_console()
    for g in rep["goals"]:
        extra = f", {len(g['disturbances'])} disturbance(s), {g['recoveries']} recovered" if g["disturbances"] else ""
        console.print(f"{g['goal']}: {'reached' if g['success'] else 'FAILED'} in {g['ticks']} ticks, "
                      f"{g['sim_seconds']:.1f} s simulated, {g['wall_s']:.1f} s wall, {len(g['actions'])} actions"
                      + extra + ("" if g["success"] else f" ({g['reason']})"), markup=False, soft_wrap=True)
    typer.echo(str(out / "run.json"))
    if rep["success_rate"] < 1.0:
        raise typer.Exit(FELL_SHORT)
