"""The built-in PyBullet simulator and its scripted skills (registered as plugins)."""
