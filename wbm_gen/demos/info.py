"""Read a demonstration dataset back: what it holds, and whether every file agrees with ``meta/info.json``.

The checks are those a LeRobot loader relies on: row counts against ``total_frames`` / ``total_episodes`` /
``total_tasks``, feature columns of the declared dtype and shape, ``index`` 0..N-1 without a gap, each
episode's ``frame_index`` 0..length-1 with ``timestamp = frame_index / fps``, the episodes table's
``dataset_from_index`` / ``dataset_to_index`` and video timestamps against the frames, ``task_index`` inside
``meta/tasks.parquet``, every video's frame count and size, and ``meta/stats.json`` covering every feature.
A finding names the file and the numbers that disagree.
"""

from __future__ import annotations

import json
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..model.errors import LoadError, UsageError
from .lerobot import CODEBASE_VERSION, DEFAULT_FEATURES, EPISODES_PATH, TASKS_PATH, WBM_EPISODES_PATH, WBM_RUN_PATH

#: Timestamps may differ from frame_index / fps by this much (lerobot's default ``tolerance_s``).
TOLERANCE_S = 1e-4


@dataclass
class DemosInfo:
    """A dataset's summary and the disagreements found in it.

    Attributes:
        root: The dataset folder.
        episodes: ``total_episodes``.
        frames: ``total_frames``.
        fps: Frames per second.
        cameras: Video features.
        tasks_per_tier: Tier (``None``: untiered) -> distinct tasks with episodes.
        episodes_per_tier: Tier -> episodes.
        attempted: Episodes the producer ran (from ``meta/wbm_gen/run.json``), or None.
        run_seed: The run's ``--seed`` (from ``meta/wbm_gen/run.json``), or None.
        seeds: Per episode, in order: ``episode_index``, ``task`` (key), ``task_episode`` (which episode of
            the task) and ``seed`` (:func:`wbm_gen.runtime.seeds.episode_seed`), from
            ``meta/wbm_gen/episodes.jsonl``; ``wbm-gen eval TASK --seed <run_seed>`` replays episode
            ``task_episode`` of a task.
        findings: ``file: what disagrees``, one a line.
    """

    root: Path
    episodes: int = 0
    frames: int = 0
    fps: int = 0
    cameras: list[str] = field(default_factory=list)
    tasks_per_tier: dict[Any, int] = field(default_factory=dict)
    episodes_per_tier: dict[Any, int] = field(default_factory=dict)
    attempted: int | None = None
    run_seed: int | None = None
    seeds: list[dict[str, Any]] = field(default_factory=list)
    findings: list[str] = field(default_factory=list)

    @property
    def success_rate(self) -> float | None:
        """Successful episodes over those run, when the run is recorded."""
        return self.episodes / self.attempted if self.attempted else None

    def to_dict(self) -> dict[str, Any]:
        return {"root": str(self.root), "episodes": self.episodes, "frames": self.frames, "fps": self.fps,
                "cameras": self.cameras, "tasks_per_tier": {str(k): v for k, v in self.tasks_per_tier.items()},
                "episodes_per_tier": {str(k): v for k, v in self.episodes_per_tier.items()},
                "attempted": self.attempted, "success_rate": self.success_rate, "run_seed": self.run_seed,
                "seeds": self.seeds, "findings": self.findings}

    def render(self) -> str:
        """The text report: totals, one line per tier, one per episode (its task and seed), the findings."""
        rate = "not recorded" if self.success_rate is None else \
            f"{self.episodes} of {self.attempted} ({100 * self.success_rate:.1f}%)"
        lines = [f"{self.root}: {self.episodes} episodes, {self.frames} frames at {self.fps} fps, cameras: "
                 f"{', '.join(self.cameras) or 'none'}; episodes that succeeded: {rate}"]
        for tier in sorted(self.episodes_per_tier, key=lambda t: (t is None, t or 0)):
            lines.append(f"  tier {tier if tier is not None else '-'}: {self.tasks_per_tier.get(tier, 0)} tasks, "
                         f"{self.episodes_per_tier[tier]} episodes")
        if self.seeds:
            lines.append("  episode seeds" + ("" if self.run_seed is None else f" (run seed {self.run_seed})") + ":")
            lines += [f"    episode {e['episode_index']}: {e['task']} episode {e['task_episode']}, seed {e['seed']}"
                      for e in self.seeds]
        lines += self.findings
        lines.append("ok: every file agrees with meta/info.json" if not self.findings
                     else f"{len(self.findings)} finding{'s' if len(self.findings) > 1 else ''}")
        return "\n".join(lines)


def _runs(values: np.ndarray) -> list[tuple[Any, int, int]]:
    """(value, start, stop) of each run of equal values."""
    if len(values) == 0:
        return []
    cut = np.flatnonzero(values[1:] != values[:-1]) + 1
    starts, stops = np.concatenate(([0], cut)), np.concatenate((cut, [len(values)]))
    return [(values[a], int(a), int(b)) for a, b in zip(starts, stops)]


def _dtype(arrow_type) -> str:
    """The numpy name of an arrow type (``float32``, ``int64``), as ``meta/info.json`` spells dtypes."""
    try:
        return str(np.dtype(arrow_type.to_pandas_dtype()))
    except (NotImplementedError, TypeError):
        return str(arrow_type)


def demos_info(root: str | Path) -> DemosInfo:
    """Summarise the dataset at ``root`` and check every file against its ``meta/info.json``.

    Raises:
        UsageError: ``root`` is not a folder.
        LoadError: ``meta/info.json`` is missing or not JSON (nothing else can be checked without it).
    """
    import pyarrow.parquet as pq

    root = Path(root)
    if not root.is_dir():
        raise UsageError("is not a folder", file=str(root), hint="give the folder 'wbm-gen demos -o' wrote")
    info_path = root / "meta" / "info.json"
    try:
        info = json.loads(info_path.read_text("utf-8"))
    except FileNotFoundError:
        raise LoadError("missing: not a LeRobot dataset", file=str(info_path)) from None
    except (OSError, ValueError) as exc:
        raise LoadError(f"cannot read: {exc}", file=str(info_path)) from None
    out = DemosInfo(root, int(info.get("total_episodes", 0)), int(info.get("total_frames", 0)), int(info.get("fps", 0)))
    find = out.findings.append
    if info.get("codebase_version") != CODEBASE_VERSION:
        find(f"{info_path}: codebase_version is {info.get('codebase_version')!r}, not {CODEBASE_VERSION!r}")
    feats: dict[str, dict] = info.get("features") or {}
    out.cameras = [k for k, f in feats.items() if f.get("dtype") == "video"]
    fps = out.fps or 1

    def table(rel: str):
        p = root / rel
        try:
            return pq.read_table(p)
        except (OSError, ValueError) as exc:
            find(f"{p}: cannot read: {exc}")
            return None

    data_rel = info.get("data_path", "").format(chunk_index=0, file_index=0)
    data = table(data_rel)
    lengths: dict[int, int] = {}
    if data is not None:
        dp = root / data_rel
        if data.num_rows != out.frames:
            find(f"{dp}: {data.num_rows} rows, meta/info.json total_frames {out.frames}")
        for name, ft in feats.items():
            if ft.get("dtype") == "video":
                continue
            if name not in data.column_names:
                find(f"{dp}: no column {name!r} (a feature of meta/info.json)")
                continue
            col = data.column(name).combine_chunks()
            shape = list(ft.get("shape") or [])
            if shape == [1]:
                got_dtype, got_shape = _dtype(col.type), [1]
            else:
                got_dtype = _dtype(getattr(col.type, "value_type", col.type))
                got_shape = [getattr(col.type, "list_size", None) or
                             (int(np.unique([len(v) for v in col.to_pylist()]).max()) if len(col) else 0)]
            if got_dtype != ft.get("dtype") or got_shape != shape:
                find(f"{dp}: column {name!r} is {got_dtype} {got_shape}, meta/info.json says "
                     f"{ft.get('dtype')} {shape}")
        cols = {k: data.column(k).to_numpy() for k in DEFAULT_FEATURES if k in data.column_names}
        if len(cols) == len(DEFAULT_FEATURES):
            n = data.num_rows
            bad = np.flatnonzero(cols["index"] != np.arange(n))
            if len(bad):
                find(f"{dp}: index is not 0..{n - 1}: row {bad[0]} has index {cols['index'][bad[0]]}")
            runs = _runs(cols["episode_index"])
            for e, (ep, a, b) in enumerate(runs):
                if int(ep) != e:
                    find(f"{dp}: rows {a}-{b - 1} are episode {ep}, expected episode {e} (episodes contiguous, "
                         "in order)")
                    break
                lengths[e] = b - a
                fi = cols["frame_index"][a:b]
                if not np.array_equal(fi, np.arange(b - a)):
                    k = int(np.flatnonzero(fi != np.arange(b - a))[0])
                    find(f"{dp}: episode {e} frame {k} (row {a + k}) has frame_index {fi[k]}")
                ts = cols["timestamp"][a:b].astype(np.float64)
                err = np.abs(ts - np.arange(b - a) / fps)
                if len(err) and err.max() > TOLERANCE_S:
                    k = int(err.argmax())
                    find(f"{dp}: episode {e} frame {k} has timestamp {ts[k]:.6f} s, frame_index / fps = "
                         f"{k / fps:.6f} s")
            if len(runs) != out.episodes:
                find(f"{dp}: {len(runs)} episodes, meta/info.json total_episodes {out.episodes}")
            task_max = int(cols["task_index"].max()) if n else -1
            if task_max >= int(info.get("total_tasks", 0)):
                find(f"{dp}: task_index {task_max}, but meta/info.json total_tasks {info.get('total_tasks')}")
    tasks = table(TASKS_PATH)
    if tasks is not None:
        tp = root / TASKS_PATH
        if tasks.num_rows != int(info.get("total_tasks", -1)):
            find(f"{tp}: {tasks.num_rows} tasks, meta/info.json total_tasks {info.get('total_tasks')}")
        meta = json.loads((tasks.schema.metadata or {}).get(b"pandas", b"{}"))
        if meta.get("index_columns") != ["task"]:
            find(f"{tp}: no pandas index 'task' in the schema metadata (lerobot reads the tasks by it)")
        if "task_index" in tasks.column_names and \
                not np.array_equal(np.sort(tasks.column("task_index").to_numpy()), np.arange(tasks.num_rows)):
            find(f"{tp}: task_index is not 0..{tasks.num_rows - 1}")
    episodes = table(EPISODES_PATH)
    if episodes is not None:
        ep_path = root / EPISODES_PATH
        rows = episodes.to_pylist()
        if len(rows) != out.episodes:
            find(f"{ep_path}: {len(rows)} rows, meta/info.json total_episodes {out.episodes}")
        start = 0
        for r in rows:
            e, n = r.get("episode_index"), r.get("length")
            if lengths and lengths.get(e) != n:
                find(f"{ep_path}: episode {e} has length {n}, {data_rel} holds {lengths.get(e, 0)} frames of it")
            if (r.get("dataset_from_index"), r.get("dataset_to_index")) != (start, start + (n or 0)):
                find(f"{ep_path}: episode {e} spans {r.get('dataset_from_index')}..{r.get('dataset_to_index')}, "
                     f"expected {start}..{start + (n or 0)}")
            for cam in out.cameras:
                lo, hi = r.get(f"videos/{cam}/from_timestamp"), r.get(f"videos/{cam}/to_timestamp")
                want = (start / fps, (start + (n or 0)) / fps)
                if lo is None or hi is None or abs(lo - want[0]) > TOLERANCE_S or abs(hi - want[1]) > TOLERANCE_S:
                    find(f"{ep_path}: episode {e} {cam} runs {lo}..{hi} s, its frames {want[0]:.6f}..{want[1]:.6f} s")
            start += n or 0
    for cam in out.cameras:
        _check_video(root, info, cam, feats[cam], out.frames, find)
    stats_path = root / "meta" / "stats.json"
    try:
        stats = json.loads(stats_path.read_text("utf-8"))
        missing = [k for k in feats if k not in stats]
        if missing:
            find(f"{stats_path}: no stats for {', '.join(missing)}")
    except (OSError, ValueError) as exc:
        find(f"{stats_path}: cannot read: {exc}")
    _wbm_meta(root, out, find)
    return out


def _check_video(root: Path, info: dict, cam: str, ft: dict, frames: int, find) -> None:
    import av

    p = root / str(info.get("video_path", "")).format(video_key=cam, chunk_index=0, file_index=0)
    try:
        with av.open(str(p)) as c:
            s = c.streams.video[0]
            # one packet per frame for these encoders; demuxing is cheap where decoding is not
            n = sum(1 for pk in c.demux(s) if pk.size)
            h, w = s.height, s.width
    except (OSError, av.error.FFmpegError, IndexError) as exc:
        find(f"{p}: cannot read: {exc}")
        return
    if n != frames:
        find(f"{p}: {n} frames, meta/info.json total_frames {frames}")
    shape = list(ft.get("shape") or [])
    if shape[:2] != [h, w]:
        find(f"{p}: {h}x{w} px, meta/info.json says {shape[:2]}")


def _wbm_meta(root: Path, out: DemosInfo, find) -> None:
    p = root / WBM_EPISODES_PATH
    if not p.is_file():
        return  # a LeRobot dataset not made by wbm-gen: no tiers to tell
    tiers: Counter = Counter()
    tasks: dict[Any, set] = {}
    lines = [ln for ln in p.read_text("utf-8").splitlines() if ln.strip()]
    for ln in lines:
        rec = json.loads(ln)
        tiers[rec.get("tier")] += 1
        tasks.setdefault(rec.get("tier"), set()).add(rec.get("task_key"))
        out.seeds.append({"episode_index": rec.get("episode_index"), "task": rec.get("task_key"),
                          "task_episode": rec.get("task_episode"), "seed": rec.get("seed")})
    if len(lines) != out.episodes:
        find(f"{p}: {len(lines)} episodes, meta/info.json total_episodes {out.episodes}")
    out.episodes_per_tier = dict(tiers)
    out.tasks_per_tier = {t: len(v) for t, v in tasks.items()}
    run = root / WBM_RUN_PATH
    if run.is_file():
        made = json.loads(run.read_text("utf-8"))
        out.attempted = made.get("attempted")
        out.run_seed = (made.get("config") or {}).get("seed")
