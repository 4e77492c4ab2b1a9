"""The sandbox's worker: runs one screened policy program and talks to its parent over stdin/stdout.

This file is executed as a script by ``python -I -S`` with an empty environment
(see :mod:`cabto.policies.sandbox`); it imports nothing of cabto, so the program
it runs cannot reach cabto, the simulator or the parent's memory. Everything the
program can do is call the API functions the parent names: each call is one JSON
line out, one JSON reply line in, and only plain data crosses.

Before reading the program the worker caps its own memory (RLIMIT_AS), CPU
time, file size (nothing can be written) and open files (nothing new can be
opened: no files, no sockets), and forbids new processes, so even a program
that got past the screen is held in. The parent kills it on wall-clock timeout.
"""

import json
import sys


def _limit(cpu_s, memory_mb):
    try:
        import resource
    except ImportError:  # pragma: no cover - not POSIX
        return
    mem = memory_mb * 1024 * 1024
    for what, value in ((resource.RLIMIT_AS, mem), (resource.RLIMIT_CPU, cpu_s), (resource.RLIMIT_FSIZE, 0),
                        (getattr(resource, "RLIMIT_NPROC", None), 0), (getattr(resource, "RLIMIT_CORE", None), 0)):
        if what is None:
            continue
        try:
            resource.setrlimit(what, (value, value))
        except (ValueError, OSError):
            pass


def serve():
    inp, out = sys.stdin, sys.stdout
    first = json.loads(inp.readline())
    _limit(int(first["cpu_s"]), int(first["memory_mb"]))
    import math

    sys.setrecursionlimit(200)
    prints = []

    class ApiError(Exception):
        pass

    def send(msg):
        out.write(json.dumps(msg) + "\n")
        out.flush()

    def remote(name):
        def call(*args):
            send({"call": name, "args": list(args), "line": sys._getframe(1).f_lineno})
            reply = json.loads(inp.readline())
            if "error" in reply:
                raise ApiError(reply["error"])
            return reply.get("value")
        call.__name__ = name
        return call

    def _print(*args):
        if len(prints) < 50:
            prints.append(" ".join(str(a) for a in args)[:200])

    safe = {name: getattr(__builtins__, name) if hasattr(__builtins__, name) else __builtins__[name]
            for name in first["builtins"]}
    safe["print"] = _print
    env = {"__builtins__": safe}
    for name in ("sin", "cos", "tan", "atan2", "sqrt", "hypot", "radians", "degrees", "floor", "ceil", "pi"):
        env[name] = getattr(math, name)
    for name in first["api"]:
        env[name] = remote(name)
    env.update(first["variables"])
    # Close the files the program could otherwise find through the interpreter: only the pipes stay.
    try:
        import resource

        resource.setrlimit(resource.RLIMIT_NOFILE, (3, 3))
    except (ImportError, ValueError, OSError):
        pass
    try:
        code = compile(first["program"], "<policy>", "exec")
        exec(code, env)
    except ApiError as e:
        send({"done": False, "error": str(e), "prints": prints})
        return
    except MemoryError:
        send({"done": False, "error": "the program ran out of memory", "prints": prints})
        return
    except RecursionError:
        send({"done": False, "error": "the program recursed too deeply", "prints": prints})
        return
    except BaseException as e:  # the program's own error, reported with its line
        tb = e.__traceback__
        line = None
        while tb is not None:
            if tb.tb_frame.f_code.co_filename == "<policy>":
                line = tb.tb_lineno
            tb = tb.tb_next
        where = f" (line {line})" if line else ""
        send({"done": False, "error": f"{type(e).__name__}: {e}{where}"[:300], "prints": prints})
        return
    send({"done": True, "prints": prints})


if __name__ == "__main__":
    serve()
