"""An example cabto plugin (see cabto's docs/plugins.md)."""

__version__ = "0.1.0"
