"""The ``cabto`` command line.

Exit codes: 0 success, 1 invalid input (one clear line on stderr, no traceback
unless ``--debug`` or ``CABTO_DEBUG=1``), 2 usage error, 3 the job ran but fell
short (``ground``: a goal unsolved, a check that could not run, an action left
unverified, ...; ``run``: a goal not reached; the reasons are on stderr and in the
report), 130 interrupted.
Status and progress go to stderr; results go to stdout or files.

Heavy libraries (unified-planning, Fast Downward, PyBullet, litellm) are
imported inside the commands that need them, so ``cabto --help`` is fast.
"""

from __future__ import annotations

import os
import sys
import traceback

#: The exit code of a job that ran to its end without doing all it was asked (see the module's doc).
FELL_SHORT = 3


def _debug_requested(argv: list[str]) -> bool:
    return "--debug" in argv or os.environ.get("CABTO_DEBUG", "") not in ("", "0")


def main(argv: list[str] | None = None) -> None:
    from cabto.cli.app import app
    from cabto.errors import CabtoError

    argv = list(sys.argv[1:] if argv is None else argv)
    debug = _debug_requested(argv)
    try:
        # Standalone mode: typer/click report usage errors (exit 2) themselves;
        # cabto's own errors propagate out of it and are reported here.
        app(args=argv, prog_name="cabto")
    except CabtoError as e:
        if debug:
            traceback.print_exc()
        print(f"error: {e.format()}", file=sys.stderr)
        sys.exit(1)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        sys.exit(130)
    except RecursionError:
        if debug:
            traceback.print_exc()
        print("error: input is nested too deeply to process", file=sys.stderr)
        sys.exit(1)
