"""Every file of the bad-input corpus: exit code 1, one line, no traceback."""

import pytest

from conftest import DATA

BAD = sorted((DATA / "bad").iterdir())
GOOD_DOMAIN = DATA / "good" / "domain.pddl"


def test_corpus_is_large_enough():
    assert len([p for p in BAD if p.suffix == ".yaml"]) >= 15
    assert len([p for p in BAD if p.suffix == ".pddl"]) >= 15


@pytest.mark.parametrize("path", BAD, ids=lambda p: p.name)
def test_bad_file_gives_one_clear_line(cli, path):
    args = [GOOD_DOMAIN, path] if path.name.startswith("problem_") else [path]
    code, out, err = cli("validate", *args)
    assert code == 1
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    assert lines[0].startswith(f"error: {path}"), lines[0]
    assert "Traceback" not in err and "Error(" not in lines[0]
