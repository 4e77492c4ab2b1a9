"""Faults a user's machine throws at a run: signals (no worker left behind, one line, resumable), bad
output locations (one line before any work), a full disk and a file-size limit while writing (one
line, nothing that looks like a result). The real CLI, the real executors; a disk fault is injected
into the writer where the test cannot fill a disk."""

import errno
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from cabto.errors import InputError
from cabto.io.files import check_output_dir

SYMBOLIC = ("--sim", "symbolic", "--policy", "domain-action")  # a fast world: the faults are not physics


# -- output locations ----------------------------------------------------------------------------

@pytest.mark.parametrize("where, message", [
    ("", "an empty path"),
    ("FILE", "is a file, not a folder"),
    ("FILE/run", "which is a file"),
    ("/proc/cabto-run", "is on a kernel file system (proc)"),
    ("/sys/cabto-run", "is on a kernel file system (sys)"),
    ("/dev/null", "is on a kernel file system (dev)"),
], ids=["empty", "a-file", "under-a-file", "proc", "sys", "dev-null"])
def test_a_bad_output_location_is_one_line_before_any_work(cli, tmp_path, monkeypatch, where, message):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "FILE").write_text("mine")
    (tmp_path / "report.md").write_text("a report of mine")
    code, out, err = cli("ground", "cover", *SYMBOLIC, "--out", where, "-q")
    assert code == 1 and message in err, err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert "[proposal]" not in err  # nothing ran
    assert (tmp_path / "report.md").read_text() == "a report of mine" and (tmp_path / "FILE").read_text() == "mine"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["FILE", "report.md"]


def test_a_folder_of_other_files_is_refused_unless_forced(cli, tmp_path):
    (tmp_path / "notes.txt").write_text("keep me")
    code, _, err = cli("ground", "cover", *SYMBOLIC, "--out", tmp_path, "-q")
    assert code == 1 and "holds files cabto did not write (notes.txt)" in err and "--force" in err
    code, _, err = cli("ground", "cover", *SYMBOLIC, "--out", tmp_path, "-q", "--force")
    assert code == 0, err
    assert (tmp_path / "notes.txt").read_text() == "keep me" and (tmp_path / "report.json").exists()
    # cabto's own folder is its own: a rerun needs no --force
    code, _, err = cli("ground", "cover", *SYMBOLIC, "--out", tmp_path / "again", "-q")
    assert code == 0, err
    code, _, err = cli("ground", "cover", *SYMBOLIC, "--out", tmp_path / "again", "-q")
    assert code == 0, err


@pytest.mark.parametrize("there", [True, False], ids=["folder-there", "folder-to-make"])
def test_a_folder_that_cannot_be_written_is_said_with_its_cause(tmp_path, monkeypatch, there):
    # (as root, a read-only mode does not stop writes: the file system's answer is injected)
    import tempfile

    def refuse(*a, **k):
        raise OSError(errno.EROFS, "Read-only file system", str(tmp_path / "run"))

    if there:
        (tmp_path / "run").mkdir()
    monkeypatch.setattr(tempfile, "NamedTemporaryFile", refuse)
    monkeypatch.setattr(tempfile, "mkdtemp", refuse)
    with pytest.raises(InputError) as e:
        check_output_dir(tmp_path / "run" if there else tmp_path / "run" / "deeper")
    assert "cannot write to" in str(e.value) and "Read-only file system (a read-only file system" in str(e.value)
    assert sorted(p.name for p in tmp_path.iterdir()) == (["run"] if there else [])  # nothing made


# -- a full disk and a file-size limit while writing ----------------------------------------------

def test_a_full_disk_during_export_is_one_line_and_leaves_no_result(cli, tmp_path, monkeypatch):
    from cabto.grounding import outputs

    out = tmp_path / "run"
    code, _, err = cli("ground", "cover", *SYMBOLIC, "--out", out, "-q")
    assert code == 0, err
    before = {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file() and p.suffix != ".lock"}
    real = outputs.write_atomic
    calls = []

    def full(path, text):
        calls.append(path)
        if len(calls) == 3:
            raise OSError(errno.ENOSPC, "No space left on device", str(path))
        return real(path, text)

    monkeypatch.setattr(outputs, "write_atomic", full)
    fresh = tmp_path / "fresh"
    code, _, err = cli("ground", "cover", *SYMBOLIC, "--out", fresh, "-q")
    assert code == 1 and "No space left on device (the disk is full" in err and "Traceback" not in err
    assert err.strip().count("\n") == 0
    assert not (fresh / "report.json").exists() and not (fresh / "domain.pddl").exists()
    assert not (fresh / ".staging").exists() and not (fresh / "problems").exists()
    calls.clear()
    code, _, err = cli("ground", "cover", *SYMBOLIC, "--out", out, "-q", "--resume")
    assert code == 1
    after = {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file() and p.suffix != ".lock"}
    assert {k: v for k, v in after.items() if k.name != "journal.jsonl"} == {
        k: v for k, v in before.items() if k.name != "journal.jsonl"}  # the earlier result stands whole


def test_a_file_size_limit_is_one_line_and_leaves_no_result(tmp_path):
    import resource

    out = tmp_path / "run"

    def limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (4000, 4000))

    env = dict(os.environ, LITELLM_LOCAL_MODEL_COST_MAP="True")
    p = subprocess.run([sys.executable, "-m", "cabto", "ground", "cover", *SYMBOLIC, "--out", str(out), "-q"],
                       capture_output=True, text=True, preexec_fn=limit, env=env, timeout=300)
    assert p.returncode == 1, p.stderr
    assert "File too large (a file-size limit stopped the write: see ulimit -f)" in p.stderr
    assert "Traceback" not in p.stderr
    assert not (out / "report.json").exists() and not (out / ".staging").exists()


# -- signals -------------------------------------------------------------------------------------

def _children(pid: int) -> set[int]:
    out = set()
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                if int((d / "stat").read_text().rsplit(")", 1)[1].split()[1]) == pid:
                    out.add(int(d.name))
            except (OSError, ValueError, IndexError):
                pass
    return out


def _alive(pids) -> set[int]:
    out = set()
    for p in pids:
        try:
            state = Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if state != "Z":
            out.add(p)
    return out


def _descendants(pid: int) -> set[int]:
    out, todo = set(), [pid]
    while todo:
        kids = _children(todo.pop()) - out
        out |= kids
        todo.extend(kids)
    return out


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    except OSError:
        return ""


def _start(out: Path, *extra, taskset: str = "cover", needed: int = 3):
    """Start a grounding with two jobs; return it and its descendants once ``needed`` of them run
    (the pool: two workers and the resource tracker) and some work is in the journal."""
    env = dict(os.environ, LITELLM_LOCAL_MODEL_COST_MAP="True")
    proc = subprocess.Popen([sys.executable, "-m", "cabto", "ground", taskset, "--jobs", "2", "--out", str(out), "-q",
                             *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                            preexec_fn=lambda: signal.signal(signal.SIGHUP, signal.SIG_DFL))
    deadline = time.monotonic() + 180
    kids: set[int] = set()
    while time.monotonic() < deadline and proc.poll() is None:
        kids = _descendants(proc.pid)
        lines = (out / "journal.jsonl").read_text().count("\n") if (out / "journal.jsonl").exists() else 0
        if len(kids) >= needed and lines > 3:
            return proc, _descendants(proc.pid)
        time.sleep(0.2)
    proc.kill()
    raise AssertionError(f"the run did not start its workers (descendants {kids}, exit {proc.poll()})")


def _gone(pids, within: float = 15.0) -> set[int]:
    deadline = time.monotonic() + within
    while time.monotonic() < deadline and _alive(pids):
        time.sleep(0.2)
    return _alive(pids)


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads processes from /proc (Linux)")
def test_no_signal_leaves_a_worker_behind_and_the_run_resumes_to_the_same_bytes(tmp_path):
    out = tmp_path / "run"
    proc, kids = _start(out)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143, err
    assert "terminated (SIGTERM): what was verified is in" in err and "--resume" in err and "Traceback" not in err
    assert not _gone(kids), "workers outlived a SIGTERM"
    proc, kids = _start(out, "--resume")
    proc.send_signal(signal.SIGKILL)  # nothing runs in the parent: the workers must notice alone
    proc.wait(timeout=60)  # (not communicate: orphans would hold its pipes open)
    left = _gone(kids)
    for pid in left:  # leave nothing behind on this machine either, whatever the verdict
        os.kill(pid, signal.SIGKILL)
    assert not left, "workers outlived their parent's kill -9"
    proc.stdout.close()
    proc.stderr.close()
    env = dict(os.environ, LITELLM_LOCAL_MODEL_COST_MAP="True")
    done = subprocess.run([sys.executable, "-m", "cabto", "ground", "cover", "--jobs", "2", "--out", str(out), "-q",
                           "--resume"], capture_output=True, text=True, env=env, timeout=600)
    assert done.returncode == 0, done.stderr
    clean = subprocess.run([sys.executable, "-m", "cabto", "ground", "cover", "--out", str(tmp_path / "clean"), "-q"],
                           capture_output=True, text=True, env=env, timeout=600)
    assert clean.returncode == 0, clean.stderr
    assert (out / "domain.pddl").read_bytes() == (tmp_path / "clean" / "domain.pddl").read_bytes()
    rep = json.loads((out / "report.json").read_text())
    assert rep["metrics"]["csr"] == 1.0


@pytest.mark.slow
@pytest.mark.parametrize("sig, code, word", [(signal.SIGTERM, 143, "terminated (SIGTERM)"),
                                             (signal.SIGHUP, 129, "hung up (SIGHUP)")], ids=["SIGTERM", "SIGHUP"])
def test_sigterm_and_sighup_with_one_job_stop_in_one_line_and_resume(tmp_path, sig, code, word):
    env = dict(os.environ, LITELLM_LOCAL_MODEL_COST_MAP="True")
    out = tmp_path / "run"
    journal = out / "journal.jsonl"
    # as from a terminal: a runner started under nohup passes SIGHUP on ignored, which cabto respects
    proc = subprocess.Popen([sys.executable, "-m", "cabto", "ground", "cover", "--out", str(out), "-q"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                            preexec_fn=lambda: signal.signal(signal.SIGHUP, signal.SIG_DFL))
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:  # until it has done some work
        if journal.exists() and journal.read_text().count("\n") > 2:
            break
        time.sleep(0.1)
    assert proc.poll() is None, "the run ended before it could be stopped"
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == code, err
    assert f"{word}: what was verified is in" in err and "Traceback" not in err
    assert not (out / "report.json").exists()
    done = subprocess.run([sys.executable, "-m", "cabto", "ground", "cover", "--out", str(out), "-q", "--resume"],
                          capture_output=True, text=True, env=env, timeout=600)
    assert done.returncode == 0, done.stderr
    assert json.loads((out / "report.json").read_text())["metrics"]["csr"] == 1.0


@pytest.mark.slow
@pytest.mark.xdist_group("ray")
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads processes from /proc (Linux)")
def test_no_signal_leaves_a_ray_process_behind_and_the_run_resumes(tmp_path):
    """A local Ray instance is a tree of processes (GCS, raylet, two agents, one worker per actor);
    Ray's own agents outlive a driver's kill -9 by minutes, and Ray's SIGTERM handler printed a
    stack dump: the run must stop in one line and leave none of them."""
    pytest.importorskip("ray", reason="the Ray executor's test needs Ray (in the test extra)")
    out = tmp_path / "run"
    ray = ("--executor", "ray")
    # while Ray starts (its GCS is up, its handlers are in place, cabto's are not yet back)
    env = dict(os.environ, LITELLM_LOCAL_MODEL_COST_MAP="True")
    proc = subprocess.Popen([sys.executable, "-m", "cabto", "ground", "cover", "--jobs", "2", *ray, "--out",
                             str(tmp_path / "early"), "-q"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env)
    deadline, seen = time.monotonic() + 120, set()
    while time.monotonic() < deadline and proc.poll() is None:
        seen = _descendants(proc.pid)
        if any("gcs_server" in _cmdline(p) for p in seen):
            break
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    deadline = time.monotonic() + 90
    while proc.poll() is None and time.monotonic() < deadline:  # what it starts meanwhile counts too
        seen |= _descendants(proc.pid)
        time.sleep(0.05)
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 143 and "terminated (SIGTERM)" in err, err
    left = _gone(seen)
    assert not left, f"Ray processes outlived a SIGTERM during its start: {left}"
    proc, started = _start(out, *ray, needed=6)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=90)
    assert proc.returncode == 143, err
    assert "terminated (SIGTERM): what was verified is in" in err and "Traceback" not in err
    assert "SIGTERM received" not in err  # Ray's C++ handler did not take the signal
    assert [ln for ln in err.splitlines() if not ln.startswith("pybullet build time")] == [
        ln for ln in err.splitlines() if ln.startswith("terminated (SIGTERM)")], err  # one line (PyBullet's banner aside)
    left = _gone(started)
    assert not left, f"Ray processes outlived a SIGTERM: {left}"
    proc, started = _start(out, *ray, "--resume", needed=6)
    time.sleep(1.0)  # what cabto's sentinel has seen: a process that has lived past its 0.5 s look
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=60)
    left = _gone(started)
    for pid in left:
        os.kill(pid, signal.SIGKILL)
    assert not left, f"Ray processes outlived their driver's kill -9: {left}"
    proc.stdout.close()
    proc.stderr.close()
    # the journal is the executor's no more than the result is (test_executors.py: the same bytes
    # under every executor), so the run resumes in-process, without a third Ray start
    done = subprocess.run([sys.executable, "-m", "cabto", "ground", "cover", "--out", str(out), "-q", "--resume"],
                          capture_output=True, text=True, env=env, timeout=600)
    assert done.returncode == 0, done.stderr
    assert json.loads((out / "report.json").read_text())["metrics"]["csr"] == 1.0


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads processes from /proc (Linux)")
def test_the_sentinel_ends_what_a_killed_run_started_and_nothing_after_a_clean_end(tmp_path):
    """cabto.grounding.reaper: a run (here a small Python process) starts the sentinel, then a
    grandchild; kill -9 of the run ends the grandchild, a clean close() leaves it alone, and a
    process whose start time differs (a reused id) is never touched."""
    from cabto.grounding.reaper import _stop, start_time

    script = tmp_path / "run.py"
    script.write_text(
        "import subprocess, sys, time\n"
        "from cabto.grounding.reaper import Reaper\n"
        "r = Reaper()\n"
        "kid = subprocess.Popen(['sh', '-c', 'sleep 300'], start_new_session=True)\n"  # its own group, like Ray's
        "print(kid.pid, flush=True)\n"
        "if sys.argv[1] == 'clean':\n"
        "    time.sleep(1.0); r.close(); print('closed', flush=True)\n"
        "time.sleep(300)\n")
    for how in ("kill", "clean"):
        proc = subprocess.Popen([sys.executable, str(script), how], stdout=subprocess.PIPE, text=True)
        kid = int(proc.stdout.readline())
        if how == "kill":
            time.sleep(1.0)  # past the sentinel's look
            proc.kill()
            proc.wait()
            assert not _gone({kid}), "the sentinel did not end what the killed run started"
        else:
            assert proc.stdout.readline().strip() == "closed"
            proc.kill()
            proc.wait()
            time.sleep(1.0)
            assert _alive({kid}), "the sentinel ended a process after a clean close"
            _stop({kid: "0"})  # another start time: another process under a reused id
            assert _alive({kid})
            _stop({kid: start_time(kid)})
            assert not _gone({kid}, within=5)
        proc.stdout.close()
