import os
from pathlib import Path

# litellm must never try to download its cost map (it can abort the process offline).
os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")

import pytest

REPO = Path(__file__).resolve().parent.parent
DATA = Path(__file__).resolve().parent / "data"
#: IPC domains and problems vendored for the tests (see data/ipc/README.md).
IPC = DATA / "ipc"


def pytest_addoption(parser):
    parser.addoption("--runslow", action="store_true", default=False, help="run tests marked slow")


def pytest_collection_modifyitems(config, items):
    if config.getoption("--runslow") or os.environ.get("CABTO_RUNSLOW") == "1":
        # The modules with long tests first: with pytest-xdist (README's test command) the short
        # ones then fill the gaps, instead of one long test running alone at the end. Whole modules
        # move, so that a module-scoped fixture is built once (a stable sort: every worker collects
        # the same order, as xdist requires).
        slow_modules = {item.module.__name__ for item in items if "slow" in item.keywords}
        items.sort(key=lambda item: item.module.__name__ not in slow_modules)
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
    """(domain, [problems]) for each IPC folder in tests/data/ipc.

    Raises when the folder holds none, so that a parametrised test over them cannot pass with
    zero cases (pytest would only skip it)."""
    out = []
    for d in sorted(IPC.iterdir()) if IPC.is_dir() else []:
        if not d.is_dir():
            continue
        probs = sorted(p for p in d.glob("*.pddl") if p.name != "domain.pddl")
        if not (d / "domain.pddl").is_file() or not probs:
            raise RuntimeError(f"IPC folder {d} has no domain.pddl or no problems")
        out.append((d / "domain.pddl", probs))
    if not out:
        raise RuntimeError(f"no IPC instances under {IPC}: the vendored test data is missing")
    return out
