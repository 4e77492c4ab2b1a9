"""Static checks run with the tests: ruff (pyflakes, pycodestyle, bugbear, pyupgrade; configured
in pyproject.toml) passes on the package, the tests and the benchmarks, and mypy (configured in
pyproject.toml: strict on core, io, bt, planning and plugins) passes on the package."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_ruff_finds_nothing():
    # ruff is in the test extra: a missing ruff is a failure here, not a skip
    p = subprocess.run([sys.executable, "-m", "ruff", "check", "--no-cache", "src", "tests", "benchmarks"],
                       cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr


def test_mypy_finds_nothing():
    # mypy and types-PyYAML are in the test extra: a missing mypy is a failure here, not a skip
    p = subprocess.run([sys.executable, "-m", "mypy", "src/cabto"],
                       cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
