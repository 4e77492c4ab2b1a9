"""Static checks run with the tests: ruff (pyflakes, pycodestyle, bugbear, pyupgrade; configured
in pyproject.toml) passes on the package, the tests and the benchmarks."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_ruff_finds_nothing():
    # ruff is in the test extra: a missing ruff is a failure here, not a skip
    p = subprocess.run([sys.executable, "-m", "ruff", "check", "--no-cache", "src", "tests", "benchmarks"],
                       cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
