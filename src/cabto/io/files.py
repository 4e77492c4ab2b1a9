"""Reading input files safely and writing output files atomically."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterable, Iterator, Mapping
from contextlib import contextmanager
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
    except BaseException as e:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        if isinstance(e, OSError) and not e.filename:  # a write's error names no file: say which
            e.filename = str(p)
        raise
    return p


#: Where no output may go: kernel file systems and devices (``/dev/shm``, a tmpfs, is a folder).
_SPECIAL = ("/proc", "/sys", "/dev")
_SPECIAL_EXCEPT = ("/dev/shm",)
#: The longest name of one file or folder that Linux, macOS and Windows file systems allow, in bytes.
NAME_MAX = 255
#: Where outputs are written before they are moved into their folder (see :func:`staged`).
STAGING = ".staging"
#: What cabto writes into a run directory (a folder holding anything else is not its own): the
#: grounding's files, and ``run/`` where ``cabto run`` puts its runs by default.
RUN_FILES = ("journal.jsonl", "journal.jsonl.lock", "report.json", "report.md", "system.json", "domain.pddl",
             "problems", "bt", "run", STAGING)


def _check_location(text: str, what: str, noun: str) -> tuple[Path, Path]:
    """``text`` as a path and as an absolute one, refused where nothing of cabto's can go: an
    empty path, a kernel file system, a place under a file."""
    if not text.strip():
        raise InputError(f"an empty path; name the {noun} to write", field=what)
    p = Path(text).expanduser()
    long = next((part for part in p.parts if len(part.encode()) > NAME_MAX), None)
    if long is not None:  # (asked before anything else: the file system's own answer is an OSError)
        raise InputError(f"a name in the path is {len(long.encode())} bytes ({long[:20]}...); file systems allow "
                         f"{NAME_MAX}", field=what)
    absolute = Path(os.path.abspath(p))

    def under(roots: Iterable[str]) -> bool:
        return any(absolute == Path(s) or Path(s) in absolute.parents for s in roots)

    if under(_SPECIAL) and not (under(_SPECIAL_EXCEPT) and absolute != Path(_SPECIAL_EXCEPT[0])):
        raise InputError(f"{absolute} is on a kernel file system ({absolute.parts[1]}); choose a {noun} on disk",
                         field=what)
    if p.is_symlink() and not p.exists():
        raise InputError(f"{p} is a link to {os.readlink(p)}, which does not exist; link it to a {noun} or "
                         "remove the link", field=what)
    for parent in absolute.parents:
        if parent.exists():
            if not parent.is_dir():
                raise InputError(f"{p} lies under {parent}, which is a file", field=what)
            break
    return p, absolute


def _probe_writable(folder: Path, what: str) -> None:
    """Refuse a ``folder`` that cannot be written, or (not there yet) made. Nothing is left behind:
    a folder that is not there is not made here (a run refused for its input makes none), only
    tried beside its nearest existing parent."""
    try:
        if folder.is_dir():
            probe = tempfile.NamedTemporaryFile(dir=folder, prefix=".cabto-probe-", delete=True)
            probe.close()
            return
        base = next(a for a in Path(os.path.abspath(folder)).parents if a.exists())
        os.rmdir(tempfile.mkdtemp(dir=base, prefix=".cabto-probe-"))
    except OSError as e:
        raise InputError(f"cannot write to {folder}: {e.strerror or e}{_hint(e)}", field=what) from None


def check_output_dir(path: str | os.PathLike[str], *, what: str = "--out", force: bool = False,
                     own: tuple[str, ...] = RUN_FILES) -> Path:
    """The output folder ``path`` (not made here), after checking that it can hold the output: not
    empty as a path, not a file or under one, not on a kernel file system, writable, and (unless
    ``force``) holding nothing but the names in ``own`` (what the command writes; by default a
    grounding's run directory). Raises :class:`InputError` saying which."""
    p, _ = _check_location(os.fspath(path), what, "folder")
    if p.exists() and not p.is_dir():
        raise InputError(f"{p} is a file, not a folder; choose a folder (new or cabto's own)", field=what)
    _probe_writable(p, what)
    mine = set(own) | {STAGING}
    foreign = sorted(x.name for x in p.iterdir() if x.name not in mine and not x.name.startswith(".cabto-")) \
        if p.is_dir() else []
    if foreign and not force:
        shown = ", ".join(foreign[:4]) + (f" and {len(foreign) - 4} more" if len(foreign) > 4 else "")
        raise InputError(f"{p} holds files cabto did not write ({shown}); choose a new or empty folder, or "
                         "pass --force to write beside them", field=what)
    return p


def check_output_file(path: str | os.PathLike[str], *, what: str = "--out", force: bool = False) -> Path:
    """The output file ``path``, after checking that it can be written: not empty as a path, not a
    folder, not on a kernel file system or under a file, in a folder that can be written (or made),
    and (unless ``force``) not a file that is there already. Raises :class:`InputError`."""
    p, _ = _check_location(os.fspath(path), what, "file")
    if p.is_dir():
        raise InputError(f"{p} is a folder; name the file to write", field=what)
    if p.exists() and not force:
        raise InputError(f"{p} exists; choose another name, or pass --force to replace it", field=what)
    _probe_writable(p.parent, what)
    return p


@contextmanager
def staged(out: Path, *,
           last: tuple[str, ...] = ("report.md", "report.json")) -> Iterator[tuple[Path, dict[Path, Path]]]:
    """A staging folder under ``out`` to write a result into: when the block ends without an error,
    everything in it is moved into ``out`` (:func:`publish`); when it raises, the staging folder is
    removed and ``out`` is as it was. Yields ``(stage, moved)``: ``moved`` maps each staged path to
    its final one once published."""
    import shutil

    stage = out / STAGING
    shutil.rmtree(stage, ignore_errors=True)
    stage.mkdir(parents=True)
    moved: dict[Path, Path] = {}
    try:
        yield stage, moved
        moved.update(publish(stage, out, last))
    except BaseException:
        shutil.rmtree(stage, ignore_errors=True)
        raise


def _hint(e: OSError) -> str:
    import errno

    hints: Mapping[int | None, str] = {
        errno.ENOSPC: " (the disk is full: free some space or choose another folder)",
        errno.EDQUOT: " (the disk quota is used up)",
        errno.EFBIG: " (a file-size limit stopped the write: see ulimit -f)",
        errno.EROFS: " (a read-only file system: choose another folder)",
        errno.EACCES: " (permission denied: choose a folder you may write to)",
        errno.EPERM: " (not permitted: choose a folder you may write to)",
        errno.ENAMETOOLONG: " (a name is too long for the file system)"}
    return hints.get(e.errno, "")


def os_error_line(e: OSError) -> str:
    """One line for an OSError met while reading or writing: the path, the cause, what to do."""
    where = f"{e.filename}: " if e.filename else ""
    return f"{where}{e.strerror or e}{_hint(e)}"


def publish(stage: Path, out: Path, last: tuple[str, ...] = ("report.md", "report.json")) -> dict[Path, Path]:
    """Move every file under ``stage`` to the same place under ``out``, the files under the names in
    ``last`` last, then remove ``stage``: a result appears only once every file of it was written,
    and its report is the last to appear. Files replace their namesakes; nothing else in ``out`` is
    touched (a user's file beside cabto's, in ``problems/`` say, stays). A staged file whose place is
    a folder, or lies under a file, is refused before anything moves. Returns each file's new path."""
    import shutil

    def rank(f: Path) -> tuple[bool, int, str]:
        top = f.relative_to(stage).parts[0]
        return (top in last, last.index(top) if top in last else 0, f.as_posix())

    files = sorted((f for f in stage.rglob("*") if not f.is_dir()), key=rank)
    for f in files:
        target = out / f.relative_to(stage)
        if target.is_dir() and not target.is_symlink():
            raise InputError(f"{target} is a folder where cabto writes a file; move it away", field="--out")
        blocker = next((a for a in target.parents if a != out and out in a.parents and a.exists()
                        and not a.is_dir()), None)
        if blocker is not None:
            raise InputError(f"{blocker} is a file where cabto writes a folder; move it away", field="--out")
    moved: dict[Path, Path] = {}
    for f in files:
        target = out / f.relative_to(stage)
        target.parent.mkdir(parents=True, exist_ok=True)
        os.replace(f, target)
        moved[f] = target
    shutil.rmtree(stage)
    return moved
