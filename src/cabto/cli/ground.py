"""``cabto ground``: the CABTO loop on a task set, with its outputs, progress and exit code."""

from __future__ import annotations

from pathlib import Path

import typer

from cabto.cli import FELL_SHORT
from cabto.cli.app import app, err_console, lm_choice, parse_options, registry


@app.command("ground")
def ground_cmd(
    taskset: str = typer.Argument(..., help="A task-set file or the name of a built-in task set."),
    out: str = typer.Option(..., "--out", help="Run directory: domain.pddl, problems/, bt/, system.json, "
                                                "report.json, report.md and the journal."),
    lm: str = typer.Option("offline", "--lm", help="LM backend: offline (no network), a plugin's backend, or "
                           "any litellm model string (openai/gpt-4o, anthropic/..., ollama/llama3)."),
    lm_option: list[str] | None = typer.Option(None, "--lm-option", metavar="KEY=VALUE",
                                                  help="Option for the LM backend (repeatable)."),
    lm_base_url: str | None = typer.Option(None, "--lm-base-url", help="An OpenAI-compatible server for "
                                              "the litellm backend (e.g. http://localhost:8000/v1)."),
    lm_cache_only: bool = typer.Option(False, "--lm-cache-only", help="Answer LM requests from the cache "
                                       "only; fail fast instead of calling out."),
    sim: str = typer.Option("pybullet", "--sim", help="Simulator: pybullet or a plugin's simulator."),
    sim_option: list[str] | None = typer.Option(None, "--sim-option", metavar="KEY=VALUE",
                                                   help="Option for the simulator (repeatable)."),
    policy: list[str] | None = typer.Option(None, "--policy", help="Policy type (repeatable; default: "
                                               "every installed one that runs in the simulator, except the "
                                               "opt-in keypoint and vla types)."),
    policy_option: list[str] | None = typer.Option(None, "--policy-option", metavar="KEY=VALUE",
                                                      help="Option for every chosen policy type (repeatable)."),
    seed: int = typer.Option(0, "--seed", help="Seed: the same seed gives the same result."),
    export: str = typer.Option("pddl,bt", "--export", help="What to write besides the report: pddl, bt."),
    jobs: int = typer.Option(1, "--jobs", min=1, help="Simulator workers (processes or Ray actors)."),
    executor: str = typer.Option("auto", "--executor", help="Where simulator work runs: auto (in-process for "
                                 "one job, else a process pool), in-process, pool, or ray (pip install 'cabto[ray]')."),
    ray_address: str | None = typer.Option(None, "--ray-address", help="An existing Ray cluster "
                                              "(default: start Ray locally with --jobs CPUs)."),
    unit_timeout: float | None = typer.Option(None, "--unit-timeout", min=0.1, help="Seconds one unit may "
                                                 "run before its worker is replaced and the unit retried."),
    retries: int = typer.Option(2, "--retries", min=0, help="Retries of a unit whose worker crashed or hung."),
    resume: bool = typer.Option(False, "--resume", help="Continue an interrupted run from its journal."),
    force: bool = typer.Option(False, "--force", help="Write the run into a folder that holds files cabto "
                               "did not write (they are left as they are)."),
    n_max: int = typer.Option(3, "--n-max", min=1, help="Policy attempts per action model (N_max)."),
    starts: int = typer.Option(5, "--starts", min=1, help="Sampled starts per consistency check."),
    min_rate: float = typer.Option(0.8, "--min-rate", min=0.0, max=1.0,
                                   help="Share of consistent starts that makes an action consistent."),
    max_fc: int = typer.Option(5, "--max-fc", min=0, help="Most planning-context feedback cycles."),
    planner: str = typer.Option("auto", "--planner", help="The completeness check's planner: auto (BT Expansion, "
                                "and at scale a Fast Downward plan regressed into a sound BT) or bt-expansion."),
    plan_time: float = typer.Option(60.0, "--plan-time", min=0.01, help="Seconds per goal for each planning call."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress on stderr."),
) -> None:
    """Ground a complete and consistent BT system for a task set (CABTO) and export it."""
    from cabto.grounding.executor import EXECUTORS
    from cabto.grounding.settings import GroundingSettings
    from cabto.status import status_to_stderr
    from cabto.grounding.outputs import EXPORTS
    from cabto.grounding.pipeline import ground_taskset
    from cabto.io.taskset import resolve_taskset_path

    if executor not in EXECUTORS:
        raise typer.BadParameter(f"expected one of {', '.join(EXECUTORS)}", param_hint="--executor")
    exports = [e.strip() for e in export.split(",") if e.strip()]
    bad = [e for e in exports if e not in EXPORTS]
    if bad:
        raise typer.BadParameter(f"unknown export {bad[0]!r}; expected {', '.join(EXPORTS)}", param_hint="--export")
    path = resolve_taskset_path(taskset)
    reg = registry()  # warnings about broken plugins, once
    lm, lm_options = lm_choice(reg, lm, lm_option, lm_base_url, lm_cache_only)
    console = err_console()

    popts = parse_options(policy_option, "--policy-option")
    names = list(dict.fromkeys(policy or ())) or None
    settings = GroundingSettings.make(
        lm=lm, lm_options=lm_options, simulator=sim, simulator_options=parse_options(sim_option, "--sim-option"),
        policy_types=names, policy_options={n: popts for n in (names or reg.names("policy"))} if popts else {},
        seed=seed, n_max=n_max, n_starts=starts, min_rate=min_rate, max_fc=max_fc, planner=planner,
        plan_time=plan_time, jobs=jobs, exports=exports,
        resume=resume, disabled=tuple(reg.disabled), executor=executor, ray_address=ray_address,
        unit_timeout=unit_timeout, retries=retries)
    try:
        with status_to_stderr(quiet):
            run = ground_taskset(path, out, settings, force=force)  # checks --out before any work
    except KeyboardInterrupt as e:
        from cabto.cli import stop_code

        code, word = stop_code(e)
        console.print(f"{word}: what was verified is in {Path(out) / 'journal.jsonl'}; "
                      "rerun the same command with --resume to continue", markup=False, soft_wrap=True)
        raise typer.Exit(code) from None
    m = run.report["metrics"]
    console.print(f"{run.result.taskset.name}: ASR {m['asr']:.0%}, CSR {m['csr']:.0%}, FC {m['fc']}, "
                  f"{m['acts']} actions, {m['conds']} condition predicates; "
                  f"{run.report['time_s']['total']:.1f} s", markup=False)
    hits = (run.report["lm"].get("stats") or {}).get("cache_hits", 0)
    if hits:
        console.print(f"{hits} LM answer(s) came from the cache ({run.report['lm']['usage']['calls']} request(s) "
                      "went out); --lm-option cache=off asks the model again", markup=False)
    typer.echo(str(Path(out) / "report.json"))
    if run.report["fell_short"]:
        for why in run.report["fell_short"]:
            console.print(f"fell short: {why}", markup=False, soft_wrap=True)
        starts = run.report["simulator"].get("unrealized_starts") or {}
        if starts.get("without_start"):  # it may be why: said here, with what could not be realised
            common = ", ".join(f"{a['atom']} ({a['count']}x)" for a in starts["atoms"][:3]) or "none named"
            console.print(f"exploration: {starts['without_start']} of {starts['probes']} probes found no start "
                          f"the simulator could realise; most often: {starts['reasons'][0]['reason']}; atoms: "
                          f"{common} (report.md: Starts the simulator could not realise)", markup=False,
                          soft_wrap=True)
        raise typer.Exit(FELL_SHORT)
