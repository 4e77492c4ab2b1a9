"""Status through logging: a library user captures or silences it; the CLI shows it on stderr unless -q."""

import logging

from cabto.grounding.pipeline import ground_taskset
from cabto.io.taskset import resolve_taskset_path

COVER = str(resolve_taskset_path("cover"))
SYMBOLIC = dict(simulator="symbolic", policy_types=["domain-action"])


def test_a_library_run_logs_its_phases_on_cabto_loggers_and_prints_nothing(tmp_path, caplog, capfd):
    with caplog.at_level(logging.INFO, logger="cabto"):
        ground_taskset(COVER, tmp_path, **SYMBOLIC)
    records = [r for r in caplog.records if r.name.startswith("cabto.")]
    phases = {r.phase for r in records}
    assert {"proposal", "sampling"} <= phases, phases
    assert all(r.levelno == logging.INFO and r.getMessage() for r in records)
    out, err = capfd.readouterr()
    assert "[proposal]" not in out + err  # no handler of cabto's own: nothing printed


def test_a_silenced_logger_costs_nothing_and_says_nothing(tmp_path, caplog):
    logging.getLogger("cabto").setLevel(logging.WARNING)
    try:
        with caplog.at_level(logging.INFO):  # the root listens, cabto does not speak
            ground_taskset(COVER, tmp_path, **SYMBOLIC)
    finally:
        logging.getLogger("cabto").setLevel(logging.NOTSET)
    assert not [r for r in caplog.records if r.name.startswith("cabto.")]


def test_the_cli_shows_phases_on_stderr_and_quiet_hides_them(cli, tmp_path):
    args = ("ground", "cover", "--sim", "symbolic", "--policy", "domain-action")
    code, out, err = cli(*args, "--out", tmp_path / "a")
    assert code == 0, err
    assert "[proposal] " in err and "[sampling] " in err and "[proposal]" not in out
    code, out, err = cli(*args, "--out", tmp_path / "b", "-q")
    assert code == 0, err
    assert "[proposal]" not in err and "[sampling]" not in err
    assert err.count("cover: ASR") == 1  # the result line is not status: it stays
    assert not logging.getLogger("cabto").handlers  # the command's handler went with it
