"""Reading input files safely and writing output files atomically."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from cabto.errors import InputError

#: Inputs larger than this are refused rather than parsed (task sets and PDDL
#: files are kilobytes; a gigabyte file is a mistake, not a planning problem).
MAX_INPUT_BYTES = 32 * 1024 * 1024


def read_text(path: str | os.PathLike[str], what: str = "file") -> str:
    """Read a UTF-8 text file, with one clear error for each way it can fail."""
    p = Path(path)
    if not p.exists():
        raise InputError(f"{what} not found", file=str(p))
    if p.is_dir():
        raise InputError(f"expected a {what}, got a directory", file=str(p))
    try:
        size = p.stat().st_size
        if size > MAX_INPUT_BYTES:
            raise InputError(f"{what} is {size} bytes; the limit is {MAX_INPUT_BYTES}", file=str(p))
        data = p.read_bytes()
    except OSError as e:
        raise InputError(f"cannot read {what}: {e.strerror or e}", file=str(p)) from None
    if b"\x00" in data:
        raise InputError(f"{what} is binary, not text", file=str(p))
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        line = data[: e.start].count(b"\n") + 1
        raise InputError(f"{what} is not UTF-8 text (byte {e.start})", file=str(p), line=line) from None
    if not text.strip():
        raise InputError(f"{what} is empty", file=str(p))
    return text


def _new_file_mode(path: Path) -> int:
    """The mode ``path`` would get from ``open(path, "w")``: the existing file's, or what the
    process's umask leaves of 0666 (``mkstemp`` always makes 0600, which a rename would keep)."""
    try:
        return path.stat().st_mode & 0o7777
    except FileNotFoundError:
        mask = os.umask(0)  # the only way to read the umask; set straight back
        os.umask(mask)
        return 0o666 & ~mask


def write_atomic(path: str | os.PathLike[str], text: str | bytes) -> Path:
    """Write ``text`` to ``path`` through a temporary file and a rename.

    A reader never sees a half-written file, and a failure leaves the previous
    content in place. The file gets the mode a plain write would give it.
    """
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    data = text.encode("utf-8") if isinstance(text, str) else text
    mode = _new_file_mode(p)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent)
    try:
        os.fchmod(fd, mode)
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, p)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    return p
