"""Executors: where the independent units of grounding run.

- :class:`InProcessExecutor`: one world in this process, units one after
  another (debugging, ``--jobs 1``).
- :class:`PoolExecutor`: a local pool of worker processes, one world each
  (``--jobs N``, the default for N > 1).
- :class:`RayExecutor`: one Ray actor per worker, each holding one world, on a
  local Ray instance or an existing cluster (``--executor ray [--ray-address
  ADDR]``; ``pip install cabto[ray]``; Ray is imported only when chosen).

Every executor returns results in the order of the units, whatever order they
finished in, and each unit's result depends on the unit alone (see
:mod:`cabto.grounding.work`), so a run's outputs are byte-identical whichever
executor ran it with however many workers. Results stream to ``on_result`` as
they complete (the journal records each at once).

Faults: a worker process that dies (killed, segfault, out of memory) or runs
one unit past ``unit_timeout`` seconds is replaced and the unit retried, at
most ``retries`` times; after that the unit's result is a :class:`UnitFailure`
and the run goes on (the runner turns it into a failed probe or check). An
exception raised by plugin code inside a unit is a failure at once: retrying a
deterministic error would only repeat it. It is caught inside the worker
(:meth:`Worker.run_guarded`), so every executor returns the same
:class:`UnitFailure` for it, naming the exception and where it was raised; a
world that could not be built (the worker's initializer raised) answers every
unit with that error instead of printing a traceback per worker.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import threading
import time
from abc import ABC, abstractmethod
from collections import deque
from contextlib import contextmanager
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any
from collections.abc import Callable, Sequence

from cabto.errors import CabtoError, Stopped
from cabto.grounding.reaper import Reaper
from cabto.grounding.work import UnitFailure, Worker, WorkerSpec, plugin_error

OnResult = Callable[[int, Any], None]
POLL_S = 0.2  # how often a pool with a unit timeout looks for hung workers

EXECUTORS = ("auto", "in-process", "pool", "ray")


class Executor(ABC):
    """Runs work units against a world; results come back in unit order."""

    name: str = ""
    workers: int = 1

    def __init__(self) -> None:
        self.retried = 0  # units rerun after a worker crashed or hung
        self.failed = 0  # units given up on

    @abstractmethod
    def map(self, units: Sequence[Any], on_result: OnResult | None = None) -> list[Any]:
        """Run ``units``; call ``on_result(index, result)`` as each completes."""

    def close(self) -> None:  # noqa: B027 (a no-op default: an executor with no workers has nothing to free)
        """Free the workers."""

    def stats(self) -> dict:
        return {"executor": self.name, "workers": self.workers, "retried_units": self.retried,
                "failed_units": self.failed}

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class InProcessExecutor(Executor):
    """One world in this process."""

    name = "in-process"

    def __init__(self, spec: WorkerSpec, world: Worker | None = None):
        super().__init__()
        self.spec = spec
        self._world: Worker | None = world

    @property
    def world(self) -> Worker:
        if self._world is None:
            self._world = Worker(self.spec)
        return self._world

    def map(self, units, on_result=None):
        out = []
        for i, u in enumerate(units):
            r = self.world.run_guarded(u)
            if isinstance(r, UnitFailure):
                self.failed += 1
            elif on_result:
                on_result(i, r)
            out.append(r)
        return out

    def close(self) -> None:
        if self._world is not None:
            self._world.close()
            self._world = None


_WORLD: Worker | UnitFailure | None = None


def _build_world(spec: WorkerSpec) -> Worker | UnitFailure:
    """A worker's world, or the :class:`UnitFailure` every unit gets when it cannot be built."""
    try:
        return Worker(spec)
    except Exception as e:  # reported with each unit, never as a traceback from the initializer
        return plugin_error(e, "building the world")


def _run_in(world: Worker | UnitFailure, unit):
    return world if isinstance(world, UnitFailure) else world.run_guarded(unit)


def _init_worker(spec: WorkerSpec, parent: int | None = None) -> None:
    global _WORLD
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    if parent is not None:
        _die_with(parent)
    _WORLD = _build_world(spec)


def _die_with(parent: int) -> None:
    """End this worker when the process that started it ends, however it ends (``kill -9``
    included, which leaves a pool's workers blocked on their pipe forever): a daemon thread
    watches the parent's id. (Linux's parent-death signal is not used: it fires when the *thread*
    that spawned the worker ends, which need not be the process.)"""
    import threading

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(0.5)
        os._exit(1)

    if os.getppid() != parent:
        os._exit(1)
    threading.Thread(target=watch, name="cabto-parent-watch", daemon=True).start()


def _run_unit(unit):
    assert _WORLD is not None, "worker not initialized"
    return _run_in(_WORLD, unit)


class PoolExecutor(Executor):
    """A local pool of ``workers`` processes (spawned: PyBullet and fork do not mix), one world each."""

    name = "process-pool"

    def __init__(self, spec: WorkerSpec, workers: int, *, unit_timeout: float | None = None, retries: int = 2):
        super().__init__()
        self.spec = spec
        self.workers = max(1, int(workers))
        self.unit_timeout = unit_timeout
        self.retries = retries
        self._pool: ProcessPoolExecutor | None = None

    def _ensure(self) -> ProcessPoolExecutor:
        if self._pool is None:
            self._pool = ProcessPoolExecutor(self.workers, mp_context=mp.get_context("spawn"),
                                             initializer=_init_worker, initargs=(self.spec, os.getpid()))
        return self._pool

    def worker_pids(self) -> list[int]:
        """The worker processes' ids (for tests and monitoring)."""
        procs = getattr(self._pool, "_processes", None) or {}
        return sorted(procs)

    def _discard(self) -> None:
        """Kill every worker of a broken or hung pool; the next round starts a fresh one."""
        pool, self._pool = self._pool, None
        if pool is None:
            return
        for pid in list(getattr(pool, "_processes", None) or {}):
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        pool.shutdown(wait=True, cancel_futures=True)

    def map(self, units, on_result=None):
        out: list[Any] = [None] * len(units)
        attempts = [0] * len(units)
        pending = set(range(len(units)))
        while pending:
            try:
                pool = self._ensure()
                futures = {pool.submit(_run_unit, units[i]): i for i in sorted(pending)}
            except BrokenProcessPool:  # a worker died while idle: start afresh, nothing was lost
                self._discard()
                continue
            started: dict[Any, float] = {}
            waiting = set(futures)
            trouble: set[int] = set()  # units running when a worker died or hung
            while waiting and not trouble:
                done, waiting = wait(waiting, timeout=POLL_S, return_when=FIRST_COMPLETED)
                broken = False
                for f in sorted(done, key=futures.__getitem__):
                    i = futures[f]
                    try:
                        out[i] = f.result()
                    except BrokenProcessPool:
                        broken = True
                        continue
                    except Exception as e:  # a result that could not come back (unpicklable...)
                        out[i] = plugin_error(e, "returning a unit's result")
                    pending.discard(i)
                    if isinstance(out[i], UnitFailure):
                        self.failed += 1
                    elif on_result:
                        on_result(i, out[i])
                now = time.monotonic()
                for f in waiting:
                    if f.running():
                        started.setdefault(f, now)
                if broken:  # the units in flight when a worker died; all broken ones if none was seen
                    lost = {futures[f] for f in futures if futures[f] in pending}
                    trouble = {futures[f] for f in started if futures[f] in lost} or lost
                elif self.unit_timeout:
                    trouble = {futures[f] for f, t in started.items()
                               if f in waiting and now - t > self.unit_timeout}
            if trouble:
                self._discard()
                for i in sorted(trouble):
                    attempts[i] += 1
                    if attempts[i] > self.retries:
                        out[i] = UnitFailure(f"its worker crashed or hung {attempts[i]} times")
                        pending.discard(i)
                        self.failed += 1
                    else:
                        self.retried += 1
        return out

    def close(self, grace: float = 5.0) -> None:
        """Shut the pool down; a worker that has not exited after ``grace`` seconds (one stopped or
        hung in a unit nobody waits for any more) is killed, so closing never hangs."""
        pool, self._pool = self._pool, None
        if pool is None:
            return
        procs = list((getattr(pool, "_processes", None) or {}).values())
        pool.shutdown(wait=False, cancel_futures=True)
        deadline = time.monotonic() + grace
        for proc in procs:
            proc.join(max(0.0, deadline - time.monotonic()))
        for proc in procs:
            if proc.is_alive():
                proc.kill()
        pool.shutdown(wait=True)


class _RayWorker:
    """A Ray actor's state: one world, reused across units."""

    def __init__(self, spec: WorkerSpec):
        self.world = _build_world(spec)

    def pid(self) -> int:
        return os.getpid()

    def run(self, unit):
        return _run_in(self.world, unit)


class RayExecutor(Executor):
    """``workers`` Ray actors, each holding one world (one CPU each)."""

    name = "ray"

    def __init__(self, spec: WorkerSpec, workers: int, *, address: str | None = None,
                 unit_timeout: float | None = None, retries: int = 2):
        super().__init__()
        try:
            import ray
        except ImportError:
            raise CabtoError("the Ray executor needs Ray: pip install 'cabto[ray]'", field="--executor") from None
        self.ray = ray
        self.spec = spec
        self.workers = max(1, int(workers))
        self.unit_timeout = unit_timeout
        self.retries = retries
        self._started_ray = False
        self._reaper: Reaper | None = None
        if not ray.is_initialized():
            kw: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False, "logging_level": "ERROR"}
            if address:
                kw["address"] = address
            else:
                kw["num_cpus"] = self.workers
                # Ray's processes outlive a driver killed with -9 by minutes: a sentinel ends them
                self._reaper = Reaper()
            try:
                with _keep_signal_handlers():
                    ray.init(**kw)
            except BaseException as e:
                # Not a clean end: what Ray started is shut down, and the sentinel (not told
                # "done") ends whatever is left once this process is gone.
                try:
                    ray.shutdown()
                except Exception:
                    pass
                if isinstance(e, SystemExit) and e.code in (signal.SIGTERM, signal.SIGHUP):
                    # a signal during ray.init met Ray's own handler (sys.exit(signum)): stop as
                    # cabto's handler would have
                    raise Stopped(int(e.code)) from None
                raise
            self._started_ray = True
        self._actor_class = ray.remote(num_cpus=1, max_restarts=0, max_task_retries=0)(_RayWorker)
        self.actors = [self._new_actor() for _ in range(self.workers)]

    def _new_actor(self):
        return self._actor_class.remote(self.spec)

    def worker_pids(self) -> list[int]:
        return sorted(self.ray.get([a.pid.remote() for a in self.actors]))

    def _replace(self, actor) -> Any:
        try:
            self.ray.kill(actor, no_restart=True)
        except Exception:  # already gone
            pass
        new = self._new_actor()
        self.actors = [new if a is actor else a for a in self.actors]
        return new

    def map(self, units, on_result=None):
        ray = self.ray
        out: list[Any] = [None] * len(units)
        attempts = [0] * len(units)
        queue = deque(range(len(units)))
        idle = list(self.actors)
        inflight: dict[Any, tuple[int, Any, float]] = {}
        while queue or inflight:
            while queue and idle:
                i, actor = queue.popleft(), idle.pop(0)
                inflight[actor.run.remote(units[i])] = (i, actor, time.monotonic())
            ready, _ = ray.wait(list(inflight), num_returns=1, timeout=POLL_S)
            now = time.monotonic()
            lost: list[tuple[int, Any]] = []
            for ref in ready:
                i, actor, _t = inflight.pop(ref)
                try:
                    out[i] = ray.get(ref)
                except (ray.exceptions.RayActorError, ray.exceptions.WorkerCrashedError):
                    lost.append((i, actor))
                    continue
                except ray.exceptions.RayTaskError as e:  # a result that could not come back: no retry
                    out[i] = plugin_error(e.cause if e.cause is not None else e, "returning a unit's result")
                idle.append(actor)
                if isinstance(out[i], UnitFailure):
                    self.failed += 1
                elif on_result:
                    on_result(i, out[i])
            if self.unit_timeout:
                for ref, (i, actor, t) in list(inflight.items()):
                    if now - t > self.unit_timeout:
                        del inflight[ref]
                        lost.append((i, actor))
            for i, actor in lost:
                idle.append(self._replace(actor))
                attempts[i] += 1
                if attempts[i] > self.retries:
                    out[i] = UnitFailure(f"its worker crashed or hung {attempts[i]} times")
                    self.failed += 1
                else:
                    self.retried += 1
                    queue.appendleft(i)
        return out

    def close(self) -> None:
        for a in self.actors:
            try:
                self.ray.kill(a, no_restart=True)
            except Exception:
                pass
        self.actors = []
        if self._started_ray:
            self.ray.shutdown()
            self._started_ray = False
        if self._reaper is not None:
            self._reaper.close()
            self._reaper = None


@contextmanager
def _keep_signal_handlers():
    """Keep the handlers of SIGTERM, SIGHUP and SIGINT across ``ray.init``, which installs its own
    (its C++ core prints a stack dump on SIGTERM and dies, so the run could not stop cleanly).
    While ``ray.init`` runs, Ray's handlers are in place: a SIGTERM then is Ray's ``sys.exit``
    (turned into :class:`Stopped` above) or, in the last moments of the start, its C++ handler's
    stack dump; the sentinel ends Ray's processes either way."""
    sigs = (signal.SIGTERM, signal.SIGHUP, signal.SIGINT)
    main = threading.current_thread() is threading.main_thread()
    saved = {s: signal.getsignal(s) for s in sigs} if main else {}
    try:
        yield
    finally:
        for s, h in saved.items():
            if h is not None:
                signal.signal(s, h)


def make_executor(spec: WorkerSpec, jobs: int = 1, executor: str = "auto", *, ray_address: str | None = None,
                  unit_timeout: float | None = None, retries: int = 2, world: Worker | None = None) -> Executor:
    """``auto``: in-process for one job, a process pool for more. ``world``: one already built from
    ``spec`` in this process, which an in-process executor uses instead of building its own."""
    if executor not in EXECUTORS:
        raise CabtoError(f"unknown executor {executor!r}; expected one of {', '.join(EXECUTORS)}", field="--executor")
    if executor == "ray":
        return RayExecutor(spec, jobs, address=ray_address, unit_timeout=unit_timeout, retries=retries)
    if executor == "in-process" or (executor == "auto" and jobs <= 1 and not unit_timeout):
        return InProcessExecutor(spec, world)
    return PoolExecutor(spec, jobs, unit_timeout=unit_timeout, retries=retries)
