import os
from pathlib import Path

# litellm must never try to download its cost map (it can abort the process offline).
os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")

import pytest

REPO = Path(__file__).resolve().parent.parent
IPC = REPO.parent / "shared" / "ipc"
DATA = Path(__file__).resolve().parent / "data"


def pytest_addoption(parser):
    parser.addoption("--runslow", action="store_true", default=False, help="run tests marked slow")


def pytest_collection_modifyitems(config, items):
    if config.getoption("--runslow") or os.environ.get("CABTO_RUNSLOW") == "1":
        return
    skip = pytest.mark.skip(reason="slow: run with --runslow")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)


@pytest.fixture
def cli(capfd):
    """Run the real CLI entry point in-process; return (exit code, stdout, stderr)."""
    from cabto.cli import main

    def run(*args: str):
        capfd.readouterr()
        try:
            main(list(map(str, args)))
            code = 0
        except SystemExit as e:
            code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        out, err = capfd.readouterr()
        return code, out, err

    return run


def ipc_instances():
    """(domain, [problems]) for each IPC folder in shared/ipc."""
    out = []
    for d in sorted(IPC.iterdir()) if IPC.is_dir() else []:
        probs = sorted(p for p in d.glob("*.pddl") if p.name != "domain.pddl")
        out.append((d / "domain.pddl", probs))
    return out
