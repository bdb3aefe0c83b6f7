"""Generate one task: draw a structure of the tier's family, lay out the pick area, validate, certify."""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

from ..model.errors import UsageError
from ..model.findings import ERROR
from ..model.plan import Plan
from ..model.profile import TierProfile, WorkspaceProfile, load_profile, load_tier_profile
from ..model.task import Task
from ..runtime.seeds import task_generator
from .families import sampler
from .params import GeneratorParams, load_generator_params
from .pick import layout
from .structure import draw_shape

#: Draws per task before giving up (the release's tiers need a handful; a few shapes need dozens).
MAX_ATTEMPTS = 2000
#: Draws with one per-layer shape before another shape is drawn (some shapes are nearly unrealisable).
SHAPE_ATTEMPTS = 40


@dataclass(frozen=True)
class GenOptions:
    """Choices that change the generated tasks (all recorded in the manifest).

    Attributes:
        layout: ``release`` (12 jittered slots) or ``free`` (anywhere in the pick area).
        initial_yaw: ``zero`` or ``random`` (free layout only).
        distractors: Extra pick-area bricks not in the target.
        press_model: Press model the solver certifies under (None: the solver's default).
        max_attempts: Draws per task before giving up.
    """

    layout: str = "release"
    initial_yaw: str = "zero"
    distractors: int = 0
    press_model: str | None = None
    max_attempts: int = MAX_ATTEMPTS


@dataclass(frozen=True)
class GeneratedTask:
    """One generated task and its certificate.

    Attributes:
        index: 1-based task index.
        task: The ground-truth task (``blocks`` and ``initial_blocks``).
        attempts: Draws needed (the rejected ones failed a validator or the solver).
        plan: The certified plan (with order counts; no timing, so files stay reproducible).
    """

    tier: int
    index: int
    task: Task
    attempts: int
    plan: Plan
    seed: int = 0


@lru_cache(maxsize=8)
def _tier_profile(name: str) -> TierProfile:
    return load_tier_profile(name)


_PARAMS: dict[int, tuple[TierProfile, GeneratorParams]] = {}


def _generator_params(tp: TierProfile) -> GeneratorParams:
    """The tier profile's generator settings, parsed once per profile object."""
    got = _PARAMS.get(id(tp))
    if got is None or got[0] is not tp:
        got = _PARAMS[id(tp)] = (tp, load_generator_params(tp))
    return got[1]


def generate_task(tier: int, seed: int, index: int, profile: WorkspaceProfile | None = None,
                  tier_profile: str | TierProfile = "released", options: GenOptions = GenOptions(),
                  params: GeneratorParams | None = None) -> GeneratedTask:
    """Generate task ``index`` (1-based) of ``tier`` for ``seed``; deterministic.

    Args:
        tier: Tier number (one with generator settings in the tier profile).
        seed: Run seed (>= 0).
        index: Task index (>= 1).
        profile: Workspace profile (default: shipped).
        tier_profile: Tier profile (rules the task must pass, and the generator's knobs).
        options: Layout, distractors, press model, attempt bound.
        params: The tier profile's generator settings, if already loaded.

    Raises:
        UsageError: no generator for the tier, or no valid task within ``options.max_attempts`` draws.
    """
    from ..planner import solve  # the solver pulls in shapely; keep `import wbm_gen.generators` light
    from ..validators import validate_task

    profile = profile or load_profile()
    tp = _tier_profile(tier_profile) if isinstance(tier_profile, str) else tier_profile
    params = params or _generator_params(tp)
    if tier not in params.tiers:
        raise UsageError(f"the {tp.name} tier profile has no generator for tier {tier}; "
                         f"it has {', '.join(map(str, sorted(params.tiers)))}")
    spec = params.tiers[tier]
    sample = sampler(spec.family)
    kwargs = {} if options.press_model is None else {"press_model": options.press_model}
    rng = task_generator(seed, tier, index)
    shape = draw_shape(rng, spec)
    for attempt in range(1, options.max_attempts + 1):
        if attempt % SHAPE_ATTEMPTS == 0:
            shape = draw_shape(rng, spec)
        grid = sample(rng, spec, profile, params, shape)
        if grid is None:
            continue
        blocks = grid.bricks(rng, profile.colors, params.decimals)
        initial = layout(rng, blocks, profile, params.pick, mode=options.layout, initial_yaw=options.initial_yaw,
                         distractors=options.distractors)
        task = Task(tuple(blocks), tuple(initial))
        if any(f.severity == ERROR for f in validate_task(task, profile, tier=tier, tier_profile=tp)):
            continue
        # no explanation for rejected draws (witness_budget=0); a certified plan needs none
        plan = solve(task.target_only(), profile, count_orders=True, witness_budget=0, **kwargs)
        if not plan.certified:
            continue
        return GeneratedTask(tier, index, task, attempt, replace(plan, planning_ms=None), seed)
    raise UsageError(f"tier {tier}, seed {seed}, task {index}: no task passed the validators and the solver in "
                     f"{options.max_attempts} draws",
                     hint="raise --max-attempts, or relax the tier profile's generator settings")
