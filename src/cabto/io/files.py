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


#: Where no run directory may go: kernel file systems and devices.
_SPECIAL = ("/proc", "/sys", "/dev")
#: What cabto writes into a run directory (a folder holding anything else is not its own).
RUN_FILES = ("journal.jsonl", "journal.jsonl.lock", "report.json", "report.md", "system.json", "domain.pddl",
             "problems", "bt", ".staging")


def check_output_dir(path: str | os.PathLike[str], *, what: str = "--out", force: bool = False) -> Path:
    """The run directory ``path``, made if needed, after checking that it can hold a run: not
    empty as a path, not a file or under one, not on a kernel file system, writable, and (unless
    ``force``) holding nothing but what cabto writes. Raises :class:`InputError` saying which."""
    text = os.fspath(path)
    if not text.strip():
        raise InputError("an empty path; name the folder the run is written to", field=what)
    p = Path(text).expanduser()
    absolute = Path(os.path.abspath(p))
    if any(absolute == Path(s) or Path(s) in absolute.parents for s in _SPECIAL):
        raise InputError(f"{absolute} is on a kernel file system ({absolute.parts[1]}); choose a folder on disk",
                         field=what)
    if p.exists() and not p.is_dir():
        raise InputError(f"{p} is a file, not a folder; choose a folder (new or cabto's own)", field=what)
    for parent in absolute.parents:
        if parent.exists():
            if not parent.is_dir():
                raise InputError(f"{p} lies under {parent}, which is a file", field=what)
            break
    try:
        p.mkdir(parents=True, exist_ok=True)
        probe = tempfile.NamedTemporaryFile(dir=p, prefix=".cabto-probe-", delete=True)
        probe.close()
    except OSError as e:
        raise InputError(f"cannot write to {p}: {e.strerror or e}{_hint(e)}", field=what) from None
    foreign = sorted(x.name for x in p.iterdir() if x.name not in RUN_FILES and not x.name.startswith(".cabto-"))
    if foreign and not force:
        shown = ", ".join(foreign[:4]) + (f" and {len(foreign) - 4} more" if len(foreign) > 4 else "")
        raise InputError(f"{p} holds files cabto did not write ({shown}); choose a new or empty folder, or "
                         "pass --force to write beside them", field=what)
    return p


def _hint(e: OSError) -> str:
    import errno

    return {errno.ENOSPC: " (the disk is full: free some space or choose another folder)",
            errno.EDQUOT: " (the disk quota is used up)",
            errno.EFBIG: " (a file-size limit stopped the write: see ulimit -f)",
            errno.EROFS: " (a read-only file system: choose another folder)",
            errno.EACCES: " (permission denied: choose a folder you may write to)",
            errno.EPERM: " (not permitted: choose a folder you may write to)",
            errno.ENAMETOOLONG: " (a name is too long for the file system)"}.get(e.errno, "")


def os_error_line(e: OSError) -> str:
    """One line for an OSError met while reading or writing: the path, the cause, what to do."""
    where = f"{e.filename}: " if e.filename else ""
    return f"{where}{e.strerror or e}{_hint(e)}"


def publish(stage: Path, out: Path, last: tuple[str, ...] = ("report.md", "report.json")) -> dict[Path, Path]:
    """Move everything under ``stage`` into ``out`` (replacing what is there), the names in ``last``
    last, then remove ``stage``: a result appears only once every file of it was written, and its
    report is the last to appear. Returns each staged path's new path."""
    import shutil

    moved: dict[Path, Path] = {}
    entries = sorted(stage.iterdir(), key=lambda x: (x.name in last, last.index(x.name) if x.name in last else 0))
    for src in entries:
        dst = out / src.name
        if dst.is_dir() and not dst.is_symlink():
            shutil.rmtree(dst)
        os.replace(src, dst)
        if dst.is_dir():
            moved.update({src / f.relative_to(dst): f for f in dst.rglob("*")})
        else:
            moved[src] = dst
    stage.rmdir()
    return moved
