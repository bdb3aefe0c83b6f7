"""ABD planner: certify that a task can be built (exhaustive search), emit the plan, verify it independently.

Press-model default. ``supported`` is the default: a press is stable when some
point above the studs the brick actually engages lies inside the support
polygon. It is what a careful robot does (press where the studs seat, as
close to the centre as stability allows) and it still rejects real
cantilevers whose engaged studs reach past the ground footprint. ``center``,
the literal reading of the paper (press at the footprint centre), rejects 56
of the 100 released Tier-4 tasks although the paper reports 62 % Tier-4
success with its planner, so it cannot be the check the paper's planner ran;
``none`` ignores stability altogether.

Modules: :mod:`.voxel` (voxel state and static relations), :mod:`.checks`
(top-down, reachable, press stable), :mod:`.subassembly` (independent parts),
:mod:`.search` (memoised exhaustive search, order counting, witnesses),
:mod:`.verify` (independent forward replay), :mod:`.batch` (many files).
"""

from .checks import DEFAULT_PRESS_MODEL, Checker, failures, press_stable, reachable, top_down_candidates
from .search import MAX_COUNT_BRICKS, SOLVER_NAME, Search, solve
from .subassembly import interaction_masks, subassemblies
from .verify import PlanCheck, Replay, Violation, check_plan, order_problems
from .voxel import Structure, VoxelState

__all__ = ["Checker", "DEFAULT_PRESS_MODEL", "MAX_COUNT_BRICKS", "PlanCheck", "Replay", "SOLVER_NAME", "Search",
           "Structure", "Violation", "VoxelState", "check_plan", "failures", "interaction_masks", "order_problems",
           "press_stable", "reachable", "solve", "subassemblies", "top_down_candidates"]
