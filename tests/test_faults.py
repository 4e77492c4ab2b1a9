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


def test_a_folder_that_cannot_be_written_is_said_with_its_cause(tmp_path, monkeypatch):
    # (as root, a read-only mode does not stop writes: the file system's answer is injected)
    import tempfile

    def refuse(*a, **k):
        raise OSError(errno.EROFS, "Read-only file system", str(tmp_path / "run"))

    monkeypatch.setattr(tempfile, "NamedTemporaryFile", refuse)
    with pytest.raises(InputError) as e:
        check_output_dir(tmp_path / "run")
    assert "cannot write to" in str(e.value) and "Read-only file system (a read-only file system" in str(e.value)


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


def _start(out: Path, *extra):
    env = dict(os.environ, LITELLM_LOCAL_MODEL_COST_MAP="True")
    proc = subprocess.Popen([sys.executable, "-m", "cabto", "ground", "cover", "--jobs", "2", "--out", str(out), "-q",
                             *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                            preexec_fn=lambda: signal.signal(signal.SIGHUP, signal.SIG_DFL))
    deadline = time.monotonic() + 120
    kids: set[int] = set()
    while time.monotonic() < deadline and proc.poll() is None:
        kids = _children(proc.pid)
        lines = (out / "journal.jsonl").read_text().count("\n") if (out / "journal.jsonl").exists() else 0
        if len(kids) >= 3 and lines > 3:  # two workers and the resource tracker, and work done
            return proc, kids
        time.sleep(0.2)
    proc.kill()
    raise AssertionError(f"the run did not start its workers (children {kids}, exit {proc.poll()})")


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
