"""Statistics of task sets."""
