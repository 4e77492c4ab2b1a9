"""The runner: units of work through the journal and an executor.

A unit already in the journal is answered from it (``--resume``); the others
run on the executor and are journaled the moment each completes, so a crash
or Ctrl-C loses only the units in flight.
"""

from __future__ import annotations

from typing import Any, Sequence

from cabto.grounding.executor import Executor, UnitFailure
from cabto.grounding.journal import Journal
from cabto.grounding.work import failed_result, result_from_json, result_to_json, unit_key
from cabto.sim.check import ExecutionContext


class Runner:
    def __init__(self, executor: Executor, journal: Journal | None = None):
        self.executor = executor
        self.journal = journal
        self.executed = {"probe": 0, "check": 0}
        self.replayed = 0
        self.sim_runs = 0  # policy executions in the simulator (probes + check starts)

    def run(self, units: Sequence[Any]) -> list[Any]:
        keys = [unit_key(u) for u in units]
        out: list[Any] = [None] * len(units)
        todo = []
        for i, (u, k) in enumerate(zip(units, keys)):
            rec = self.journal.get(k) if self.journal else None
            if rec is not None:
                out[i] = result_from_json(u, rec)
                self.replayed += 1
            else:
                todo.append(i)

        def done(j: int, result: Any) -> None:
            i = todo[j]
            if self.journal:
                self.journal.record(keys[i], result_to_json(result))

        results = self.executor.map([units[i] for i in todo], done)
        for j, r in zip(todo, results):
            if isinstance(r, UnitFailure):  # not journaled: a resumed run tries it again
                r = failed_result(units[j], r.reason)
            out[j] = r
            self.executed["check" if isinstance(r, ExecutionContext) else "probe"] += 1
        for r in out:
            self.sim_runs += len(r.outcomes) if isinstance(r, ExecutionContext) else int(r.before is not None)
        return out

    def stats(self) -> dict:
        return {**self.executor.stats(), "probes_run": self.executed["probe"], "checks_run": self.executed["check"],
                "replayed_from_journal": self.replayed, "policy_executions": self.sim_runs}
