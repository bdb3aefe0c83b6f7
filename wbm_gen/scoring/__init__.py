"""Scoring: the paper's metrics for any final state against its ground truth, and their reports.

Public API:

- :func:`score_task` (``Task``, ``FinalState``, profile, tolerances) -> ``TaskScore``
- :func:`score_paths` (ground-truth path, final-states path, profile, tolerances) -> ``Results``
- :func:`results_of` wraps ``TaskScore`` objects (e.g. a runner's) into ``Results``
- :func:`render` (``Results``, ``text|json|csv|markdown``) -> text
- :func:`load_tolerances` reads ``wbm_gen/data/scoring.yaml`` (or a copy)
- :func:`validate_results` / :func:`validate_final_state`: JSON Schema errors of a document

The definitions of every metric are in :mod:`wbm_gen.scoring.metrics`, the
main structure in :mod:`wbm_gen.scoring.structure`.
"""

from .batch import pair_paths, results_of, score_pair, score_paths, summarise, tier_of
from .metrics import score_perception, score_task
from .report import FORMATS, render, render_csv, render_json, render_markdown, render_text
from .schemas import validate_final_state, validate_results
from .tolerances import ScoringTolerances, load_tolerances, tolerances_from_mapping

__all__ = ["FORMATS", "ScoringTolerances", "load_tolerances", "pair_paths", "render", "render_csv", "render_json",
           "render_markdown", "render_text", "results_of", "score_pair", "score_paths", "score_perception",
           "score_task", "summarise", "tier_of", "tolerances_from_mapping", "validate_final_state",
           "validate_results"]
