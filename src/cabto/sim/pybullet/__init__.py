"""The built-in PyBullet simulator and its scripted skills (registered as plugins).

PyBullet's C module prints ``pybullet build time: ...`` on stderr the first time it is imported:
a line on every command that builds a scene, in pipes and logs, before any of cabto's own. Every
module of this package imports ``pybullet``, and this package's ``__init__`` runs before any of
them, so the first import happens here, with the process's stderr pointed at ``/dev/null`` for its
duration (the print is the C library's: ``sys.stderr`` cannot catch it).
"""

import os
import sys


def _import_pybullet_quietly() -> None:
    if "pybullet" in sys.modules:
        return
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError, AttributeError):  # no stderr to point elsewhere: import as it is
        import pybullet  # noqa: F401
        return
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        try:
            os.dup2(devnull, 2)
        finally:
            os.close(devnull)
        import pybullet  # noqa: F401  (an ImportError is raised, not printed: it is not lost)
    finally:
        os.dup2(saved, 2)
        os.close(saved)


_import_pybullet_quietly()
