"""Ends the processes a run started when the run ends without ending them (``kill -9``, the OOM
killer): a small sentinel process, a child of the run, notes the run's descendants every
:data:`POLL_S` seconds while it holds a pipe from the run; when the pipe closes without the word
``done``, it stops every process it saw that is still the same process (same start time, so a
reused id is never hit).

Why a sentinel of its own: a local Ray instance started by ``ray.init`` is a tree of processes
(``gcs_server``, ``raylet``, the dashboard and runtime-env agents, one worker per actor). Ray ends
most of them when the driver dies, but its agents poll for the raylet and linger a minute or more
(measured: 1.5–3 min with Ray 2.61), and nothing else would end them. The process pool's workers
need no sentinel: each watches its parent (:func:`cabto.grounding.executor._die_with`).

Linux only (it reads ``/proc``); elsewhere :class:`Reaper` does nothing.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

#: Seconds between two looks at the run's processes.
POLL_S = 0.5
#: Seconds between SIGTERM and SIGKILL for a process that does not end.
GRACE_S = 2.0


def _stat(pid: int) -> list[str]:
    """The fields of ``/proc/PID/stat`` after the command name (state first), or [] if gone."""
    try:
        # the command name (field 2) may hold spaces and parentheses: split after its last ')'
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return []


def start_time(pid: int) -> str | None:
    """The kernel's start time of ``pid`` (field 22 of ``/proc/PID/stat``), or ``None`` if gone."""
    fields = _stat(pid)
    return fields[19] if len(fields) > 19 else None


def descendants(pid: int) -> dict[int, str]:
    """Every living descendant of ``pid``, with its start time."""
    children: dict[int, list[int]] = {}
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        fields = _stat(int(d.name))
        if len(fields) < 2 or not fields[1].isdigit():
            continue
        ppid = int(fields[1])
        children.setdefault(ppid, []).append(int(d.name))
    out: dict[int, str] = {}
    todo = list(children.get(pid, []))
    while todo:
        p = todo.pop()
        t = start_time(p)
        if t is not None and p not in out:
            out[p] = t
            todo.extend(children.get(p, []))
    return out


class Reaper:
    """The run's side of the sentinel: started before the processes it is to end; ``close()``
    (a clean end, after they were ended) lets it go without stopping anything."""

    def __init__(self) -> None:
        self._proc: subprocess.Popen | None = None
        if not Path("/proc/self/stat").exists():
            return
        self._proc = subprocess.Popen([sys.executable, "-m", "cabto.grounding.reaper", str(os.getpid())],
                                      stdin=subprocess.PIPE, text=True, close_fds=True)

    def close(self) -> None:
        if self._proc is None:
            return
        try:
            self._proc.stdin.write("done\n")
            self._proc.stdin.close()
        except (BrokenPipeError, OSError):
            pass
        try:
            self._proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self._proc.kill()
        self._proc = None


def _stop(watched: dict[int, str]) -> None:
    alive = {p for p, t in watched.items() if start_time(p) == t}
    for p in alive:
        try:
            os.kill(p, signal.SIGTERM)
        except OSError:
            pass
    deadline = time.monotonic() + GRACE_S
    while alive and time.monotonic() < deadline:
        time.sleep(0.05)
        alive = {p for p in alive if start_time(p) == watched[p] and not _zombie(p)}
    for p in alive:
        try:
            os.kill(p, signal.SIGKILL)
        except OSError:
            pass


def _zombie(pid: int) -> bool:
    fields = _stat(pid)
    return not fields or fields[0] == "Z"


def sentinel() -> None:
    # Ctrl-C and a hang-up reach the whole process group: they are the run's to handle, and the
    # sentinel must outlive it to do its work.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGHUP, signal.SIG_IGN)
    parent, me = int(sys.argv[1]), os.getpid()
    ended: list[str] = []

    def read() -> None:
        ended.append(sys.stdin.readline().strip())  # "done", or "" when the pipe closed

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    watched: dict[int, str] = {}
    while reader.is_alive():
        watched.update((p, t) for p, t in descendants(parent).items() if p != me)
        reader.join(POLL_S)
    if ended != ["done"]:  # the run died: whatever it left is still in ``watched``
        _stop(watched)


if __name__ == "__main__":
    sentinel()
