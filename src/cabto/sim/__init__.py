"""Simulators: the consistency check (any simulator) and the built-in PyBullet simulator."""
