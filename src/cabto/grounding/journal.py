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
        self._failed = False  # a write failed (a full disk): its error was raised, closing adds none
        header = {"journal": VERSION, **fingerprint}
        self.path.parent.mkdir(parents=True, exist_ok=True)
        # One run per directory: a second one would interleave its lines with ours.
        self._lock_path = self.path.with_name(self.path.name + ".lock")
        self._lock = self._take_lock()
        self._file = None
        try:
            if resume and self.path.exists():
                self._load(header)
                self._file = open(self.path, "a", encoding="utf-8")
            else:
                self._file = open(self.path, "w", encoding="utf-8")
                self._write(header)
        except BaseException:
            self.close()
            raise

    def _take_lock(self):
        """An exclusive lock on the lock file. The file is removed when the run ends, so the lock
        taken must be on the file still at that path (a run that opened it just before another
        removed it would otherwise hold a lock on a file nobody else sees)."""
        for _ in range(10):
            f = open(self._lock_path, "w")
            try:
                fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                f.close()
                raise InputError("another cabto run is writing to this directory; wait for it or choose another "
                                 "--out", file=str(self.path.parent)) from None
            try:
                if os.fstat(f.fileno()).st_ino == os.stat(self._lock_path).st_ino:
                    return f
            except FileNotFoundError:
                pass
            f.close()  # removed by the run that just ended: take the new one
        raise InputError("could not lock the run directory", file=str(self.path.parent))

    def _load(self, header: dict) -> None:
        from cabto.grounding.work import result_problem
        from cabto.io.files import read_text

        file = str(self.path)
        text = read_text(self.path, "journal")
        lines = text.splitlines()
        try:
            found = json.loads(lines[0])
        except json.JSONDecodeError:
            raise InputError("the first line is not a journal header (JSON); this is not a cabto journal, or "
                             "it was damaged: rerun without --resume", file=file, line=1) from None
        if not isinstance(found, dict) or "journal" not in found:
            raise InputError("the first line is not a journal header; rerun without --resume", file=file, line=1)
        if found.get("journal") != VERSION:
            raise InputError(f"the journal has version {found.get('journal')!r}; this cabto resumes version "
                             f"{VERSION} only: rerun without --resume", file=file, line=1)
        if found != header:
            raise InputError("the journal was written by a different run (task set, simulator, seed or settings "
                             "differ); rerun without --resume, or with the same options", file=file, line=1)
        good = 1
        for n, line in enumerate(lines[1:], 2):
            try:
                rec = json.loads(line)
                problem = (None if isinstance(rec, dict) and isinstance(rec.get("key"), str) and "result" in rec
                           else "expected an object with 'key' and 'result'")
                problem = problem or result_problem(rec["result"])
            except json.JSONDecodeError as e:
                problem = f"not JSON ({e.msg})"
            if problem is None:
                self.entries[rec["key"]] = rec["result"]
                good += 1
                continue
            if n < len(lines):  # a bad line with more after it: damage, not a crash's torn last line
                raise InputError(f"not a journal entry: {problem}; the journal is damaged: rerun without --resume",
                                 file=file, line=n)
            break  # the last line, torn by a crash: it was never acknowledged
        if good < len(lines):  # drop the torn tail so appended lines stay readable
            with open(self.path, "w", encoding="utf-8") as f:
                f.write("\n".join(lines[:good]) + "\n")

    def _write(self, rec: dict) -> None:
        try:
            self._file.write(json.dumps(rec, sort_keys=True) + "\n")
            self._file.flush()
            os.fsync(self._file.fileno())
        except OSError as e:  # a full disk: say which file (a write's error names none)
            e.filename = e.filename or str(self.path)
            self._failed = True
            raise

    def get(self, key: str) -> dict | None:
        return self.entries.get(key)

    def record(self, key: str, result: dict) -> None:
        if key not in self.entries:
            self.entries[key] = result
            self._write({"key": key, "result": result})

    def close(self) -> None:
        if self._file is not None and not self._file.closed:
            try:
                self._file.close()  # (closed even where the flush inside fails)
            except OSError as e:
                if not self._failed:  # else the write's own error says it, once
                    e.filename = e.filename or str(self.path)
                    raise
        if not self._lock.closed:
            # Removed while still held, so no other run can take a lock on a file about to vanish
            # (a second run opening it now fails to lock it, as it would have a moment earlier).
            try:
                self._lock_path.unlink()
            except FileNotFoundError:
                pass
            self._lock.close()  # releases the lock
