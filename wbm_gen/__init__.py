"""wbm-gen: generate, validate, solve and score WorkBenchMark LEGO Duplo assembly tasks."""

__version__ = "0.1.0"

from .model import (Brick, Task, WorkspaceProfile, assembly_graph, load_profile, load_task,  # noqa: E402
                    load_tier_profile)

__all__ = ["Brick", "Task", "WorkspaceProfile", "__version__", "assembly_graph", "load_profile", "load_task",
           "load_tier_profile"]
