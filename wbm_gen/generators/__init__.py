"""Tier generators: sample, validate and certify new tasks, and write them in the released layout.

Every task is drawn from its own ``numpy.random.Generator`` seeded with
``SeedSequence([seed, tier, index])``, so a task depends only on (seed, tier,
index): the same command writes byte-identical files whatever the worker
count, and ``--start 51 -n 10`` reproduces tasks 51-60 of a full run. A draw
is kept only if it passes every validator (with the tier profile's rules) and
the ABD solver certifies it; otherwise the same generator draws again.
"""

from __future__ import annotations

from .params import GeneratorParams, load_generator_params
from .run import GenerationResult, default_out_dir, generate
from .task import GeneratedTask, GenOptions, generate_task

__all__ = ["GenOptions", "GeneratedTask", "GenerationResult", "GeneratorParams", "default_out_dir", "generate",
           "generate_task", "load_generator_params"]
