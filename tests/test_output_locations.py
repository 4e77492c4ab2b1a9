"""Every command that writes checks where before any work, and writes a result whole or not at all:
``export pddl``, ``plan``, ``import pddl``, ``bench``, ``run`` and ``scene --png`` beside
``ground`` (whose cases are in test_faults.py). A full disk is injected into the writer, and, where
the machine lets a test mount one, is a real tmpfs of a few kilobytes."""

from __future__ import annotations

import errno
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

DEV = Path(__file__).resolve().parent / "data" / "pddl_dev"
SYMBOLIC = ("--sim", "symbolic", "--policy", "domain-action")


@pytest.fixture(scope="module")
def system(tmp_path_factory) -> Path:
    """A grounded Cover system (symbolic: what is tested here is where files go, not physics)."""
    from cabto.cli import main

    out = tmp_path_factory.mktemp("system") / "run"
    with pytest.raises(SystemExit) as e:
        main(["ground", "cover", *SYMBOLIC, "--out", str(out), "-q"])
        raise SystemExit(0)
    assert e.value.code in (0, None)
    return out / "system.json"


def _commands(system: Path | None) -> dict[str, tuple]:
    """Each writing command, with ``{}`` where its output location goes."""
    return {
        "export": ("export", "pddl", "cover", "--out", "{}"),
        "plan": ("plan", "cover", "--out", "{}", "--export", "ascii"),
        "bench": ("bench", "cover", "--tables", "proposal", "--out", "{}", "-q"),
        "run": ("run", "cover", "--system", str(system), "--out", "{}", "--no-frames", *SYMBOLIC[:2]),
        "import": ("import", "pddl", DEV / "cupboard_domain.pddl", DEV / "cupboard_problem.pddl", "--out", "{}"),
        "scene": ("scene", "cover", "--png", "{}"),
    }


def _fill(args: tuple, where) -> list[str]:
    return [str(where) if a == "{}" else str(a) for a in args]


FOLDER_CASES = [
    ("", "an empty path"),
    ("FILE", "is a file, not a folder"),
    ("FILE/out", "which is a file"),
    ("/proc/cabto-out", "is on a kernel file system (proc)"),
    ("/sys/cabto-out", "is on a kernel file system (sys)"),
    ("/dev/null", "is on a kernel file system (dev)"),
    ("MINE", "holds files cabto did not write (notes.txt)"),
    ("d/" + "y" * 256, "a name in the path is 256 bytes"),
    ("LINK", "LINK is a link to nowhere, which does not exist"),
]
FILE_CASES = [
    ("", "an empty path"),
    ("FILE", "exists; choose another name, or pass --force"),
    ("FILE/out.yaml", "which is a file"),
    ("/proc/cabto.yaml", "is on a kernel file system (proc)"),
    ("/dev/null", "is on a kernel file system (dev)"),
    ("MINE", "is a folder; name the file to write"),
    ("x" * 300 + ".yaml", "a name in the path is 305 bytes (xxxxxxxxxxxxxxxxxxxx...); file systems allow 255"),
    ("LINK", "LINK is a link to nowhere, which does not exist"),
]


@pytest.mark.parametrize("command", ["export", "plan", "bench", "run"])
@pytest.mark.parametrize("where, message", FOLDER_CASES, ids=[c[1].split()[0] + "-" + c[0].split("/")[-1]
                                                             for c in FOLDER_CASES])
def test_a_bad_output_folder_is_one_line_before_any_work(cli, tmp_path, monkeypatch, system, command, where,
                                                         message):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "FILE").write_text("mine")
    (tmp_path / "MINE").mkdir()
    (tmp_path / "MINE" / "notes.txt").write_text("keep me")
    (tmp_path / "LINK").symlink_to("nowhere")
    code, out, err = cli(*_fill(_commands(system)[command], where))
    assert code == 1 and message in err, err
    assert err.strip().count("\n") == 0 and "Traceback" not in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["FILE", "LINK", "MINE"]  # nothing made
    assert [p.name for p in (tmp_path / "MINE").iterdir()] == ["notes.txt"]
    assert (tmp_path / "FILE").read_text() == "mine"


@pytest.mark.parametrize("command", ["import", "scene"])
@pytest.mark.parametrize("where, message", FILE_CASES, ids=[c[1].split()[0] + "-" + c[0][:12].split("/")[-1]
                                                           for c in FILE_CASES])
def test_a_bad_output_file_is_one_line_before_any_work(cli, tmp_path, monkeypatch, command, where, message):
    if command == "scene" and where == "FILE":
        pytest.skip("a render replaces the image of an earlier one: the next test checks it does")
    monkeypatch.chdir(tmp_path)
    (tmp_path / "FILE").write_text("mine")
    (tmp_path / "MINE").mkdir()
    (tmp_path / "LINK").symlink_to("nowhere")
    code, out, err = cli(*_fill(_commands(None)[command], where))
    what = "--png" if command == "scene" else "--out"
    assert code == 1 and message in err and what in err, err
    assert err.strip().count("\n") == 0 and "Traceback" not in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["FILE", "LINK", "MINE"]
    assert not any((tmp_path / "MINE").iterdir())
    assert (tmp_path / "FILE").read_text() == "mine"


def test_an_earlier_render_is_replaced_and_an_import_only_with_force(cli, tmp_path):
    png = tmp_path / "scene.png"
    png.write_bytes(b"old")
    code, _, err = cli("scene", "cover", "--png", png)
    assert code == 0, err
    assert png.read_bytes().startswith(b"\x89PNG")
    yaml = tmp_path / "set.yaml"
    yaml.write_text("# edited by hand\n")
    args = ("import", "pddl", DEV / "cupboard_domain.pddl", DEV / "cupboard_problem.pddl", "--out", yaml)
    assert cli(*args)[0] == 1 and yaml.read_text() == "# edited by hand\n"
    code, _, err = cli(*args, "--force")
    assert code == 0, err
    assert "objects:" in yaml.read_text()


def test_each_command_writes_into_its_own_folder_again_without_force(cli, tmp_path, system):
    outputs = {"export": "domain.pddl", "plan": "summary.json", "bench": "report.json", "run": "run.json"}
    for name, args in _commands(system).items():
        if name in ("import", "scene"):
            continue
        where = tmp_path / name
        for _ in range(2):  # the second time the folder holds what the first wrote
            code, _, err = cli(*_fill(args, where))
            # bench and run give their own verdicts (3: ran, fell short); the files are what matters
            assert code == 0 or (code == 3 and name in ("bench", "run")), (name, err)
            assert (where / outputs[name]).is_file(), name
        assert not (where / ".staging").exists()


def test_a_users_files_among_cabtos_stay_and_a_folder_in_a_files_place_is_refused(cli, tmp_path):
    out = tmp_path / "out"
    assert cli("export", "pddl", "cover", "--out", out)[0] == 0
    (out / "problems" / "mine.pddl").write_text("(define (problem mine))")
    (out / "notes.txt").write_text("keep me")
    code, _, err = cli("export", "pddl", "cover", "--out", out, "--force")
    assert code == 0, err
    assert (out / "problems" / "mine.pddl").read_text() == "(define (problem mine))"
    assert (out / "notes.txt").read_text() == "keep me"
    # a plan of one goal keeps the trees and the summary entries of the others
    plan = tmp_path / "plan"
    assert cli("plan", "cover", "--out", plan, "--export", "ascii")[0] == 0
    goals = set(json.loads((plan / "summary.json").read_text())["goals"])
    assert len(goals) > 1
    one = sorted(goals)[0]
    assert cli("plan", "cover", "--out", plan, "--export", "ascii", "--goal", one)[0] == 0
    assert set(json.loads((plan / "summary.json").read_text())["goals"]) == goals
    assert {p.stem for p in (plan / "bt").iterdir()} == goals
    # a folder of the user's where cabto writes a file: refused whole, nothing moved or deleted
    odd = tmp_path / "odd"
    (odd / "domain.pddl").mkdir(parents=True)
    (odd / "domain.pddl" / "precious.txt").write_text("precious")
    code, _, err = cli("export", "pddl", "cover", "--out", odd)
    assert code == 1 and "domain.pddl is a folder where cabto writes a file" in err, err
    assert (odd / "domain.pddl" / "precious.txt").read_text() == "precious"
    assert sorted(p.name for p in odd.iterdir()) == ["domain.pddl"]


def test_dev_shm_is_a_folder_not_a_kernel_file_system(cli):
    shm = Path("/dev/shm")
    if not shm.is_dir() or not os.access(shm, os.W_OK):
        pytest.skip("no writable /dev/shm on this machine")
    out = shm / f"cabto-test-{os.getpid()}"
    try:
        code, _, err = cli("export", "pddl", "cover", "--out", out)
        assert code == 0 and (out / "domain.pddl").is_file(), err
    finally:
        shutil.rmtree(out, ignore_errors=True)


def _files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.mark.parametrize("command", ["export", "plan"])
def test_a_full_disk_leaves_the_earlier_result_whole_and_no_new_one(cli, tmp_path, monkeypatch, command):
    from cabto.io import files as mod  # the one writer every command writes through

    args = _commands(None)[command]
    earlier = tmp_path / "earlier"
    assert cli(*_fill(args, earlier))[0] == 0
    before = _files(earlier)
    name = "write_atomic"
    real, calls = getattr(mod, name), []

    def full(path, text):
        calls.append(path)
        if len(calls) == 2:
            raise OSError(errno.ENOSPC, "No space left on device", str(path))
        return real(path, text)

    monkeypatch.setattr(mod, name, full)
    for where in (earlier, tmp_path / "fresh"):
        calls.clear()
        code, out, err = cli(*_fill(args, where))
        assert code == 1 and "No space left on device (the disk is full" in err, err
        assert [ln for ln in err.splitlines() if ln.startswith("error:")] == [err.strip().splitlines()[-1]], err
        assert "Traceback" not in err
    assert _files(earlier) == before and not (earlier / ".staging").exists()
    assert not (tmp_path / "fresh").exists() or not _files(tmp_path / "fresh")


def _tmpfs_available() -> str | None:
    """Why a test cannot mount a tmpfs here, or None: a private mount namespace (as root, or as a
    user where unprivileged user namespaces are allowed)."""
    if not shutil.which("unshare") or sys.platform != "linux":
        return "needs Linux's unshare(1)"
    probe = subprocess.run(["unshare", "-rm", "sh", "-c", "d=$(mktemp -d) && mount -t tmpfs -o size=16k tmpfs $d"],
                           capture_output=True, text=True)
    return None if probe.returncode == 0 else f"this machine lets no test mount a tmpfs ({probe.stderr.strip()})"


@pytest.mark.skipif(_tmpfs_available() is not None, reason=str(_tmpfs_available()))
@pytest.mark.parametrize("command, size_k", [("ground", 8), ("ground", 24), ("export", 8), ("export", 12)])
def test_a_real_full_disk_is_one_line_and_leaves_nothing_that_looks_like_a_result(tmp_path, command, size_k):
    """A tmpfs of a few kilobytes in a private mount namespace: cabto runs on it until the disk is
    full (at the journal or at the export, depending on the size); what is left is listed from
    inside, since the mount goes with the namespace."""
    mount = tmp_path / "disk"
    mount.mkdir()
    args = {"ground": ["ground", "cover", *SYMBOLIC, "--out", f"{mount}/out", "-q"],
            "export": ["export", "pddl", "cover", "--out", f"{mount}/out"]}[command]
    script = (f"mount -t tmpfs -o size={size_k}k tmpfs {mount} && "
              f"{sys.executable} -m cabto {' '.join(args)}; echo \"exit=$?\"; "
              f"find {mount}/out -type f 2>/dev/null | sort")
    env = dict(os.environ, LITELLM_LOCAL_MODEL_COST_MAP="True")
    p = subprocess.run(["unshare", "-rm", "sh", "-c", script], capture_output=True, text=True, env=env, timeout=300)
    lines = p.stdout.splitlines()
    code = next(int(ln.split("=")[1]) for ln in lines if ln.startswith("exit="))
    left = [Path(ln).relative_to(f"{mount}/out").as_posix() for ln in lines if ln.startswith(str(mount))]
    assert code == 1, p.stdout + p.stderr
    errors = [ln for ln in p.stderr.splitlines() if not ln.startswith("pybullet build time")]
    assert len(errors) == 1 and "No space left on device (the disk is full" in errors[0], p.stderr
    assert errors[0].startswith(f"error: {mount}/out/"), errors  # it names the file
    assert not any(n in left for n in ("report.json", "report.md", "domain.pddl")), left
    assert not any(n.startswith((".staging", "problems")) for n in left), left
