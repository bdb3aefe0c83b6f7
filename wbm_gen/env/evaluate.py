"""Evaluate a policy on a task set: episodes on :class:`~.assembly.AssemblyEnv`, final states, step logs, scores.

Per task and episode ``k`` (``episodes_per_task`` K), the environment is reset with the seed
:func:`wbm_gen.runtime.seeds.episode_seed` ``(seed, key, k)`` and :func:`~.assembly.reset_options`, the
policy is reset with the task spec (:meth:`~.assembly.AssemblyEnv.task_spec`, plus ``episode_seed``; never the
env's ``info``) and acts on the observations (float32 actions, the action space's dtype) until the episode
terminates (a settled success), is truncated (the tier's step budget) or the policy says it is ``done``
(:func:`.rollout.rollout`: a success still settling then is stepped on until it settles or fails). Episode ``k`` of a task with ``--seed S`` is episode ``k`` of ``wbm-gen demos --seed
S``: the scripted policy takes the same actions and leaves the same final state. The state at the end is
scored with the scorer (:func:`wbm_gen.scoring.score_task`) and, with ``out_dir``, written as
``<key>.final.yaml`` (the scorer's format: ``wbm-gen score`` reads it), ``<key>.run.json`` (the episode
record and its step log) and with ``video`` ``<key>.mp4`` (the agent view at 20 fps), under
``out_dir/episode_<k>/`` when K > 1.

The rules are ``wbm-gen run``'s: ``--seed S`` jitters each episode's pick layout (as ``run --seed`` does,
with the episode's seed; none without ``--seed``) and seeds every draw (perception noise, the random
policy); outputs are refused before anything runs unless ``force``; each episode's files are written as
one atomic unit; one evaluation at a time writes into a folder (``.wbm-gen.lock``,
:class:`wbm_gen.runtime.lock.OutputLock`); episodes run in ``workers`` spawned processes, records in task
order.
"""

from __future__ import annotations

import dataclasses
import io
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

from ..model.errors import UsageError, WbmError
from ..model.io import dump_json, refuse_overwrite, write_atomic_many
from ..model.taskset import TaskSet, load_taskset
from ..runtime.lock import OutputLock
from ..runtime.pool import check_backend, completed_jobs
from ..runtime.seeds import episode_seed
from .assembly import OBS_MODES, AssemblyEnv, reset_options
from .policies import policy_name, resolve_policy
from .rollout import reset_policy, rollout

RAN, ERROR = "ran", "error"
#: Video frame rate: the control rate, one frame per step.
VIDEO_FPS = 20


@dataclass
class EpisodeRecord:
    """One episode of a policy on a task.

    Attributes:
        task: Task key (``tierN/task_NNN``); ``name`` adds ``episode_<k>/`` when a task has several episodes.
        tier: Tier number, or None.
        path: The ground-truth task file.
        episode: Episode index (0-based).
        name: How outputs and the score name this episode.
        status: ``ran`` | ``error`` (the task could not be laid out, or the policy raised).
        policy: The policy's name.
        obs_mode: ``state`` | ``rgb``.
        seed: The environment's reset seed.
        steps: Actions taken.
        reward: Sum of the rewards.
        terminated / truncated: How the episode ended (``policy_done``: the policy said it was done).
        sim_s / wall_s: Simulated and wall time of the episode (s).
        planning_s: The policy's planning time (s), if it reports one (``planning_s`` attribute).
        task_score: The scorer's ``TaskScore`` of the end state (``score``: as a dict).
        events: The controller's and the monitor's events (see :mod:`.assembly`).
        final_state / record / video: Files written.
        error: What went wrong, for ``error``.
        log: Per step: ``step``, ``action``, ``reward``, ``bricks_placed`` and ``events`` when there were any.
    """

    task: str
    tier: int | None
    path: str
    episode: int
    name: str
    status: str = ERROR
    policy: str = ""
    obs_mode: str = "state"
    seed: int = 0
    steps: int = 0
    reward: float = 0.0
    terminated: bool = False
    truncated: bool = False
    policy_done: bool = False
    sim_s: float = 0.0
    wall_s: float = 0.0
    planning_s: float | None = None
    task_score: Any = None
    events: list[dict[str, Any]] = field(default_factory=list)
    final_state: str | None = None
    record: str | None = None
    video: str | None = None
    error: str | None = None
    log: list[dict[str, Any]] = field(default_factory=list, repr=False)

    @property
    def score(self) -> dict[str, Any] | None:
        return None if self.task_score is None else self.task_score.to_dict()

    @property
    def success(self) -> bool:
        return bool(self.task_score is not None and self.task_score.success)

    def to_dict(self, log: bool = False) -> dict[str, Any]:
        d = {k: getattr(self, k) for k in ("task", "tier", "path", "episode", "name", "status", "policy", "obs_mode",
                                           "seed", "steps", "terminated", "truncated", "policy_done", "score",
                                           "events", "final_state", "record", "video", "error")}
        d.update(reward=round(self.reward, 6), sim_s=round(self.sim_s, 3), wall_s=round(self.wall_s, 3),
                 planning_s=None if self.planning_s is None else round(self.planning_s, 6))
        if log:
            d["log"] = self.log
        return d


def _outputs(out_dir: Path, name: str, video: bool) -> list[Path]:
    return [out_dir / (name + s) for s in (".final.yaml", ".run.json") + ((".mp4",) if video else ())]


def mp4_bytes(frames: Sequence[np.ndarray], fps: int = VIDEO_FPS) -> bytes:
    """H.264 mp4 (yuv420p) of RGB uint8 frames, encoded with PyAV in memory."""
    import av

    buf = io.BytesIO()
    h, w = frames[0].shape[:2]
    with av.open(buf, mode="w", format="mp4") as box:
        stream = box.add_stream("libx264", rate=fps)
        # yuv420p needs even sizes: the last odd row / column is dropped
        stream.width, stream.height, stream.pix_fmt = w - w % 2, h - h % 2, "yuv420p"
        for f in frames:
            frame = av.VideoFrame.from_ndarray(np.ascontiguousarray(f[: h - h % 2, : w - w % 2]), format="rgb24")
            for packet in stream.encode(frame):
                box.mux(packet)
        for packet in stream.encode():
            box.mux(packet)
    return buf.getvalue()


_POLICIES: dict[Any, Any] = {}


def _policy(spec: Any, seed: int | None, assumed=None):
    """The policy of ``spec`` for this process (made once: a learned policy loads its weights once)."""
    assumed = None if assumed is None else tuple(assumed)
    k = (spec if isinstance(spec, str) else id(spec), assumed)
    if k not in _POLICIES:
        _POLICIES[k] = resolve_policy(spec, seed=seed, assumed=assumed)
    return _POLICIES[k]


def run_episode(job: dict[str, Any]) -> EpisodeRecord:
    """One episode (``job``: key, tier, path, episode, name, policy, seed, obs_mode, options of the env and
    outputs); every failure the user can cause comes back as an ``error`` record."""
    t0 = time.perf_counter()
    rec = EpisodeRecord(job["key"], job["tier"], job["path"], job["episode"], job["name"], policy=job["policy_name"],
                        obs_mode=job["obs_mode"], seed=episode_seed(job["seed"], job["key"], job["episode"]))
    env = policy = None
    try:
        policy = _policy(job["policy"], job["seed"], job.get("assumed"))
        env = AssemblyEnv(task=job["path"], obs_mode=job["obs_mode"], image_size=job["image_size"],
                          max_steps=job["max_steps"], perception=job["perception"], render_mode="rgb_array")
        obs, _ = env.reset(seed=rec.seed, options=reset_options(rec.seed, jitter=job["seed"] is not None))
        frames = [env.render()] if job["video"] else []
        reset_policy(env, policy, rec.seed)  # the task spec: the policy never sees info (the simulator's truth)

        def log(_seen, action, reward, info) -> None:
            rec.steps += 1
            rec.reward += reward
            row = {"step": rec.steps, "action": [round(float(v), 6) for v in action.reshape(-1)],
                   "reward": reward, "bricks_placed": info["bricks_placed"]}
            if info["events"]:
                row["events"] = info["events"]
                rec.events += info["events"]
            rec.log.append(row)
            if job["video"]:
                frames.append(env.render())

        end = rollout(env, policy, obs, log)
        rec.terminated, rec.truncated, rec.policy_done = end.terminated, end.truncated, end.policy_done
        rec.planning_s = getattr(policy, "planning_s", None)
        rec.sim_s = env.episode.time
        rec.wall_s = time.perf_counter() - t0
        final = env.final_state(f"wbm-gen eval (policy {rec.policy}, {rec.obs_mode} observations, Franka Panda)",
                                wall_s=rec.wall_s, planning_s=rec.planning_s)
        from ..scoring import score_task

        rec.task_score = score_task(env.entries[0].task(env.profile), final, env.profile, task=rec.name,
                                    tier=rec.tier)
        rec.status = RAN
        if job["out_dir"] is not None:
            _write(rec, final, frames, Path(job["out_dir"]), job["force"])
    except WbmError as exc:
        rec.status, rec.error = ERROR, str(exc)
    except Exception as exc:  # noqa: BLE001 - a third-party policy's own failure is that episode's result
        rec.status, rec.error = ERROR, f"the policy failed: {type(exc).__name__}: {exc}"
    finally:
        close = getattr(policy, "close", None)
        if callable(close):
            close()
        if env is not None:
            env.close()
    rec.wall_s = rec.wall_s or time.perf_counter() - t0
    return rec


def _write(rec: EpisodeRecord, final, frames: list[np.ndarray], out: Path, force: bool) -> None:
    fpath, jpath, *vid = _outputs(out, rec.name, bool(frames))
    rec.final_state, rec.record = str(fpath), str(jpath)
    rec.task_score = dataclasses.replace(rec.task_score, final_state=str(fpath))
    files: list[tuple[Path, str | bytes]] = [(fpath, final.dumps())]
    if frames:
        rec.video = str(vid[0])
        files.append((vid[0], mp4_bytes(frames)))
    files.append((jpath, dump_json(rec.to_dict(log=True))))
    try:  # one unit: a final state never lies on disk without its record (or the reverse)
        write_atomic_many(files, force=force)
    except WbmError as exc:
        rec.status, rec.error, rec.final_state, rec.record, rec.video = ERROR, f"outputs not written: {exc}", None, \
            None, None


def evaluate(paths: Any, policy: Any = "scripted", *, episodes_per_task: int = 1, obs_mode: str = "state",
             workers: int = 1, out_dir: str | Path | None = None, video: bool = False, seed: int | None = None,
             force: bool = False, progress: Callable[[int, int], None] | None = None, image_size: int = 128,
             max_steps: int | None = None, perception: Any = "oracle", backend: str = "local",
             ray_address: str | None = None, assumed=None) -> list[EpisodeRecord]:
    """Run ``policy`` on every task of ``paths`` for ``episodes_per_task`` episodes each, and score them.

    Args:
        paths: Task files, folders, release roots or globs, or a :class:`~wbm_gen.model.TaskSet`.
        policy: ``scripted`` | ``random`` | ``module:attr`` | a policy object or callable (see :mod:`.policies`;
            an object given in code needs ``workers=1``).
        episodes_per_task: Episodes per task (K).
        obs_mode: ``state`` | ``rgb``.
        workers: Processes (spawned; each makes its own policy once).
        out_dir: Where the final states, records and videos go (None: nothing is written).
        video: Also write ``<key>.mp4`` of the agent view (needs ``out_dir``; renders every step).
        seed: The run seed: every episode's draws and pick-layout jitter come from its
            :func:`~wbm_gen.runtime.seeds.episode_seed` (None: no jitter, seed 0 for the draws).
        force: Overwrite existing outputs.
        progress: Called with (done, total) after each episode.
        image_size: Camera image size (rgb mode, video).
        max_steps: Step budget per episode (default: the tier's).
        perception: As for :func:`wbm_gen.sim.run.runner.run_task` (a kind or a
            :class:`~wbm_gen.sim.sensors.perception.PerceptionSpec`).
        backend, ray_address: ``local`` processes or ``ray`` (one Ray task per episode;
            :mod:`wbm_gen.runtime.pool`).
        assumed: The scripted policy's assumed perception errors (an
            :class:`~wbm_gen.sim.sensors.perception.AssumedNoise`; default: ``executor.assumed_pose_bias`` and
            ``assumed_pose_jitter``; never the perception's true ones).

    Returns:
        One record per episode, in task order then episode order.

    Raises:
        UsageError: bad arguments, a policy that cannot be loaded, paths that hold no task.
        OutputExistsError: an output exists and ``force`` is False (before anything runs).
    """
    from ..sim.sensors.perception import perception_spec

    if not (isinstance(episodes_per_task, int) and episodes_per_task >= 1):
        raise UsageError(f"episodes per task must be an integer >= 1, got {episodes_per_task!r}")
    if not (isinstance(workers, int) and workers >= 1):
        raise UsageError(f"workers must be at least 1, got {workers!r}")
    if obs_mode not in OBS_MODES:
        raise UsageError(f"observation mode must be one of {', '.join(OBS_MODES)}, not {obs_mode!r}")
    if video and out_dir is None:
        raise UsageError("--video writes an mp4 per episode next to its final state: give -o DIR (out_dir=)")
    check_backend(backend, workers, ray_address)
    if (workers > 1 or backend != "local") and not isinstance(policy, str):
        raise UsageError("a policy object given in code runs in this process only: use workers=1, or name it "
                         "as module:attribute")
    if policy == "scripted" and obs_mode != "state":
        raise UsageError("the scripted policy plans from perceived brick poses, which only state observations "
                         "carry: use --obs state (obs_mode='state')")
    spec = perception_spec(perception)
    _policy(policy, seed, assumed)  # a policy that does not load is one usage error, before anything runs
    tasks = paths if isinstance(paths, TaskSet) else load_taskset(paths)
    multi = episodes_per_task > 1
    jobs = []
    for t in tasks:
        for k in range(episodes_per_task):
            name = f"episode_{k}/{t.key}" if multi else t.key
            jobs.append({"key": t.key, "tier": t.tier, "path": str(t.path), "episode": k, "name": name,
                         "policy": policy, "policy_name": policy_name(policy), "seed": seed, "obs_mode": obs_mode,
                         "image_size": image_size, "max_steps": max_steps,
                         "perception": spec, "video": video, "assumed": None if assumed is None else tuple(assumed),
                         "out_dir": None if out_dir is None else str(out_dir), "force": force})
    if out_dir is None:
        return _run_jobs(jobs, workers, progress, backend, ray_address)
    if not force:
        for j in jobs:
            for p in _outputs(Path(out_dir), j["name"], video):
                refuse_overwrite(p)
    with OutputLock(Path(out_dir)) as lock:
        out = _run_jobs(jobs, workers, progress, backend, ray_address)
        lock.wrote = any(r.final_state for r in out)
    return out


def _run_jobs(jobs: list[dict[str, Any]], workers: int, progress, backend: str = "local",
              ray_address: str | None = None) -> list[EpisodeRecord]:
    out: list[EpisodeRecord | None] = [None] * len(jobs)
    # big tasks first, so the last worker is not left alone with a 12-brick task
    order = sorted(range(len(jobs)), key=lambda k: -Path(jobs[k]["path"]).stat().st_size)
    parallel = workers > 1 or backend != "local"
    for n, (k, rec) in enumerate(completed_jobs(run_episode, jobs, backend=backend, workers=workers,
                                                ray_address=ray_address, order=order if parallel else None), 1):
        out[k] = rec
        if progress:
            progress(n, len(jobs))
    return [r for r in out if r is not None]


def results(records: Sequence[EpisodeRecord]):
    """The scorer's :class:`~wbm_gen.model.final_state.Results` of the episodes that ran (per tier, Overall)."""
    from ..model.profile import load_profile
    from ..scoring import load_tolerances, results_of

    return results_of([r.task_score for r in records if r.status == RAN and r.task_score is not None],
                      load_profile(), load_tolerances())


def render_report(records: Sequence[EpisodeRecord], fmt: str = "text") -> str:
    """The scorer's per-tier table (Table 2 layout) of the episodes, then one line per episode that erred."""
    from ..scoring import render

    text = render(results(records), fmt)
    if fmt == "json":
        import json

        data = json.loads(text)
        data["episodes"] = [r.to_dict() for r in records]
        return json.dumps(data, indent=2)
    notes = [f"{r.name}: error: {r.error}" for r in records if r.status == ERROR]
    ended = {"terminated": sum(r.terminated for r in records), "truncated": sum(r.truncated for r in records),
             "policy done": sum(r.policy_done and not r.terminated for r in records)}
    lines = [text.rstrip("\n"), "", f"episodes: {len(records)} ({', '.join(f'{v} {k}' for k, v in ended.items())}); "
             f"steps {sum(r.steps for r in records)}, sim {sum(r.sim_s for r in records):.1f} s, "
             f"wall {sum(r.wall_s for r in records):.1f} s"]
    return "\n".join(lines + notes)
