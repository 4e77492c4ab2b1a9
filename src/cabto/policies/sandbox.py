"""The sandbox for policy programs that a language model writes.

Two walls, so that one mistake does not open both:

1. :func:`screen` parses the program and refuses, with the line and a reason,
   anything outside a small Python subset: no imports, no names or attributes
   that start with an underscore, attributes only from a short list of list /
   dict / str methods, no ``exec``/``eval``/``open``/``getattr``/``type`` and
   friends, no classes, ``try``, ``with``, lambdas, generators, ``global``.
2. :func:`run_program` executes a screened program in a fresh worker process
   (``python -I -S`` running :mod:`cabto.policies.sandbox_worker`, with an
   empty environment so no API key is visible) that caps its own memory, CPU
   time, file writes, open files and child processes before it reads the
   program. The only way out is the API: each call is a JSON line the parent
   validates and executes in the simulator. The parent enforces a wall-clock
   limit on the program's own computing, a budget of simulation steps and of
   API calls, and a size limit on every message, and kills the worker when any
   is exceeded.

No library does this for us: RestrictedPython rewrites code for a trusted
in-process runtime (one wall, the interpreter's), while here the program must
also run where a memory bomb or an infinite loop cannot hurt the simulator.
"""

from __future__ import annotations

import ast
import json
import os
import select
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from collections.abc import Callable, Iterator, Mapping

from cabto.plugins.interfaces import PolicyFailure

WORKER = Path(__file__).with_name("sandbox_worker.py")

#: The builtins a program may use.
BUILTINS = ("abs", "all", "any", "bool", "dict", "enumerate", "float", "int", "len", "list", "max", "min",
            "range", "reversed", "round", "sorted", "str", "sum", "tuple", "zip", "print")
#: Names a program may not even mention (they are not there, but a clear reason beats a NameError).
FORBIDDEN_NAMES = frozenset({
    "exec", "eval", "compile", "open", "getattr", "setattr", "delattr", "hasattr", "type", "globals", "locals",
    "vars", "dir", "input", "breakpoint", "help", "memoryview", "object", "super", "classmethod", "staticmethod",
    "property", "exit", "quit", "id", "hash", "iter", "next", "callable", "format", "repr", "chr", "ord",
    "bytes", "bytearray", "frozenset", "set", "issubclass", "isinstance", "os", "sys", "subprocess", "socket",
    "importlib", "builtins"})
#: Attribute names a program may use: plain data methods only.
ALLOWED_ATTRIBUTES = frozenset({
    "append", "extend", "insert", "pop", "remove", "index", "count", "sort", "reverse", "copy", "keys",
    "values", "items", "get", "update", "setdefault", "split", "join", "strip", "lower", "upper", "startswith",
    "endswith", "replace"})
_ALLOWED_NODES = (
    ast.Module, ast.Expr, ast.Assign, ast.AugAssign, ast.If, ast.For, ast.While, ast.Break, ast.Continue,
    ast.Pass, ast.FunctionDef, ast.Return, ast.Call, ast.Name, ast.Load, ast.Store, ast.Constant, ast.List,
    ast.Tuple, ast.Dict, ast.BinOp, ast.UnaryOp, ast.BoolOp, ast.Compare, ast.IfExp, ast.Subscript, ast.Slice,
    ast.Attribute, ast.ListComp, ast.DictComp, ast.comprehension, ast.JoinedStr, ast.FormattedValue,
    ast.keyword, ast.arguments, ast.arg, ast.Assert, ast.operator, ast.unaryop, ast.boolop, ast.cmpop,
    ast.expr_context)
_WHAT = {ast.Import: "import", ast.ImportFrom: "import", ast.ClassDef: "class definitions",
         ast.Try: "try/except", ast.With: "with", ast.Lambda: "lambda", ast.GeneratorExp: "generator expressions",
         ast.Yield: "yield", ast.YieldFrom: "yield", ast.Global: "global", ast.Nonlocal: "nonlocal",
         ast.AsyncFunctionDef: "async", ast.Await: "await", ast.AsyncFor: "async", ast.AsyncWith: "async",
         ast.Raise: "raise", ast.Delete: "del", ast.SetComp: "set comprehensions", ast.Set: "sets",
         ast.Starred: "star arguments", ast.NamedExpr: "the walrus operator", ast.Match: "match"}
MAX_SOURCE = 20_000
MAX_NODES = 4_000


class WorkerKilled(PolicyFailure):
    """The worker was stopped mid-program (wall clock, API calls, message size, or it died): the
    simulator may be mid-motion, and the caller should rebuild it from its symbolic state."""


class ProgramRejected(Exception):
    """A program the screen refuses: ``reason`` says what and where."""

    def __init__(self, reason: str, line: int | None = None):
        self.reason = reason if line is None else f"line {line}: {reason}"
        self.line = line
        super().__init__(self.reason)


def screen(source: str, api: frozenset[str] | set[str] = frozenset(),
           variables: frozenset[str] | set[str] = frozenset()) -> ast.Module:
    """Parse ``source`` and check it against the allowed subset; return the tree or raise
    :class:`ProgramRejected`."""
    if not isinstance(source, str):
        raise ProgramRejected(f"the program must be text, got {type(source).__name__}")
    if len(source) > MAX_SOURCE:
        raise ProgramRejected(f"the program is {len(source)} characters long (at most {MAX_SOURCE})")
    if "\x00" in source:
        raise ProgramRejected("the program contains a NUL character")
    try:
        tree = ast.parse(source, "<policy>")
    except SyntaxError as e:
        raise ProgramRejected(f"syntax error: {e.msg}", e.lineno) from None
    nodes = list(ast.walk(tree))
    if len(nodes) > MAX_NODES:
        raise ProgramRejected(f"the program has {len(nodes)} syntax nodes (at most {MAX_NODES})")
    # Report the first problem in reading order (the innermost node first where several start together).
    nodes.sort(key=lambda n: (getattr(n, "lineno", 0), getattr(n, "col_offset", 0),
                              getattr(n, "end_lineno", 0), getattr(n, "end_col_offset", 0)))
    for node in nodes:
        line = getattr(node, "lineno", None)
        if not isinstance(node, _ALLOWED_NODES):
            what = _WHAT.get(type(node), type(node).__name__)
            raise ProgramRejected(f"not allowed in a policy program: {what}", line)
        if isinstance(node, ast.Name):
            if node.id.startswith("_"):
                raise ProgramRejected(f"names that start with '_' are not allowed ({node.id})", line)
            if node.id in FORBIDDEN_NAMES and node.id not in api and node.id not in variables:
                raise ProgramRejected(f"{node.id!r} is not available in a policy program", line)
        elif isinstance(node, ast.Attribute):
            if node.attr not in ALLOWED_ATTRIBUTES:
                raise ProgramRejected(f"attribute {node.attr!r} is not allowed (only "
                                      f"list, dict and str methods such as append, items, join)", line)
        elif isinstance(node, ast.FunctionDef):
            if node.decorator_list:
                raise ProgramRejected("decorators are not allowed", line)
            if node.name.startswith("_"):
                raise ProgramRejected(f"names that start with '_' are not allowed ({node.name})", line)
        elif isinstance(node, ast.arg) and node.arg.startswith("_"):
            raise ProgramRejected(f"names that start with '_' are not allowed ({node.arg})", line)
        elif isinstance(node, ast.keyword) and node.arg is None:
            raise ProgramRejected("** arguments are not allowed", line)
        elif isinstance(node, ast.keyword) and node.arg.startswith("_"):
            raise ProgramRejected(f"names that start with '_' are not allowed ({node.arg})", line)
        elif isinstance(node, ast.Constant) and isinstance(node.value, (bytes, complex)):
            raise ProgramRejected("bytes and complex constants are not allowed", line)
        elif isinstance(node, ast.FormattedValue) and node.format_spec is not None:
            raise ProgramRejected("format specifications are not allowed in f-strings", line)
    return tree


@dataclass(frozen=True)
class Limits:
    """What a program may spend."""

    wall_s: float = 5.0  # seconds of the program's own computing (time the parent waits for it)
    cpu_s: int = 5
    memory_mb: int = 256
    max_calls: int = 400
    max_message: int = 16_384  # bytes per JSON line from the worker


#: An API function: called with the program's plain-data arguments; returns plain data, or a
#: generator that yields simulation steps and returns plain data (a motion).
ApiFunction = Callable[..., Any]


def run_program(source: str, api: Mapping[str, ApiFunction], variables: Mapping[str, Any],
                limits: Limits = Limits(), max_steps: int | None = None) -> Iterator[int]:
    """Run ``source`` in a worker process with ``api`` and ``variables``; a generator that yields the
    simulation steps of every motion the program asks for. Raises :class:`PolicyFailure` with a clear
    reason when the screen refuses the program, the program fails, or it exceeds a limit."""
    try:
        screen(source, set(api), set(variables))
    except ProgramRejected as e:
        raise PolicyFailure(f"program rejected: {e.reason}") from None
    for k, v in variables.items():
        if k.startswith("_") or not k.isidentifier():
            raise ValueError(f"bad program variable {k!r}")
        json.dumps(v)  # plain data only
    start = {"program": source, "api": sorted(api), "variables": dict(variables), "builtins": list(BUILTINS),
             "cpu_s": limits.cpu_s, "memory_mb": limits.memory_mb}
    channel = _Channel(_take_worker(), limits)
    steps = calls = 0
    try:
        channel.send(start)
        while True:
            msg = channel.receive()
            if "done" in msg:
                if msg["done"]:
                    return
                raise PolicyFailure(f"the program failed: {msg.get('error', 'no reason given')}")
            name, args, line = msg.get("call"), msg.get("args"), msg.get("line")
            where = f"{name} (line {line})" if isinstance(line, int) else str(name)
            calls += 1
            if calls > limits.max_calls:
                raise WorkerKilled(f"the program made more than {limits.max_calls} API calls")
            fn = api.get(name) if isinstance(name, str) else None
            if fn is None or not isinstance(args, list):
                raise PolicyFailure(f"the program called {name!r}, which is not in the API")
            try:
                value = fn(*args)
            except (TypeError, ValueError) as e:  # bad arguments: the program hears why and stops
                channel.send({"error": f"{where}: {e}"})
                continue
            except PolicyFailure as e:
                raise PolicyFailure(f"{where}: {e.reason}") from None
            if hasattr(value, "__next__"):  # a motion: run it, yielding its steps
                try:
                    while True:
                        n = next(value)
                        steps += n
                        if max_steps is not None and steps > max_steps:
                            raise PolicyFailure(f"the program exceeded its budget of {max_steps} simulation steps")
                        yield n
                except StopIteration as stop:
                    value = stop.value
                except PolicyFailure as e:
                    raise PolicyFailure(f"{where}: {e.reason}") from None
            channel.send({"value": value})
    finally:
        channel.close()


_spare: subprocess.Popen | None = None


def _spawn() -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-I", "-S", str(WORKER)], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env={}, cwd="/",
                            close_fds=True, start_new_session=True)


def _take_worker() -> subprocess.Popen:
    """A fresh worker: the spare one started after the previous program (it has run nothing yet, so
    programs share nothing), or a new one; then start the next spare, so that the interpreter's
    start-up overlaps with this program instead of preceding it. A spare that is never used exits
    when this process does (its stdin closes)."""
    global _spare
    proc, _spare = _spare, None
    if proc is None or proc.poll() is not None or getattr(proc, "_cabto_pid", None) != os.getpid():
        proc = _spawn()
    _spare = _spawn()
    _spare._cabto_pid = os.getpid()  # a forked child must not use its parent's spare
    return proc


class _Channel:
    """JSON lines to and from the worker, with the wall-clock limit on waiting for it."""

    def __init__(self, proc: subprocess.Popen, limits: Limits):
        self.proc, self.limits = proc, limits
        self.buf = b""
        self.waited = 0.0

    def send(self, msg: dict) -> None:
        try:
            self.proc.stdin.write((json.dumps(msg) + "\n").encode())
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError):
            raise WorkerKilled(self._death()) from None

    def receive(self) -> dict:
        fd = self.proc.stdout.fileno()
        while b"\n" not in self.buf:
            left = self.limits.wall_s - self.waited
            if left <= 0:
                raise WorkerKilled(f"the program ran longer than its {self.limits.wall_s:g} s wall-clock limit")
            t0 = time.perf_counter()
            ready, _, _ = select.select([fd], [], [], left)
            self.waited += time.perf_counter() - t0
            if not ready:
                continue
            chunk = os.read(fd, 65536)
            if not chunk:
                raise WorkerKilled(self._death())
            self.buf += chunk
            if len(self.buf) > self.limits.max_message and b"\n" not in self.buf[:self.limits.max_message]:
                raise WorkerKilled(f"the program sent a message over {self.limits.max_message} bytes")
        line, self.buf = self.buf.split(b"\n", 1)
        if len(line) > self.limits.max_message:
            raise WorkerKilled(f"the program sent a message over {self.limits.max_message} bytes")
        try:
            msg = json.loads(line)
        except ValueError:
            raise WorkerKilled("the program's worker sent something that is not a message") from None
        if not isinstance(msg, dict):
            raise WorkerKilled("the program's worker sent something that is not a message")
        return msg

    def _death(self) -> str:
        try:
            code = self.proc.wait(timeout=2)
        except subprocess.TimeoutExpired:
            return "the program's worker stopped answering"
        if code < 0:
            try:
                sig = signal.Signals(-code).name
            except ValueError:
                sig = f"signal {-code}"
            why = {"SIGXCPU": "its CPU time limit", "SIGKILL": "a kill", "SIGSEGV": "a crash"}.get(sig, sig)
            return f"the program's worker was stopped by {why} ({sig})"
        return f"the program's worker exited with code {code}"

    def close(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
        try:
            self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:  # pragma: no cover - a kill is not refused
            pass
        for f in (self.proc.stdin, self.proc.stdout):
            try:
                f.close()
            except OSError:
                pass
