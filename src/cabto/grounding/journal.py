"""The run journal: every completed unit of work, so that ``--resume`` never repeats one.

A JSON-lines file. The first line is a header with the fingerprint of the
world (task set, simulator, seed) and of the run's settings; each further line
is one unit's key and result, flushed and fsynced when the unit completes. A
line torn by a crash is ignored on reading. The grounding loop is
deterministic given the results of its units, so replaying recorded results
reproduces the interrupted run exactly up to where it stopped, and the run
then continues with fresh work.
"""

from __future__ import annotations

import fcntl
import json
import os
from pathlib import Path
from typing import Any

from cabto.errors import InputError

VERSION = 2  # 2: units start from a fresh scene (results of version 1 depended on worker history)


class Journal:
    """Recorded unit results, keyed by :func:`~cabto.grounding.work.unit_key`."""

    def __init__(self, path: str | os.PathLike[str], fingerprint: dict[str, Any], resume: bool = False):
        self.path = Path(path)
        self.fingerprint = fingerprint
        self.entries: dict[str, dict] = {}
        self.replayed = 0
        header = {"journal": VERSION, **fingerprint}
        self.path.parent.mkdir(parents=True, exist_ok=True)
        # One run per directory: a second one would interleave its lines with ours.
        self._lock = open(self.path.with_name(self.path.name + ".lock"), "w")
        try:
            fcntl.flock(self._lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            self._lock.close()
            raise InputError("another cabto run is writing to this directory; wait for it or choose another --out",
                             file=str(self.path.parent)) from None
        if resume and self.path.exists():
            self._load(header)
            self._file = open(self.path, "a", encoding="utf-8")
        else:
            self._file = open(self.path, "w", encoding="utf-8")
            self._write(header)

    def _load(self, header: dict) -> None:
        lines = self.path.read_text(encoding="utf-8").splitlines()
        try:
            found = json.loads(lines[0]) if lines else None
        except json.JSONDecodeError:
            found = None
        if found != header:
            raise InputError("the journal was written by a different run (task set, simulator, seed or settings "
                             "differ); rerun without --resume, or with the same options", file=str(self.path))
        good = 1
        for line in lines[1:]:
            try:
                rec = json.loads(line)
                self.entries[rec["key"]] = rec["result"]
                good += 1
            except (json.JSONDecodeError, KeyError, TypeError):
                break  # a line torn by a crash: what follows it was never acknowledged
        if good < len(lines):  # drop the torn tail so appended lines stay readable
            with open(self.path, "w", encoding="utf-8") as f:
                f.write("\n".join(lines[:good]) + "\n")

    def _write(self, rec: dict) -> None:
        self._file.write(json.dumps(rec, sort_keys=True) + "\n")
        self._file.flush()
        os.fsync(self._file.fileno())

    def get(self, key: str) -> dict | None:
        return self.entries.get(key)

    def record(self, key: str, result: dict) -> None:
        if key not in self.entries:
            self.entries[key] = result
            self._write({"key": key, "result": result})

    def close(self) -> None:
        if not self._file.closed:
            self._file.close()
        if not self._lock.closed:
            self._lock.close()  # releases the lock
