"""Grounding: the CABTO loop (Algorithm 2), the naive baseline (Algorithm 1), work units,
executors, the run journal, and the outputs of ``cabto ground``."""
