"""Pure data: brick catalog, Brick, Task, profiles, findings, YAML/JSON I/O and grid geometry."""

from .errors import FinalStateError, LoadError, OutputExistsError, PlanError, ProfileError, SimError, TaskError, UsageError, WbmError
from .findings import CHECKS, ERROR, WARNING, FileReport, Finding
from .geometry import GridLayout, cells, footprint, layer_of, stud_rect, studs_world
from .graph import RelativePose, assembly_graph, graph_to_dict, graph_to_dot
from .final_state import FinalState, load_final_state
from .plan import Plan, load_plan
from .io import Document, dump_json, dump_yaml, load_yaml_file, load_yaml_text, write_atomic
from .profile import (BrickType, Gripper, Limits, Rect, TierProfile, TierRules, WorkspaceProfile,
                      load_profile, load_tier_profile)
from .task import Brick, Task, load_task, loads_task, make_task, task_from_document
from .taskset import TaskRef, TaskSet, load_taskset, task_key, tier_from_path

__all__ = [
    "Brick", "BrickType", "CHECKS", "Document", "ERROR", "FinalState", "FinalStateError", "FileReport", "Finding", "Gripper", "GridLayout",
    "Limits", "LoadError", "OutputExistsError", "Plan", "PlanError", "ProfileError", "Rect", "RelativePose", "SimError", "Task",
    "TaskError", "TaskRef", "TaskSet", "TierProfile", "TierRules", "UsageError", "WARNING", "WbmError", "WorkspaceProfile",
    "assembly_graph", "cells", "dump_json", "dump_yaml", "footprint", "graph_to_dict", "graph_to_dot",
    "layer_of", "load_final_state", "load_plan", "load_profile", "load_task", "load_tier_profile", "load_yaml_file", "load_yaml_text",
    "load_taskset", "loads_task", "make_task", "stud_rect", "studs_world", "task_from_document", "task_key", "tier_from_path", "write_atomic",
]
