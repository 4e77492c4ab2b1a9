"""``cabto ground`` as a function: set up the world, executor, journal and plugins, run CABTO, write.

Everything that differs between installations (LM backend, simulator,
policy types) comes from the plugin registry by name.
"""

from __future__ import annotations

import json
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cabto
from cabto.errors import CabtoError, InputError
from cabto.grounding.executor import make_executor
from cabto.grounding.journal import Journal
from cabto.grounding.loop import Cabto, GroundingResult, Progress
from cabto.grounding.outputs import write_outputs
from cabto.grounding.runner import Runner
from cabto.grounding.settings import FETCH_OPTIONS, GroundingSettings
from cabto.grounding.work import Worker, WorkerSpec, plugin_registry
from cabto.io.files import STAGING, check_output_dir, publish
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
    except InputError as e:  # a declaration the scene contradicts: say in which file
        raise e.located(file=str(spec.taskset)) from None
    except UnrealizableState as e:
        raise e.init_error(spec.simulator, spec.taskset) from None


def ground_taskset(taskset: str | Path, out: str | Path, settings: GroundingSettings | None = None, *,
                   progress: Progress | None = None, force: bool = False, **fields: Any) -> GroundingRun:
    """Ground the task set in file ``taskset`` and write the run directory ``out``.

    ``settings`` holds every choice of the run; keyword ``fields`` are shorthand for
    ``GroundingSettings.make(**fields)`` (a loop ``config=GroundingConfig(...)`` among them).
    The executor, ``jobs``, ``ray_address``, ``unit_timeout`` and ``retries`` choose where
    simulator work runs; they never change the result. ``out`` is checked before any work
    (:func:`~cabto.io.files.check_output_dir`; ``force`` writes beside files cabto did not write)."""
    from cabto.io.taskset import dump_taskset, load_taskset
    from cabto.scene.reading.second import second_reading

    if settings is None:
        settings = GroundingSettings.make(**fields)
    elif fields:
        raise TypeError("give either settings or keyword fields, not both")
    st = settings
    out = check_output_dir(out, force=force or st.resume)  # before any work
    path = str(Path(taskset).resolve())
    ts = load_taskset(path)
    reg = plugin_registry(st.disabled, st.entry_points, st.plugins)
    sim_options = dict(st.simulator_options)
    probe_sim = reg.create("simulator", st.simulator, **sim_options)  # capabilities only; never loaded
    names = list(st.policy_types) if st.policy_types else [
        e.name for e in reg.entries("policy") if "opt-in" not in e.registration.capabilities]
    pol_options = {k: dict(v) for k, v in st.policy_options.items()}
    pts = {}
    for n in names:
        pt = reg.create("policy", n, **pol_options.get(n, {}))
        if pt.supports(probe_sim):
            pts[n] = pt
        elif st.policy_types:
            raise CabtoError(f"policy type {n!r} cannot run in simulator {st.simulator!r} "
                             f"(it needs {', '.join(sorted(pt.requires))})", field="--policy")
    if not pts:
        raise CabtoError(f"no installed policy type runs in simulator {st.simulator!r}", field="--sim")
    options = st.lm_options_for_backend()
    backend = reg.create("lm", st.lm, **options)
    # A backend that reads task sets (an LM) reads this one beside the offline reader; what it
    # decided is declared in the task set every worker builds (the text they get), and reported.
    second = second_reading(ts, backend)
    text = ""
    if second is not None and second.declares:
        ts = second.taskset
        text = dump_taskset(ts)
    spec = WorkerSpec(path, st.simulator, tuple(sorted(sim_options.items())),
                      tuple((n, tuple(sorted(pol_options.get(n, {}).items()))) for n in pts),
                      st.seed, tuple(st.disabled), st.entry_points, taskset_text=text, plugins=tuple(st.plugins))
    config = st.loop_config()
    fingerprint = {"cabto": cabto.__version__, "world": spec.digest(),
                   "settings": json.loads(json.dumps(st.fingerprint(list(pts)), default=str)),
                   "lm_options": json.loads(json.dumps({k: v for k, v in options.items() if k not in FETCH_OPTIONS},
                                                         sort_keys=True, default=str))}
    jobs, executor, unit_timeout = st.jobs, st.executor, st.unit_timeout
    # Built here, before anything is written, so that a scene that cannot be built stops the run at
    # once with one error, whichever executor would have run it.
    try:
        world: Worker | None = build_worker(spec)
    except CabtoError as e:
        if second is not None and second.taken:  # say what the model decided: it may be the cause
            e.message += (f" (the scene was read with {len(second.taken)} item(s) from {second.source}: "
                          f"{', '.join(second.taken[:6])}; --lm-option reading=off reads it offline)")
        raise
    if not (executor == "in-process" or (executor == "auto" and jobs <= 1 and not unit_timeout)):
        world.close()  # the workers build their own
        world = None
    try:
        journal = Journal(out / JOURNAL, fingerprint, resume=st.resume)
    except BaseException:
        if world is not None:
            world.close()
        raise
    try:
        with make_executor(spec, jobs, executor, ray_address=st.ray_address, unit_timeout=unit_timeout,
                           retries=st.retries, world=world) as ex:
            runner = Runner(ex, journal, progress)
            res = Cabto(ts, lm=backend, policy_types=pts, runner=runner, config=config, progress=progress).run()
        stats = getattr(backend, "stats", lambda: {})()
        usage = backend.usage().__dict__
        # Written to a staging folder and moved into place once every file is written: an export
        # that fails (a full disk, a file-size limit) leaves nothing that looks like a result.
        stage = out / STAGING
        shutil.rmtree(stage, ignore_errors=True)
        try:
            staged, report = write_outputs(res, stage, st.exports, settings=st.report(list(pts)),
                                           runner=runner.stats(), lm_usage=usage, lm_stats=stats,
                                           errors=runner.errors, reading=None if second is None else second.to_dict())
            moved = publish(stage, out)
        except BaseException:
            shutil.rmtree(stage, ignore_errors=True)
            raise
        written = [moved.get(p, p) for p in staged]
    finally:
        journal.close()
    return GroundingRun(res, report, written)
