"""A PyBullet world in DIRECT mode: one physics client, one step counter, named bodies.

Deterministic: a fixed time step, a fixed solver configuration, and bodies
created in a fixed order, so the same seed gives bitwise-identical runs in
the same process and in a fresh one.
"""

from __future__ import annotations

import zlib
import struct
from collections.abc import Iterator

import pybullet as p
import pybullet_data

HZ = 240


class Physics:
    """The physics client, the bodies by name, and the shared step counter."""

    def __init__(self, cid: int | None = None) -> None:
        """A new DIRECT client, or client ``cid`` emptied: ``resetSimulation`` makes a new dynamics
        world, so nothing of the old one's bodies, contacts or settings is left (a unit's bodies
        end bitwise where they end in a new client, whatever ran before: tests/test_executors.py)."""
        self.cid = p.connect(p.DIRECT) if cid is None else cid
        self.hz = HZ
        p.resetSimulation(physicsClientId=self.cid)
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=self.cid)
        p.setTimeStep(1.0 / HZ, physicsClientId=self.cid)
        # 20 solver iterations and pyramid friction: measured 1.7x faster checks than the
        # defaults (50, cone friction) with the same skill success (benchmarks/bench_sim.py).
        p.setPhysicsEngineParameter(numSolverIterations=20, enableConeFriction=0, deterministicOverlappingPairs=1,
                                    physicsClientId=self.cid)
        p.setGravity(0, 0, -9.81, physicsClientId=self.cid)
        self.steps = 0
        self.bodies: dict[str, int] = {}
        self.names: dict[int, str] = {}
        self.robots: list = []
        self.budget: int | None = None  # steps left for the running policy
        self.hooks: list = []  # called after every step (button latches)
        self.ground = p.loadURDF("plane.urdf", physicsClientId=self.cid)

    def add(self, name: str, body: int) -> int:
        self.bodies[name] = body
        self.names[body] = name
        return body

    def name_of(self, body: int) -> str:
        return self.names.get(body, f"body {body}")

    def step(self, n: int = 1) -> None:
        """Advance physics ``n`` steps, holding every robot's motor targets."""
        from cabto.plugins.interfaces import PolicyFailure

        for _ in range(n):
            if self.budget is not None:
                if self.budget <= 0:
                    raise PolicyFailure("the step budget ran out")
                self.budget -= 1
            for r in self.robots:
                r.hold_targets()
            p.stepSimulation(physicsClientId=self.cid)
            self.steps += 1
            for hook in self.hooks:
                hook()

    def run(self, n: int) -> Iterator[int]:
        """Step ``n`` times and yield ``n`` (a chunk of a motion generator)."""
        self.step(n)
        yield n

    def close(self) -> None:
        if self.cid is not None and p.isConnected(self.cid):
            p.disconnect(self.cid)
        self.cid = None

    # -- rendering --------------------------------------------------------------------

    def render(self, eye, target, width: int = 320, height: int = 240) -> bytes:
        """A PNG from the tiny renderer (works headless)."""
        view = p.computeViewMatrix(eye, target, (0, 0, 1), physicsClientId=self.cid)
        proj = p.computeProjectionMatrixFOV(60, width / height, 0.05, 10.0, physicsClientId=self.cid)
        _, _, rgba, _, _ = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER,
                                            physicsClientId=self.cid)
        return png(bytes(bytearray(rgba if isinstance(rgba, (bytes, bytearray)) else
                                   _flatten(rgba))), width, height)


def _flatten(rgba) -> list[int]:
    try:
        import numpy as np

        return np.asarray(rgba, dtype=np.uint8).reshape(-1).tolist()
    except ImportError:  # pragma: no cover - numpy comes with pybullet's users anyway
        return [int(v) for row in rgba for px in row for v in px]


def png(rgba: bytes, width: int, height: int) -> bytes:
    """Encode RGBA bytes as PNG with zlib; a PNG writer is ~15 lines and saves a dependency."""
    raw = b"".join(b"\x00" + rgba[y * width * 4:(y + 1) * width * 4] for y in range(height))

    def chunk(tag: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))
