"""Tasks -> episodes -> a LeRobot dataset: the seam where episodes come from, the journal that makes it resumable.

An *episode producer* is a picklable top-level function ``episode_fn(task_ref, episode_seed, cameras, size,
fps) -> Episode`` (:class:`.episode.Episode`): it runs one episode of one task, with all its randomness from
``episode_seed`` (an int; see :func:`episode_seed`), rendering the named cameras at ``size`` px and
recording at ``fps``. :func:`scripted_episode` (the env's scripted policy, issue 12) is what ``wbm-gen demos``
runs; :func:`.synthetic.synthetic_episode` flies the plan without physics, for tests and benchmarks.

:func:`make_dataset` runs every (task, episode) job on a backend (:mod:`wbm_gen.runtime.pool`) and records each
finished episode in a journal beside the output, ``DIR.partial/``: ``run.json`` (the configuration), and per
job ``episodes/<tierN>/<task>/eNNNN.npz`` (a success) or ``eNNNN.failed.json`` (a failure and why), each
written atomically as it arrives. Ctrl-C leaves whole entries only; ``resume=True`` runs just the jobs
without one. The dataset is then assembled from the journal in job order (tasks in the order given, episodes
0..K-1), so its content does not depend on the backend, the worker count, the order jobs finished in or how
often the run was interrupted; the journal is removed once the dataset is in place.
"""

from __future__ import annotations

import functools
import json
import re
import shutil
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

from .. import __version__
from ..model.errors import LoadError, OutputExistsError, UsageError, WbmError
from ..model.io import dump_json, file_sha256, read_text, write_atomic
from ..model.taskset import TaskRef, TaskSet, load_taskset, refuse_target_only
from ..runtime.pool import check_backend, completed_jobs
from ..runtime.seeds import episode_seed
from .episode import Episode
from .holdout import Overlap, default_holdout, overlaps, refuse_overlaps
from .lerobot import ROBOT_TYPE, WBM_RUN_PATH, WrittenDataset, write_dataset

#: The cameras a dataset records unless told: the robosuite / LIBERO pair (a fixed view and the wrist).
DEFAULT_CAMERAS = ("agentview", "eye_in_hand")
JOURNAL_FORMAT = "wbm-gen demos journal 1"
_CAMERA = re.compile(r"^[A-Za-z0-9_-]{1,64}$")

EpisodeFn = Callable[[TaskRef, int, tuple, int, int], Episode]


#: What ``observation.state`` holds (the env's proprioception, robosuite/LIBERO names), in order.
STATE_KEYS = ("robot0_eef_pos", "robot0_eef_quat", "robot0_gripper_qpos", "robot0_joint_pos", "robot0_joint_vel")


def scripted_episode(task_ref: TaskRef, episode_seed: int, cameras: tuple[str, ...], size: int, fps: int,
                     assumed=None) -> Episode:
    """One episode of the env's scripted policy on ``task_ref`` (the producer ``wbm-gen demos`` uses).

    The task's :class:`wbm_gen.env.AssemblyEnv` (rgb observations at ``size`` px with ``cameras``, else state
    observations; the perceived brick poses the policy acts on either way) is reset with ``episode_seed``
    (the perception's and the pick-layout jitter's seed too: :func:`wbm_gen.env.assembly.reset_options`) and
    stepped with :class:`wbm_gen.env.policies.ScriptedPolicy` until it succeeds, the policy has run its plan,
    or the tier's step budget ends, exactly as ``wbm-gen eval --policy scripted`` runs the episode. Row t of
    the episode is the observation the policy chose action t from, and action t (float32, as executed);
    the episode keeps the final state it left. ``assumed``: the policy's assumed perception errors (an
    :class:`~wbm_gen.sim.sensors.perception.AssumedNoise`, :class:`wbm_gen.env.policies.ScriptedPolicy`; bind it
    with ``functools.partial``).

    Raises:
        UsageError: ``fps`` is not the controller's rate (the actions are 20 Hz deltas: a row per action).
    """
    from ..env.assembly import PROPRIO, AssemblyEnv, reset_options
    from ..env.policies import ScriptedPolicy
    from ..env.rollout import reset_policy, rollout
    from ..sim.world.params import load_sim_params

    prm = load_sim_params()
    hz = float(prm.controller["control_hz"])
    if abs(fps - hz) > 1e-9:
        raise UsageError(f"--fps {fps}: the scripted policy acts at the controller's {hz:g} Hz, one row per action",
                         hint=f"use --fps {hz:g}")
    env = AssemblyEnv(task=task_ref.path, obs_mode="rgb" if cameras else "state", image_size=size,
                      brick_poses=True, render_mode=None, sim_params=prm)
    policy = ScriptedPolicy(params=prm, assumed=assumed)
    try:
        obs, info = env.reset(seed=episode_seed, options=reset_options(episode_seed))
        reset_policy(env, policy, episode_seed)  # the task spec, never info
        states, actions, frames = [], [], {c: [] for c in cameras}

        def record(seen, action, _reward, _info) -> None:
            states.append(np.concatenate([np.asarray(seen[k], np.float32).reshape(-1) for k in STATE_KEYS]))
            actions.append(action)
            for c in cameras:
                frames[c].append(seen[f"{c}_image"])

        end = rollout(env, policy, obs, record)
        success, detail = end.terminated, ""
        if not success:
            detail = (f"not built after {len(actions)} steps ({end.info['bricks_placed']} bricks within "
                      f"tolerance{', step budget spent' if end.truncated else ''})")
        names = tuple(f"{k}.{i}" for k in STATE_KEYS for i in range(PROPRIO[k]))
        plan = policy.plan.to_dict() if policy.plan is not None else None
        final = env.final_state("wbm-gen demos (policy scripted, Franka Panda)").to_dict()
        final.pop("timing", None)  # wall time: the record would differ per run
        return Episode(info["instruction"], np.stack(states), names, np.stack(actions),
                       {c: np.stack(v).astype(np.uint8) for c, v in frames.items()}, success=success,
                       task_sha256=file_sha256(task_ref.path), plan=plan, detail=detail, final_state=final)
    finally:
        policy.close()
        env.close()


def _synthetic(task_ref: TaskRef, episode_seed: int, cameras: tuple[str, ...], size: int, fps: int) -> Episode:
    from .synthetic import synthetic_episode

    return synthetic_episode(task_ref, episode_seed, cameras, size, fps)


#: The producers ``wbm-gen demos --producer`` offers.
PRODUCERS: dict[str, EpisodeFn] = {"scripted": scripted_episode, "synthetic": _synthetic}


@dataclass
class Failure:
    """An episode that did not succeed (counted and listed, not written).

    Attributes:
        task: Task key.
        task_episode: Which episode of the task.
        seed: Its seed.
        detail: Why.
    """

    task: str
    task_episode: int
    seed: int
    detail: str

    def to_dict(self) -> dict[str, Any]:
        return {"task": self.task, "task_episode": self.task_episode, "seed": self.seed, "detail": self.detail}


@dataclass
class DemosResult:
    """What :func:`make_dataset` did.

    Attributes:
        out_dir: The dataset folder.
        attempted: Episodes run (now and before a resume).
        resumed: Episodes taken from the journal of an interrupted run.
        failures: The episodes that failed, in job order.
        written: What the writer wrote (None when the dataset was already complete).
        overlaps: Overlaps with the held-out sets that ``allow_overlap`` let through.
        seconds: Wall time of this call.
    """

    out_dir: Path
    attempted: int = 0
    resumed: int = 0
    failures: list[Failure] = field(default_factory=list)
    written: WrittenDataset | None = None
    overlaps: list[Overlap] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def episodes(self) -> int:
        return self.attempted - len(self.failures)

    @property
    def success_rate(self) -> float | None:
        return self.episodes / self.attempted if self.attempted else None


def journal_dir(out_dir: str | Path) -> Path:
    """The journal of a dataset being made: ``DIR.partial`` beside ``DIR``."""
    out = Path(out_dir)
    return out.parent / (out.name + ".partial")


def _entry(journal: Path, ref: TaskRef, episode: int) -> tuple[Path, Path]:
    base = journal / "episodes" / ref.key / f"e{episode:04d}"
    return base.with_suffix(".npz"), base.with_name(base.name + ".failed.json")


def _check_options(episodes_per_task: int, cameras: Sequence[str], size: int, fps: int, seed: int) -> tuple[str, ...]:
    for label, v, lo, hi in (("episodes per task", episodes_per_task, 1, 10**6), ("size", size, 16, 4096),
                             ("fps", fps, 1, 1000), ("seed", seed, 0, 2**63 - 1)):
        if not isinstance(v, int) or isinstance(v, bool) or not lo <= v <= hi:
            raise UsageError(f"{label} must be an integer from {lo} to {hi}, got {v!r}")
    cams = tuple(cameras)
    bad = [c for c in cams if not _CAMERA.match(c)]
    if bad or len(set(cams)) != len(cams):
        raise UsageError(f"cameras must be distinct names of letters, digits, '_' or '-', got {list(cams)}",
                         hint="e.g. --cameras agentview,eye_in_hand, or --cameras none")
    if size % 2:
        raise UsageError(f"size must be even (yuv420p video halves the chroma planes), got {size}")
    return cams


def _producer_name(fn: EpisodeFn) -> str:
    if isinstance(fn, functools.partial):  # bound options are part of the name: a resume with others is refused
        bound = ", ".join(f"{k}={v!r}" for k, v in sorted(fn.keywords.items()))
        return f"{_producer_name(fn.func)}({bound})"
    return f"{getattr(fn, '__module__', '?')}.{getattr(fn, '__qualname__', repr(fn))}"


def _job(args: tuple) -> Episode:
    """Run one episode in a worker; a failure of the episode (not of the command line) comes back as one."""
    fn, ref, task_episode, seed, cameras, size, fps = args
    try:
        ep = fn(ref, seed, cameras, size, fps)
    except UsageError:
        raise
    except WbmError as exc:
        ep = Episode.failure(str(exc))
    except Exception as exc:  # noqa: BLE001  (one episode's crash is counted and listed; the others go on)
        ep = Episode.failure(f"{type(exc).__name__}: {exc}")
    # the job, not the producer, says which episode this is: the journal entry is named by it
    ep.task_key, ep.tier, ep.task_episode, ep.seed = ref.key, ref.tier, task_episode, seed
    return ep


def _read_json(path: Path) -> Any:
    try:
        return json.loads(read_text(path))
    except json.JSONDecodeError as exc:
        raise LoadError(f"not JSON ({exc.msg}, line {exc.lineno})", file=str(path),
                        hint="delete it to run that part again") from None


def make_dataset(tasks: Sequence[str | Path] | TaskSet, out_dir: str | Path, episode_fn: EpisodeFn = scripted_episode,
                 *, episodes_per_task: int = 1, cameras: Sequence[str] = DEFAULT_CAMERAS, size: int = 128,
                 fps: int = 20, seed: int = 0, backend: str = "local", workers: int = 1,
                 ray_address: str | None = None, resume: bool = False, force: bool = False,
                 holdout: Sequence[str | Path] | None = None, allow_overlap: bool = False,
                 robot_type: str = ROBOT_TYPE, progress: Callable[[int, int], None] | None = None) -> DemosResult:
    """Run ``episodes_per_task`` episodes of every task and write the successful ones as a LeRobot v3.0 dataset.

    Args:
        tasks: Task files, folders, release roots or globs (their ground-truth files: a producer needs the
            pick layout), or a :class:`TaskSet`.
        out_dir: The dataset folder.
        episode_fn: The producer (see the module); default the scripted policy.
        episodes_per_task: Episodes per task (K); episode i of a task has seed :func:`episode_seed`.
        cameras: Camera names (empty: a state-only dataset, nothing rendered).
        size: Image height and width, px (even).
        fps: Control and recording rate.
        seed: The run seed.
        backend: ``local`` | ``ray`` (see :mod:`wbm_gen.runtime.pool`).
        workers: Local processes, or CPUs of a local Ray cluster.
        ray_address: An existing Ray cluster.
        resume: Continue the run journalled in ``DIR.partial`` (a complete dataset made the same way is left
            as it is).
        force: Replace an existing dataset (once the new one is complete) or journal.
        holdout: Evaluation sets whose targets must not be trained on (None: :func:`.holdout.default_holdout`,
            the release when present; ``[]``: none).
        allow_overlap: Keep tasks that overlap the held-out sets (recorded in ``meta/wbm_gen/run.json``).
        robot_type: ``info.json``'s ``robot_type``.
        progress: Called with (episodes done, episodes in all) after each episode.

    Returns:
        What was done.

    Raises:
        UsageError: a bad option, a target-only task, tasks that overlap the held-out sets, a resume whose
            configuration differs from the journal's, the producer's refusal (e.g. no scripted policy).
        OutputExistsError: the dataset or its journal exists and neither ``force`` nor ``resume`` says what to do.
        WbmError: no episode succeeded (nothing is written; the failures are in the journal), or a journal or
            disk problem.
    """
    t0 = time.perf_counter()
    cams = _check_options(episodes_per_task, cameras, size, fps, seed)
    check_backend(backend, workers, ray_address)
    refs = tasks if isinstance(tasks, TaskSet) else load_taskset(tasks)
    refuse_target_only(refs)
    out, journal = Path(out_dir), journal_dir(out_dir)
    if (out.exists() or out.is_symlink()) and not out.is_dir():
        raise UsageError("is not a folder; a dataset is a folder", file=str(out), hint="choose another -o")
    result = DemosResult(out)
    found = overlaps(refs, default_holdout() if holdout is None else list(holdout))
    if found and not allow_overlap:
        refuse_overlaps(found)
    result.overlaps = found
    config = {"tasks": [[r.key, file_sha256(r.path)] for r in refs], "episodes_per_task": episodes_per_task,
              "cameras": list(cams), "size": size, "fps": fps, "seed": seed, "producer": _producer_name(episode_fn),
              "robot_type": robot_type}
    if out.exists():
        done = _complete_run(out)
        if resume and done is not None and done.get("config") == config:
            result.attempted = done.get("attempted", 0)
            result.failures = [Failure(**f) for f in done.get("failures", [])]
            result.resumed = result.attempted
            result.seconds = time.perf_counter() - t0
            return result
        if not force:
            raise OutputExistsError("exists; not overwritten", file=str(out),
                                    hint="pass --force to replace it" + (" (it was made with other options)"
                                                                         if resume and done is not None else ""))
    if journal.exists() and not resume:
        if not force:
            raise OutputExistsError("holds an interrupted run", file=str(journal),
                                    hint="pass --resume to continue it, or --force to start over")
        shutil.rmtree(journal)
    created = not journal.exists()
    if created:
        write_atomic(journal / "run.json", dump_json({"format": JOURNAL_FORMAT, "config": config}))
    else:
        _check_journal(journal, config)
    jobs, total = [], 0
    for ref in refs:
        for i in range(episodes_per_task):
            total += 1
            ok, failed = _entry(journal, ref, i)
            if ok.exists() or failed.exists():
                result.resumed += 1
            else:
                jobs.append((episode_fn, ref, i, episode_seed(seed, ref.key, i), cams, size, fps))
    done_count = result.resumed
    try:
        for _, ep in completed_jobs(_job, jobs, backend=backend, workers=workers, ray_address=ray_address):
            _record(journal, ep, cams, size)
            done_count += 1
            if progress:
                progress(done_count, total)
    except UsageError:
        # the producer refused to run at all (e.g. no scripted policy): leave no journal of nothing behind
        if created and not any((journal / "episodes").rglob("*.*")):
            shutil.rmtree(journal, ignore_errors=True)
        raise
    result.attempted = total
    result.failures = _journal_failures(journal, refs, episodes_per_task)
    if len(result.failures) == total:
        shown = "; ".join(f"{f.task} episode {f.task_episode}: {f.detail}" for f in result.failures[:3])
        raise WbmError(f"no episode succeeded ({total} tried; {shown}); nothing written", file=str(journal),
                       hint="the failures are in the journal; fix the cause and pass --force to start over")
    run_info = {"generator": "wbm-gen demos", "version": __version__, "config": config, "attempted": total,
                "episodes": total - len(result.failures), "failures": [f.to_dict() for f in result.failures],
                "overlaps_allowed": [{"task": o.task, "holdout": o.holdout, "sha256": o.sha256} for o in found]}
    result.written = write_dataset(out, _journal_episodes(journal, refs, episodes_per_task), fps=fps, cameras=cams,
                                   size=size, robot_type=robot_type, run_info=run_info, force=True)
    shutil.rmtree(journal, ignore_errors=True)
    result.seconds = time.perf_counter() - t0
    return result


def _complete_run(out: Path) -> dict[str, Any] | None:
    """The ``meta/wbm_gen/run.json`` of a complete dataset at ``out``, or None."""
    p = out / WBM_RUN_PATH
    try:
        return json.loads(p.read_text("utf-8")) if p.is_file() else None
    except (OSError, ValueError):
        return None


def _check_journal(journal: Path, config: dict[str, Any]) -> None:
    recorded = _read_json(journal / "run.json")
    if not isinstance(recorded, dict) or recorded.get("format") != JOURNAL_FORMAT:
        raise LoadError(f"not a {JOURNAL_FORMAT} file", file=str(journal / "run.json"),
                        hint="pass --force to start over")
    old = recorded.get("config") or {}
    differ = sorted(k for k in set(old) | set(config) if old.get(k) != config.get(k))
    if differ:
        raise UsageError(f"cannot resume: the interrupted run had other {', '.join(differ)}", file=str(journal),
                         hint="repeat the interrupted command with --resume, or pass --force to start over")


def _record(journal: Path, ep: Episode, cameras: tuple[str, ...], size: int) -> None:
    """Journal one finished episode (atomically): its arrays if it succeeded and can be written, else why not."""
    ref = TaskRef(ep.task_key, ep.tier)
    ok, failed = _entry(journal, ref, ep.task_episode)
    problems = ep.problems(cameras, size) if ep.success else []
    if ep.success and not problems:
        write_atomic(ok, ep.to_bytes(), force=True)
        return
    detail = ep.detail or "the episode did not succeed"
    if problems:
        detail = "the producer returned an episode that cannot be written: " + "; ".join(problems)
    write_atomic(failed, dump_json(Failure(ep.task_key, ep.task_episode, int(ep.seed or 0), detail).to_dict()),
                 force=True)


def _journal_failures(journal: Path, refs: TaskSet, k: int) -> list[Failure]:
    out = []
    for ref in refs:
        for i in range(k):
            failed = _entry(journal, ref, i)[1]
            if failed.exists():
                out.append(Failure(**_read_json(failed)))
    return out


def _journal_episodes(journal: Path, refs: TaskSet, k: int):
    """The journal's successful episodes in job order (tasks as given, then episode 0..k-1)."""
    for ref in refs:
        for i in range(k):
            ok = _entry(journal, ref, i)[0]
            if ok.exists():
                try:
                    yield Episode.from_bytes(ok.read_bytes())
                except (ValueError, KeyError, OSError) as exc:
                    raise LoadError(f"a corrupt journal entry ({exc})", file=str(ok),
                                    hint="delete it and pass --resume to run that episode again") from None
