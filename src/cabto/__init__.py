"""cabto: Context-Aware Behavior Tree grOunding for robot manipulation."""

__version__ = "0.1.0"
