"""Executors: where the independent units of grounding run.

:class:`InProcessExecutor` runs units one after another in this process
(debugging, ``--jobs 1``); :class:`PoolExecutor` runs them on a local pool of
worker processes, each holding one :class:`~cabto.grounding.work.World`
(``--jobs N``). Both return results in the order of the units, whatever order
they finished in, so a run's outputs do not depend on the executor or the
number of workers. Results stream to ``on_result`` as they complete (the
journal records each one at once).
"""

from __future__ import annotations

import multiprocessing as mp
from abc import ABC, abstractmethod
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any, Callable, Sequence

from cabto.grounding.work import World, WorldSpec

OnResult = Callable[[int, Any], None]


class Executor(ABC):
    """Runs work units against a world; results come back in unit order."""

    name: str = ""
    workers: int = 1

    @abstractmethod
    def map(self, units: Sequence[Any], on_result: OnResult | None = None) -> list[Any]:
        """Run ``units``; call ``on_result(index, result)`` as each completes."""

    def close(self) -> None:
        """Free the workers."""

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class InProcessExecutor(Executor):
    """One world in this process."""

    name = "in-process"

    def __init__(self, spec: WorldSpec):
        self.spec = spec
        self._world: World | None = None

    @property
    def world(self) -> World:
        if self._world is None:
            self._world = World(self.spec)
        return self._world

    def map(self, units, on_result=None):
        out = []
        for i, u in enumerate(units):
            r = self.world.run(u)
            if on_result:
                on_result(i, r)
            out.append(r)
        return out

    def close(self) -> None:
        if self._world is not None:
            self._world.close()
            self._world = None


_WORLD: World | None = None


def _init_worker(spec: WorldSpec) -> None:
    global _WORLD
    _WORLD = World(spec)


def _run_unit(unit):
    assert _WORLD is not None, "worker not initialized"
    return _WORLD.run(unit)


class PoolExecutor(Executor):
    """A local pool of ``workers`` processes (spawned: PyBullet and fork do not mix), one world each."""

    name = "process-pool"

    def __init__(self, spec: WorldSpec, workers: int):
        self.spec = spec
        self.workers = max(1, int(workers))
        self._pool: ProcessPoolExecutor | None = None

    def _ensure(self) -> ProcessPoolExecutor:
        if self._pool is None:
            self._pool = ProcessPoolExecutor(self.workers, mp_context=mp.get_context("spawn"),
                                             initializer=_init_worker, initargs=(self.spec,))
        return self._pool

    def map(self, units, on_result=None):
        if not units:
            return []
        pool = self._ensure()
        futures = {pool.submit(_run_unit, u): i for i, u in enumerate(units)}
        out: list[Any] = [None] * len(units)
        pending = set(futures)
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for f in sorted(done, key=futures.__getitem__):
                i = futures[f]
                out[i] = f.result()
                if on_result:
                    on_result(i, out[i])
        return out

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(cancel_futures=True)
            self._pool = None


def make_executor(spec: WorldSpec, jobs: int = 1) -> Executor:
    """In-process for one job, a process pool for more."""
    return InProcessExecutor(spec) if jobs <= 1 else PoolExecutor(spec, jobs)
