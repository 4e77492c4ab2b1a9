"""``cabto bench``: the paper's tables and the comparisons, over task sets and seeds."""

from __future__ import annotations

from pathlib import Path

import typer

from cabto.cli.app import app, err_console, lm_choice, registry


@app.command("bench")
def bench_cmd(
    tasksets: list[str] | None = typer.Argument(None, help="Task sets (files or built-in names; default: "
                                                   "the paper's seven)."),
    out: str = typer.Option(..., "--out", help="Directory for report.md, report.json, report.html and the runs."),
    lm: str = typer.Option("offline", "--lm", help="LM backend or litellm model string (as for ground)."),
    lm_option: list[str] | None = typer.Option(None, "--lm-option", metavar="KEY=VALUE"),
    lm_base_url: str | None = typer.Option(None, "--lm-base-url"),
    lm_cache_only: bool = typer.Option(False, "--lm-cache-only"),
    trials: int = typer.Option(1, "--trials", "-k", min=1, help="Trials (seeds) per task set and setting."),
    seed: int = typer.Option(0, "--seed", help="First seed; trial k uses seed+k."),
    tables: str = typer.Option(",".join(("proposal", "policies", "refinement", "domains", "deploy", "heldout")),
                               "--tables",
                               help="Which tables: proposal, policies, refinement, domains, deploy, heldout."),
    policy: list[str] | None = typer.Option(None, "--policy", help="Policy types compared in Table 2 "
                                               "(default: every installed one)."),
    defects: int = typer.Option(2, "--defects", min=0, help="Injected defects per kind and task set (Table 3)."),
    starts: int = typer.Option(5, "--starts", min=1, help="Sampled starts per consistency check."),
    jobs: int = typer.Option(1, "--jobs", min=1),
    executor: str = typer.Option("auto", "--executor", help="auto, in-process, pool or ray."),
    ray_address: str | None = typer.Option(None, "--ray-address"),
    unit_timeout: float | None = typer.Option(None, "--unit-timeout", min=0.1),
    retries: int = typer.Option(2, "--retries", min=0),
    resume: bool = typer.Option(False, "--resume", help="Continue an interrupted bench from its journals."),
    images: bool = typer.Option(True, "--images/--no-images", help="Check images and deployment frames in "
                                "report.html."),
    planner: str = typer.Option("auto", "--planner", help="Planner of the completeness checks (auto or "
                                "bt-expansion) and of deployment (also fast-downward or a plugin's planner)."),
    plan_time: float = typer.Option(60.0, "--plan-time", min=0.01, help="Seconds per planner call."),
    heldout: int = typer.Option(10, "--heldout", min=0, help="Held-out goals per task set (the heldout table): "
                                "goals the task set does not name, planned by Fast Downward on the exported "
                                "files and run on the robot."),
    quiet: bool = typer.Option(False, "--quiet", "-q"),
    force: bool = typer.Option(False, "--force", help="Write into a folder that holds files cabto did not write."),
) -> None:
    """Evaluate grounding the way the paper does (Tables 1-3), compare with the reference domains, deploy."""
    from cabto.evaluation.bench import TABLES, BenchConfig, run_bench
    from cabto.grounding.executor import EXECUTORS
    from cabto.io.taskset import resolve_taskset_path
    from cabto.plugins.registry import PluginError
    from cabto.status import status_to_stderr

    if executor not in EXECUTORS:
        raise typer.BadParameter(f"expected one of {', '.join(EXECUTORS)}", param_hint="--executor")
    chosen = tuple(t.strip() for t in tables.split(",") if t.strip())
    bad = [t for t in chosen if t not in TABLES]
    if bad:
        raise typer.BadParameter(f"unknown table {bad[0]!r}; expected {', '.join(TABLES)}", param_hint="--tables")
    names = list(tasksets or ["cover", "blocks", "handover", "storage", "pour", "tidy_home", "cook_meal"])
    paths = [str(resolve_taskset_path(t)) for t in names]
    reg = registry()
    try:
        reg.get("planner", planner)
    except PluginError as e:
        raise typer.BadParameter(e.message, param_hint="--planner") from None
    lm, lm_options = lm_choice(reg, lm, lm_option, lm_base_url, lm_cache_only)
    console = err_console()

    cfg = BenchConfig(tasksets=paths, trials=trials, seed=seed, lm=lm, lm_options=lm_options, tables=chosen,
                      policy_types=list(dict.fromkeys(policy or ())) or None, defects=defects, n_starts=starts,
                      jobs=jobs, executor=executor, ray_address=ray_address, unit_timeout=unit_timeout,
                      retries=retries, resume=resume, entry_points=True, images=images, planner=planner,
                      plan_time=plan_time, heldout=heldout)
    with status_to_stderr(quiet, soft_wrap=True):
        rep = run_bench(cfg, out, force=force)  # checks --out before any work
    s = rep["summary"]
    if "feedback" in s:
        console.print(f"Table 1: ASR {s['feedback']['asr']:.0%}, CSR {s['feedback']['csr']:.0%} with feedback; "
                      f"{s.get('no_feedback', {}).get('csr', 0):.0%} CSR without", markup=False, soft_wrap=True)
    typer.echo(str(Path(out) / "report.json"))
