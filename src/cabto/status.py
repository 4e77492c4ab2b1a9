"""Status and progress through the standard :mod:`logging` module.

Library code reports what it is doing on loggers under ``cabto`` (``cabto.grounding``,
``cabto.evaluation``) at INFO, each record carrying its ``phase`` (``proposal``, ``sampling``,
``exploration``, ``error``, ...). Nothing is printed unless someone listens: a library user
silences, filters or captures them like any other log (``logging.getLogger("cabto")``); the CLI
attaches :func:`status_to_stderr` for the duration of a command (rich's handler on a terminal,
plain ``[phase] message`` lines otherwise; ``-q`` shows warnings only).
"""

from __future__ import annotations

import logging
import sys
from contextlib import contextmanager
from collections.abc import Callable, Iterator

#: A progress callback: ``say(phase, message)``.
Progress = Callable[[str, str], None]
ROOT = "cabto"


def progress_logger(name: str) -> Progress:
    """A progress callback that logs on logger ``name`` (INFO, with the phase in the record)."""
    log = logging.getLogger(name)

    def say(phase: str, msg: str) -> None:
        if log.isEnabledFor(logging.INFO):
            log.info(msg, extra={"phase": phase})
    return say


class _PhaseLines(logging.Handler):
    """``[phase] message`` on stderr, one line each (what a pipe or a log file gets)."""

    def __init__(self, soft_wrap: bool):
        super().__init__()
        from rich.console import Console

        self.console = Console(stderr=True, highlight=False)
        self.soft_wrap = soft_wrap

    def emit(self, record: logging.LogRecord) -> None:
        try:
            phase = getattr(record, "phase", record.levelname.lower())
            self.console.print(f"[{phase}] {record.getMessage()}", markup=False, soft_wrap=self.soft_wrap)
        except Exception:  # a broken stderr must not break the run (logging's own convention)
            self.handleError(record)


def _terminal_handler() -> logging.Handler:
    from rich.logging import RichHandler

    handler = RichHandler(show_time=False, show_path=False, markup=False, rich_tracebacks=False)
    handler.setFormatter(_PhaseFormatter())
    return handler


class _PhaseFormatter(logging.Formatter):
    def format(self, record: logging.LogRecord) -> str:
        return f"[{getattr(record, 'phase', record.levelname.lower())}] {record.getMessage()}"


@contextmanager
def status_to_stderr(quiet: bool = False, soft_wrap: bool = False) -> Iterator[None]:
    """Within the block, cabto's status goes to stderr (only warnings and errors when ``quiet``)."""
    log = logging.getLogger(ROOT)
    handler = _terminal_handler() if sys.stderr.isatty() else _PhaseLines(soft_wrap)
    handler.setLevel(logging.WARNING if quiet else logging.INFO)
    level, propagate = log.level, log.propagate
    log.addHandler(handler)
    log.setLevel(min(handler.level, log.level or logging.WARNING))
    log.propagate = False  # the command's output is this handler's; a root logger's config would print twice
    try:
        yield
    finally:
        log.removeHandler(handler)
        log.setLevel(level)
        log.propagate = propagate
