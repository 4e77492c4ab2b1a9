"""LM backends: the offline model learner (default) and, through plugins, language models."""
