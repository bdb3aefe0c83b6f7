"""wbm-gen: generate, validate, solve, run and score WorkBenchMark LEGO Duplo assembly tasks.

The public API (see README "Library"); every name is imported on first use, so
``import wbm_gen`` is cheap and never imports MuJoCo::

    import wbm_gen

    tasks = wbm_gen.load_taskset("workbenchmark-dataset")      # 400 tasks, twins paired
    plan = wbm_gen.solve(tasks[0].path)                          # a certified Plan
    report = wbm_gen.validate("workbenchmark-dataset/ground_truth/tier1")
"""

from __future__ import annotations

__version__ = "0.1.0"

#: Public name -> module it lives in (imported lazily by :func:`__getattr__`).
_API = {name: "api" for name in ("load_task", "load_taskset", "validate", "graph", "solve", "check_plan",
                                 "generate", "score", "run", "evaluate", "make_demos", "demos_info")}
_API.update({name: "model" for name in ("Brick", "Task", "TaskSet", "TaskRef", "WorkspaceProfile", "WbmError",
                                        "LoadError", "TaskError", "UsageError", "OutputExistsError",
                                        "assembly_graph", "load_profile", "load_tier_profile")})

__all__ = ["__version__", *sorted(_API)]


def __getattr__(name: str):
    module = _API.get(name)
    if module is None:
        raise AttributeError(f"module 'wbm_gen' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value  # later lookups skip this function
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_API))
