"""The ``cabto`` command line.

Exit codes: 0 success, 1 invalid input (one clear line on stderr, no traceback
unless ``--debug`` or ``CABTO_DEBUG=1``), 2 usage error, 3 the job ran but fell
short (``ground``: a goal unsolved, a check that could not run, an action left
unverified, ...; ``run``: a goal not reached; the reasons are on stderr and in the
report), 128 + the signal's number when stopped by one: 130 interrupted (Ctrl-C, SIGINT), 143
terminated (SIGTERM: ``timeout``, systemd, ``docker stop``), 129 hung up (SIGHUP). Each says so in
one line, closes the journal and stops the workers; ``ground --resume`` continues the run. A signal
the parent ignores (SIGHUP under ``nohup``) stays ignored.
Status and progress go to stderr; results go to stdout or files.

Heavy libraries (unified-planning, Fast Downward, PyBullet, litellm) are
imported inside the commands that need them, so ``cabto --help`` is fast.
"""

from __future__ import annotations

import os
import sys
import traceback

from cabto.errors import Stopped

#: The exit code of a job that ran to its end without doing all it was asked (see the module's doc).
FELL_SHORT = 3


#: The last SIGTERM or SIGHUP received: a library that turns the exception into a plain
#: KeyboardInterrupt (Ray's ``wait`` does) must not change the exit code or the words.
_received: int | None = None


def _stop_on(signum: int, frame) -> None:
    global _received
    _received = signum
    raise Stopped(signum)


def stop_code(e: BaseException) -> tuple[int, str]:
    """The exit code (128 + the signal) and the word for how a run was stopped."""
    import signal

    signum = getattr(e, "signum", None) or _received or signal.SIGINT
    word = {signal.SIGTERM: "terminated (SIGTERM)", signal.SIGHUP: "hung up (SIGHUP)"}.get(signum, "interrupted")
    return 128 + int(signum), word


def _debug_requested(argv: list[str]) -> bool:
    return "--debug" in argv or os.environ.get("CABTO_DEBUG", "") not in ("", "0")


def main(argv: list[str] | None = None) -> None:
    from cabto.cli.app import app
    from cabto.errors import CabtoError

    import signal
    import threading

    global _received
    _received = None  # (a process may run several commands: the in-process test runner does)
    argv = list(sys.argv[1:] if argv is None else argv)
    debug = _debug_requested(argv)
    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGTERM, signal.SIGHUP):
            if signal.getsignal(sig) in (signal.SIG_DFL, None):
                signal.signal(sig, _stop_on)
    try:
        # Standalone mode: typer/click report usage errors (exit 2) themselves;
        # cabto's own errors propagate out of it and are reported here.
        app(args=argv, prog_name="cabto")
    except CabtoError as e:
        if debug:
            traceback.print_exc()
        print(f"error: {e.format()}", file=sys.stderr)
        sys.exit(1)
    except KeyboardInterrupt as e:
        code, word = stop_code(e)
        print(word, file=sys.stderr)
        sys.exit(code)
    except RecursionError:
        if debug:
            traceback.print_exc()
        print("error: input is nested too deeply to process", file=sys.stderr)
        sys.exit(1)
    except OSError as e:  # a full disk, a file-size limit, a read-only folder: one line, not a traceback
        from cabto.io.files import os_error_line

        if debug:
            traceback.print_exc()
        print(f"error: {os_error_line(e)}", file=sys.stderr)
        sys.exit(1)
