"""Errors that cabto reports to users.

`CabtoError` is the base of every error that the CLI turns into a one-line
message and exit code 1 (invalid input), with no traceback unless `--debug`.
Anything else escaping the CLI is a bug and is shown with its traceback.
"""

from __future__ import annotations


class CabtoError(Exception):
    """A user-facing error: bad input, an impossible request, a missing file.

    The message is formatted as ``file:line: field: what was expected`` with the
    parts that are known, so that editors and CI logs can jump to the spot.
    """

    def __init__(
        self,
        message: str,
        *,
        file: str | None = None,
        line: int | None = None,
        field: str | None = None,
    ) -> None:
        self.message = message
        self.file = file
        self.line = line
        self.field = field
        super().__init__(self.format())

    def format(self) -> str:
        where = ""
        if self.file:
            where = str(self.file)
            if self.line is not None:
                where += f":{self.line}"
            where += ": "
        if self.field:
            where += f"{self.field}: "
        # One line, always: collapse whatever a parser gave us.
        return " ".join((where + self.message).split())

    def located(self, *, file: str | None = None, line: int | None = None) -> CabtoError:
        """Return a copy of this error with a file (and line) filled in where missing."""
        return type(self)(
            self.message,
            file=self.file or file,
            line=self.line if self.line is not None else line,
            field=self.field,
        )


class ModelError(CabtoError):
    """An ill-formed object of the formal model (schema, atom, task)."""


class InputError(CabtoError):
    """A file that cannot be read or does not follow its format."""


class UnsupportedError(InputError):
    """Valid input that uses a feature cabto does not support (e.g. a PDDL requirement)."""


class Stopped(KeyboardInterrupt):
    """SIGTERM or SIGHUP, raised where the main thread is, so that it unwinds like Ctrl-C does
    (journal closed, workers stopped); ``signum`` is the signal. (The CLI installs the handlers;
    the Ray executor raises it for a signal that arrived while Ray was starting.)"""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum
