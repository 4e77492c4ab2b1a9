"""``cabto ground`` as a function: set up the world, executor, journal and plugins, run CABTO, write.

Everything that differs between installations (LM backend, simulator,
policy types) comes from the plugin registry by name.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import cabto
from cabto.errors import CabtoError, InputError
from cabto.grounding.executor import make_executor
from cabto.grounding.journal import Journal
from cabto.grounding.loop import Cabto, GroundingConfig, GroundingResult, Progress
from cabto.grounding.outputs import EXPORTS, write_outputs
from cabto.grounding.runner import Runner
from cabto.grounding.work import Worker, WorkerSpec, plugin_registry
from cabto.plugins.interfaces import UnrealizableState

JOURNAL = "journal.jsonl"


@dataclass
class GroundingRun:
    result: GroundingResult
    report: dict
    written: list[Path]


def build_worker(spec: WorkerSpec) -> Worker:
    """The world of ``spec``, built in this process; a scene whose initial state the simulator cannot
    realise is one clear error naming the atoms (before any worker starts)."""
    try:
        return Worker(spec)
    except UnrealizableState as e:
        atoms = ", ".join(map(str, e.atoms))
        raise InputError(f"simulator {spec.simulator!r} cannot realise the initial state: {e.reason}"
                         + (f" ({atoms})" if atoms else ""), file=spec.taskset, field="init") from None


def ground_taskset(taskset: str | Path, out: str | Path, *, lm: str = "offline",
                   lm_options: dict[str, Any] | None = None, simulator: str = "pybullet",
                   simulator_options: dict[str, Any] | None = None,
                   policy_types: Sequence[str] | None = None, policy_options: dict[str, dict] | None = None,
                   config: GroundingConfig = GroundingConfig(), jobs: int = 1, exports: Sequence[str] = EXPORTS,
                   resume: bool = False, disabled: Sequence[str] = (), entry_points: bool = True,
                   progress: Progress | None = None, executor: str = "auto", ray_address: str | None = None,
                   unit_timeout: float | None = None, retries: int = 2, plugins: Sequence[str] = ()) -> GroundingRun:
    """Ground the task set in file ``taskset`` and write the run directory ``out``.

    ``executor`` (auto, in-process, pool, ray), ``jobs``, ``ray_address``, ``unit_timeout`` and
    ``retries`` choose where simulator work runs; they never change the result."""
    from cabto.io.taskset import load_taskset
    path = str(Path(taskset).resolve())
    ts = load_taskset(path)
    reg = plugin_registry(disabled, entry_points, plugins)
    sim_options = dict(simulator_options or {})
    probe_sim = reg.create("simulator", simulator, **sim_options)  # capabilities only; never loaded
    names = list(policy_types) if policy_types else [
        e.name for e in reg.entries("policy") if "opt-in" not in e.registration.capabilities]
    pol_options = {k: dict(v) for k, v in (policy_options or {}).items()}
    pts = {}
    for n in names:
        pt = reg.create("policy", n, **pol_options.get(n, {}))
        if pt.supports(probe_sim):
            pts[n] = pt
        elif policy_types:
            raise CabtoError(f"policy type {n!r} cannot run in simulator {simulator!r} "
                             f"(it needs {', '.join(sorted(pt.requires))})", field="--policy")
    if not pts:
        raise CabtoError(f"no installed policy type runs in simulator {simulator!r}", field="--sim")
    options = dict(lm_options or {})
    if lm in ("offline", "litellm"):
        options.setdefault("seed", config.seed)
    backend = reg.create("lm", lm, **options)
    spec = WorkerSpec(path, simulator, tuple(sorted(sim_options.items())),
                     tuple((n, tuple(sorted(pol_options.get(n, {}).items()))) for n in pts),
                     config.seed, tuple(disabled), entry_points, plugins=tuple(plugins))
    settings = {"lm": lm, "simulator": simulator, "policy_types": list(pts), "seed": config.seed,
                **{k: v for k, v in config.as_dict().items() if k != "seed"}}
    # How replies are fetched (from the cache only, or from a recording) does not change what they are.
    fetch = {"cache_only", "cache", "record", "retries", "backoff", "timeout"}
    fingerprint = {"cabto": cabto.__version__, "world": spec.digest(),
                   "settings": json.loads(json.dumps(settings, default=str)),
                   "lm_options": json.loads(json.dumps({k: v for k, v in options.items() if k not in fetch},
                                                         sort_keys=True, default=str))}
    out = Path(out)
    # Built here, before anything is written, so that a scene that cannot be built stops the run at
    # once with one error, whichever executor would have run it.
    world: Worker | None = build_worker(spec)
    if not (executor == "in-process" or (executor == "auto" and jobs <= 1 and not unit_timeout)):
        world.close()  # the workers build their own
        world = None
    try:
        journal = Journal(out / JOURNAL, fingerprint, resume=resume)
    except BaseException:
        if world is not None:
            world.close()
        raise
    try:
        with make_executor(spec, jobs, executor, ray_address=ray_address, unit_timeout=unit_timeout,
                           retries=retries, world=world) as ex:
            runner = Runner(ex, journal, progress)
            res = Cabto(ts, lm=backend, policy_types=pts, runner=runner, config=config, progress=progress).run()
        stats = getattr(backend, "stats", lambda: {})()
        usage = backend.usage().__dict__
        written, report = write_outputs(res, out, exports, settings=settings, runner=runner.stats(),
                                        lm_usage=usage, lm_stats=stats, errors=runner.errors)
    finally:
        journal.close()
    return GroundingRun(res, report, written)
