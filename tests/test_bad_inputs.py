"""The bad-input corpus: every file gives exactly the message ``data/bad/expected.yaml`` names for it.

Task sets and PDDL through ``cabto validate``, system files through ``cabto run``, journals through
``--resume`` (the journal reader), LM replies through the litellm backend's reply parsers (what goes
back to the model as ``invalid_reply``). A CLI error is one line, exit code 1, no traceback.
"""

import shutil
import time
from pathlib import Path

import pytest
import yaml

from conftest import DATA

BAD = DATA / "bad"
GOOD_DOMAIN = DATA / "good" / "domain.pddl"
EXPECTED: dict[str, str] = yaml.safe_load((BAD / "expected.yaml").read_text())
FILES = sorted(p for p in BAD.glob("*/*") if p.is_file())


def _id(p: Path) -> str:
    return f"{p.parent.name}/{p.name}"


def test_the_corpus_is_large_and_every_file_has_its_expected_message():
    assert len(FILES) >= 100
    for kind in ("taskset", "pddl", "system", "journal", "lm"):
        assert len([p for p in FILES if p.parent.name == kind]) >= 10, kind
    assert sorted(map(_id, FILES)) == sorted(EXPECTED), "expected.yaml and the files differ"


def _cli_line(cli, *args) -> str:
    code, out, err = cli(*args)
    assert code == 1, (code, err)
    lines = [ln for ln in err.splitlines() if ln.strip() and not ln.startswith("pybullet build")]
    assert len(lines) == 1, err
    assert "Traceback" not in err
    assert lines[0].startswith("error: ")
    return lines[0].removeprefix("error: ")


def _journal_message(path: Path, tmp_path: Path) -> str:
    from cabto.errors import CabtoError
    from cabto.grounding.journal import Journal

    target = tmp_path / "journal.jsonl"
    shutil.copy(path, target)
    with pytest.raises(CabtoError) as e:
        Journal(target, {"test": 1}, resume=True)
    assert not (tmp_path / "journal.jsonl.lock").exists()  # a refused journal leaves no lock behind
    assert target.read_bytes() == path.read_bytes()  # and is not touched
    return e.value.format().replace(str(target), str(path))  # as if read where it lies


@pytest.fixture(scope="module")
def lm_parsers():
    from cabto.io.taskset import builtin_taskset_dir, load_taskset
    from cabto.lm.replies import ReplyError, parse_params, parse_program, parse_proposal, parse_refinement
    from cabto.plugins import PluginRegistry

    ts = load_taskset(builtin_taskset_dir() / "cover.yaml")
    reg = PluginRegistry(entry_points=False)
    skills = {s.name: s for s in reg.create("policy", "scripted").skills(ts)}
    programs = {s.name: s for s in reg.create("policy", "keypoint").skills(ts)}
    jobs = {"proposal": lambda t: parse_proposal(t, ts, skills),
            "refinement": lambda t: parse_refinement(t, ts, skills["pick"]),
            "params": lambda t: parse_params(t, skills["pick"]),
            "program": lambda t: parse_program(t, programs["pick"])}

    def message(path: Path) -> str:
        with pytest.raises(ReplyError) as e:
            jobs[path.name.split("_")[0]](path.read_text())
        return "; ".join(e.value.errors)

    return message


@pytest.mark.parametrize("path", FILES, ids=_id)
def test_bad_file_gives_its_exact_message(cli, path, tmp_path, lm_parsers):
    kind = path.parent.name
    if kind == "taskset" or kind == "pddl":
        args = [GOOD_DOMAIN, path] if path.name.startswith("problem_") else [path]
        got = _cli_line(cli, "validate", *args)
    elif kind == "system":
        got = _cli_line(cli, "run", "cover", "--system", path, "--out", tmp_path / "run", "--no-frames")
        assert not (tmp_path / "run").exists()  # nothing was written
    elif kind == "journal":
        got = _journal_message(path, tmp_path)
    else:
        got = lm_parsers(path)
    assert got == EXPECTED[_id(path)].replace("{file}", str(path))


def test_a_yaml_alias_bomb_is_refused_before_it_is_expanded():
    # Refused by counting, not by walking what the aliases expand to (a billion nodes: hours). Not a
    # speed measurement: the bound is ten times what a loaded machine needs (a 1 s bound failed
    # under pytest-xdist at 1.1 s), and a walk of the expansion would exceed it a thousandfold;
    # nor is anything of that size built (the memory peak).
    import tracemalloc

    from cabto.errors import InputError
    from cabto.io.taskset import load_taskset

    t0 = time.perf_counter()
    tracemalloc.start()
    try:
        with pytest.raises(InputError, match="expands to more than"):
            load_taskset(BAD / "taskset" / "alias_bomb.yaml")
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert time.perf_counter() - t0 < 10.0
    assert peak < 20 * 2**20, peak
