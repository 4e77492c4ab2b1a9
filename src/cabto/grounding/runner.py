"""The runner: units of work through the journal and an executor.

A unit already in the journal is answered from it (``--resume``); the others
run on the executor and are journaled the moment each completes, so a crash
or Ctrl-C loses only the units in flight.

The runner also keeps the account a report needs of what did not work: every
unit that plugin code made fail (the exception and where it was raised), and
every probe whose start the simulator could not realise (the reason and the
atoms, counted), so that a run which learns nothing says why.
"""

from __future__ import annotations

from collections import Counter
from typing import Any
from collections.abc import Callable, Sequence

from cabto.grounding.executor import Executor
from cabto.grounding.journal import Journal
from cabto.grounding.work import (
    CheckUnit,
    UnitFailure,
    failed_result,
    result_from_json,
    result_to_json,
    unit_key,
)
from cabto.plugins.contexts import ExecutionContext
from cabto.plugins.interfaces import Probe, Transition
from cabto.status import progress_logger

#: How many reasons and atoms the account of unrealised starts lists.
TOP = 8


class Runner:
    def __init__(self, executor: Executor, journal: Journal | None = None,
                 say: Callable[[str, str], None] | None = None):
        self.executor = executor
        self.journal = journal
        self.say = say or progress_logger("cabto.grounding")
        self.executed = {"probe": 0, "check": 0}
        self.replayed = 0
        self.sim_runs = 0  # policy executions in the simulator (probes + check starts)
        self.errors: list[dict] = []  # units that plugin code made fail
        self.probes = 0
        self.no_start: Counter[str] = Counter()  # reason -> probes without a start
        self.unrealized: Counter[str] = Counter()  # atom -> probes that could not realise it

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
                self._error(units[j], r)
                r = failed_result(units[j], r)
            out[j] = r
            self.executed["check" if isinstance(r, ExecutionContext) else "probe"] += 1
        for r in out:
            self.sim_runs += len(r.outcomes) if isinstance(r, ExecutionContext) else int(r.before is not None)
        self._count_starts([r for r in out if isinstance(r, Transition)])
        return out

    def _error(self, unit: Probe | CheckUnit, failure: UnitFailure) -> None:
        """Account for a unit that could not run: plugin code raised, or its worker kept crashing.
        Units failing the same way are one entry (with a count and the first few actions), said
        once in the progress output."""
        if isinstance(unit, Probe):
            kind, action, pt = "probe", f"{unit.skill}({', '.join(unit.args)})", unit.policy_type
        else:
            kind, action, pt = "check", unit.model.name, unit.policy.type
        error = failure.error or failure.reason
        for entry in self.errors:
            if (entry["unit"], entry["policy_type"], entry["error"], entry["where"]) == (kind, pt, error, failure.where):
                entry["count"] += 1
                if len(entry["actions"]) < TOP:
                    entry["actions"].append(action)
                return
        self.errors.append({"unit": kind, "policy_type": pt, "error": error, "where": failure.where,
                            "count": 1, "actions": [action]})
        self.say("error", f"{kind} {action} could not run: {error}"
                 + (f" (raised at {failure.where})" if failure.where else ""))

    def _count_starts(self, transitions: list[Transition]) -> None:
        if not transitions:
            return
        self.probes += len(transitions)
        missed = [t for t in transitions if t.before is None and (t.error or "").startswith("no start")]
        # Counted for the report, not said as it happens: exploration asks for starts that cannot be
        # (a robot standing elsewhere than it stands), and on a run that succeeds that is no fault to
        # act on. A run that falls short says it with its reasons (starts_line).
        for t in missed:
            self.no_start[t.error.removeprefix("no start: ")] += 1
            self.unrealized.update(str(a) for a in t.unrealized)

    def unrealized_starts(self) -> dict:
        """How many probes found no start, why, and which atoms the simulator could not realise."""
        return {"probes": self.probes, "without_start": sum(self.no_start.values()),
                "reasons": [{"reason": r, "count": n} for r, n in self.no_start.most_common(TOP)],
                "atoms": [{"atom": a, "count": n} for a, n in self.unrealized.most_common(TOP)]}

    def stats(self) -> dict:
        return {**self.executor.stats(), "probes_run": self.executed["probe"], "checks_run": self.executed["check"],
                "replayed_from_journal": self.replayed, "policy_executions": self.sim_runs,
                "units_not_run": sum(e["count"] for e in self.errors), "unrealized_starts": self.unrealized_starts()}
