"""Write episodes as a LeRobot v3.0 dataset with pyarrow and av directly (lerobot itself is not a dependency).

The layout is lerobot 0.6.1's (``lerobot/datasets/utils.py``, ``dataset_metadata.py``), everything in chunk 0,
file 0 (one data file, one episodes file, one video per camera; lerobot opens new files past 100 MB of
parquet or 200 MB of video, which these datasets reach only beyond ~10^5 frames)::

    meta/info.json                                       codebase_version v3.0, fps, features, totals, paths
    meta/tasks.parquet                                   task_index, indexed by the task string (pandas index metadata)
    meta/episodes/chunk-000/file-000.parquet             one row per episode: indices, timestamps, per-episode stats
    meta/stats.json                                      the stats over all frames
    meta/wbm_gen/episodes.jsonl                          per episode: task key, tier, task file sha256, seed, plan,
                                                         final state (scripted)
    meta/wbm_gen/run.json                                how the dataset was made, and the episodes that failed
    data/chunk-000/file-000.parquet                      one row per frame, one row group per episode
    videos/observation.images.<camera>/chunk-000/file-000.mp4   the episodes' frames back to back

Videos use lerobot's default encoder, AV1 through ``libsvtav1`` (yuv420p, GOP 2, CRF 30, preset 12), which the
``av`` wheel ships; where an ``av`` build lacks it, H.264 (``libx264``), else MPEG-4 Part 2, both of which
lerobot's pyav decoder reads. ``info.json`` names the codec used and why (``wbm_gen.codec_reason`` in the
video feature's ``info``). Frame ``k`` of a video is presented at ``k / fps`` s, so an episode's frames run
from ``dataset_from_index / fps`` to ``dataset_to_index / fps``.

The parquet files depend only on the episodes and their order (no time stamps, no paths, snappy
compression): the same episodes give the same bytes. The dataset is assembled in a hidden folder beside
``out_dir`` and renamed into place, so a reader sees the whole dataset or none.
"""

from __future__ import annotations

import json
import os
import shutil
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any, Iterable

import numpy as np

from ..model.errors import LoadError, OutputExistsError, UsageError
from ..model.io import dump_json, os_reason, sigint_deferred
from .episode import ACTION_NAMES, Episode

CODEBASE_VERSION = "v3.0"
ROBOT_TYPE = "franka_panda"
CHUNKS_SIZE = 1000
DATA_FILES_SIZE_IN_MB = 100
VIDEO_FILES_SIZE_IN_MB = 200
DATA_PATH = "data/chunk-{chunk_index:03d}/file-{file_index:03d}.parquet"
VIDEO_PATH = "videos/{video_key}/chunk-{chunk_index:03d}/file-{file_index:03d}.mp4"
EPISODES_PATH = "meta/episodes/chunk-000/file-000.parquet"
TASKS_PATH = "meta/tasks.parquet"
WBM_EPISODES_PATH = "meta/wbm_gen/episodes.jsonl"
WBM_RUN_PATH = "meta/wbm_gen/run.json"
#: The per-frame bookkeeping columns every LeRobot frame row has (lerobot's DEFAULT_FEATURES).
DEFAULT_FEATURES = {"timestamp": "float32", "frame_index": "int64", "episode_index": "int64", "index": "int64",
                    "task_index": "int64"}
#: lerobot 0.6.1's VideoEncoderConfig defaults.
PIX_FMT, GOP, CRF, SVT_PRESET = "yuv420p", 2, 30, 12


def image_key(camera: str) -> str:
    """The feature (and video folder) name of a camera: ``observation.images.<camera>``."""
    return f"observation.images.{camera}"


def choose_codec() -> tuple[str, str, dict[str, str]]:
    """The encoder to use, why, and its options: lerobot's default ``libsvtav1`` when this ``av`` has it."""
    import av

    have = av.codecs_available
    if "libsvtav1" in have:
        return ("libsvtav1", "lerobot 0.6.1's default encoder (AV1 via libsvtav1), shipped in this av build",
                {"g": str(GOP), "crf": str(CRF), "preset": str(SVT_PRESET), "svtav1-params": "fast-decode=0"})
    for name in ("libx264", "h264"):
        if name in have:
            return (name, "this av build lacks libsvtav1 (lerobot's default); H.264 is the fallback lerobot also "
                          "decodes", {"g": str(GOP), "crf": str(CRF)})
    return ("mpeg4", "this av build lacks libsvtav1 and H.264; MPEG-4 Part 2 is the encoder every FFmpeg build has",
            {"g": str(GOP)})


@dataclass
class _Stats:
    """Running min / max / mean / variance of one feature, per component (pooled over episodes)."""

    count: int = 0
    mean: np.ndarray | None = None
    m2: np.ndarray | None = None
    lo: np.ndarray | None = None
    hi: np.ndarray | None = None

    def add(self, ep: dict[str, np.ndarray]) -> None:
        n = int(ep["count"][0])
        mean, var = ep["mean"].astype(np.float64), ep["std"].astype(np.float64) ** 2
        if self.count == 0:
            self.count, self.mean, self.m2, self.lo, self.hi = n, mean, var * n, ep["min"], ep["max"]
            return
        total = self.count + n
        delta = mean - self.mean
        # Chan et al.'s pooled update: exact for any split of the frames into episodes
        self.m2 = self.m2 + var * n + delta ** 2 * self.count * n / total
        self.mean = self.mean + delta * n / total
        self.count, self.lo, self.hi = total, np.minimum(self.lo, ep["min"]), np.maximum(self.hi, ep["max"])

    def to_dict(self) -> dict[str, list]:
        return {"min": self.lo.tolist(), "max": self.hi.tolist(), "mean": self.mean.tolist(),
                "std": np.sqrt(self.m2 / self.count).tolist(), "count": [self.count]}


def feature_stats(values: np.ndarray, image: bool = False) -> dict[str, np.ndarray]:
    """min, max, mean, std (population) and count of one feature over an episode's frames.

    Vectors (T, D) give arrays of D; images (T, H, W, 3) uint8 give per-channel arrays of shape (3, 1, 1)
    on the 0-1 scale, as lerobot's ``compute_episode_stats`` does; scalars (T,) give arrays of 1.
    """
    if image:
        x = values.reshape(-1, values.shape[-1]).astype(np.float64) / 255.0
        shape = (values.shape[-1], 1, 1)
    else:
        x = values.reshape(values.shape[0], -1).astype(np.float64)
        shape = (x.shape[1],)
    return {"min": x.min(axis=0).reshape(shape), "max": x.max(axis=0).reshape(shape),
            "mean": x.mean(axis=0).reshape(shape), "std": x.std(axis=0).reshape(shape),
            "count": np.array([values.shape[0]], dtype=np.int64)}


@dataclass
class WrittenDataset:
    """What :func:`write_dataset` wrote.

    Attributes:
        root: The dataset folder.
        episodes: Episodes written.
        frames: Frames written.
        tasks: Distinct instruction strings.
        codec: The video encoder used (None for a state-only dataset).
        files: The files written, relative to ``root``.
    """

    root: Path
    episodes: int = 0
    frames: int = 0
    tasks: int = 0
    codec: str | None = None
    files: list[str] = field(default_factory=list)


def _features(state_names: tuple[str, ...], cameras: tuple[str, ...], size: int, fps: int,
              codec: str | None, reason: str, options: dict[str, str]) -> dict[str, Any]:
    feats: dict[str, Any] = {
        "observation.state": {"dtype": "float32", "shape": [len(state_names)], "names": list(state_names)},
        "action": {"dtype": "float32", "shape": [len(ACTION_NAMES)], "names": list(ACTION_NAMES)}}
    canonical = {"libsvtav1": "av1", "libx264": "h264", "h264": "h264", "mpeg4": "mpeg4"}
    for cam in cameras:
        info = {"video.height": size, "video.width": size, "video.codec": canonical.get(codec or "", codec),
                "video.pix_fmt": PIX_FMT, "video.fps": fps, "video.channels": 3, "has_audio": False,
                "is_depth_map": False, "video.g": GOP, "video.crf": CRF if "crf" in options else None,
                "wbm_gen.encoder": codec, "wbm_gen.codec_reason": reason}
        if codec == "libsvtav1":
            info["video.preset"] = SVT_PRESET
            info["video.fast_decode"] = 0
        feats[image_key(cam)] = {"dtype": "video", "shape": [size, size, 3], "names": ["height", "width", "channels"],
                                 "info": info}
    for name, dtype in DEFAULT_FEATURES.items():
        feats[name] = {"dtype": dtype, "shape": [1], "names": None}
    return feats


def _tasks_table(tasks: list[str]):
    """``meta/tasks.parquet``'s table: what ``pandas.DataFrame({'task_index': ...}, index=Index(tasks, name='task'))
    .to_parquet()`` writes, index metadata included (lerobot reads it with pandas and needs the index)."""
    import pyarrow as pa

    pandas_meta = {"index_columns": ["task"],
                   "column_indexes": [{"name": None, "field_name": None, "pandas_type": "unicode",
                                       "numpy_type": "object", "metadata": {"encoding": "UTF-8"}}],
                   "columns": [{"name": "task_index", "field_name": "task_index", "pandas_type": "int64",
                                "numpy_type": "int64", "metadata": None},
                               {"name": "task", "field_name": "task", "pandas_type": "unicode",
                                "numpy_type": "object", "metadata": None}],
                   "attributes": {}, "creator": {"library": "pyarrow", "version": pa.__version__},
                   "pandas_version": "2.3.3"}
    schema = pa.schema([("task_index", pa.int64()), ("task", pa.string())],
                       metadata={b"pandas": json.dumps(pandas_meta).encode("utf-8")})
    return pa.table({"task_index": pa.array(range(len(tasks)), pa.int64()), "task": pa.array(tasks, pa.string())},
                    schema=schema)


class _VideoWriter:
    """One camera's mp4: frames appended episode after episode, frame k presented at k / fps."""

    def __init__(self, path: Path, fps: int, size: int, codec: str, options: dict[str, str]):
        import av

        # SVT-AV1 prints a banner of ~20 lines per stream to stderr unless told to log errors only
        os.environ.setdefault("SVT_LOG", "1")
        path.parent.mkdir(parents=True, exist_ok=True)
        self.container = av.open(str(path), "w", format="mp4")
        self.stream = self.container.add_stream(codec, rate=fps, options=options)
        self.stream.width = self.stream.height = size
        self.stream.pix_fmt = PIX_FMT
        self.time_base = Fraction(1, fps)
        self.frames = 0

    def add(self, frames: np.ndarray) -> None:
        import av

        for img in frames:
            frame = av.VideoFrame.from_ndarray(np.ascontiguousarray(img), format="rgb24")
            frame.pts, frame.time_base = self.frames, self.time_base
            self.frames += 1
            for packet in self.stream.encode(frame):
                self.container.mux(packet)

    def close(self) -> None:
        for packet in self.stream.encode():
            self.container.mux(packet)
        self.container.close()


def _stats_columns(stats: dict[str, dict[str, np.ndarray]]) -> dict[str, Any]:
    return {f"stats/{feat}/{k}": v.tolist() for feat, s in stats.items() for k, v in s.items()}


def write_dataset(out_dir: str | Path, episodes: Iterable[Episode], *, fps: int, cameras: tuple[str, ...] = (),
                  size: int = 128, robot_type: str = ROBOT_TYPE, run_info: dict[str, Any] | None = None,
                  force: bool = False) -> WrittenDataset:
    """Write ``episodes`` (in this order: episode 0, 1, ...) as a LeRobot v3.0 dataset at ``out_dir``.

    Episodes are read one at a time (only one is in memory). Each must pass :meth:`Episode.problems` for
    ``cameras`` and ``size`` and have the state names of the first.

    Args:
        out_dir: The dataset folder (created; it must not exist unless ``force``).
        episodes: The episodes to write, at least one.
        fps: Frames per second (LeRobot's ``fps``; frame k of an episode is at ``k / fps`` s).
        cameras: Camera names, one video each (empty: a state-only dataset).
        size: Image height and width.
        robot_type: ``info.json``'s ``robot_type``.
        run_info: Written as ``meta/wbm_gen/run.json`` (how the dataset was made), if given.
        force: Replace an existing ``out_dir`` (only once the new dataset is complete).

    Returns:
        What was written.

    Raises:
        OutputExistsError: ``out_dir`` exists and ``force`` is False.
        UsageError: ``out_dir`` is a file, an episode cannot be written (naming it and why), or there is none.
        LoadError: the disk refused a write.
    """
    out = Path(out_dir)
    if out.exists() or out.is_symlink():
        if not out.is_dir():
            raise UsageError("is not a folder; a dataset is a folder", file=str(out), hint="choose another -o")
        if not force:
            raise OutputExistsError("exists; not overwritten", file=str(out), hint="pass --force to replace it")
    staging = out.parent / f".{out.name}.writing-{os.getpid()}"
    try:
        if staging.exists():
            shutil.rmtree(staging)
        staging.mkdir(parents=True)
        written = _write_into(staging, episodes, fps=fps, cameras=tuple(cameras), size=size, robot_type=robot_type,
                              run_info=run_info)
        _replace_dir(staging, out)
    except OSError as exc:
        reason, hint = os_reason(exc)
        raise LoadError(f"cannot write the dataset: {reason}", file=str(exc.filename or out), hint=hint) from None
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)
    written.root = out
    return written


def _replace_dir(staging: Path, out: Path) -> None:
    """Rename ``staging`` to ``out``; an old ``out`` goes only after the new one is in place."""
    old = out.parent / f".{out.name}.old-{os.getpid()}"
    with sigint_deferred():
        if out.exists():
            os.replace(out, old)
        os.replace(staging, out)
    if old.exists():
        shutil.rmtree(old, ignore_errors=True)


def _write_into(root: Path, episodes: Iterable[Episode], *, fps: int, cameras: tuple[str, ...], size: int,
                robot_type: str, run_info: dict[str, Any] | None) -> WrittenDataset:
    import pyarrow as pa
    import pyarrow.parquet as pq

    codec, reason, options = choose_codec() if cameras else (None, "", {})
    result = WrittenDataset(root, codec=codec)
    tasks: dict[str, int] = {}
    rows: list[dict[str, Any]] = []
    wbm_lines: list[str] = []
    totals: dict[str, _Stats] = {}
    writer = None
    videos: dict[str, _VideoWriter] = {}
    state_names: tuple[str, ...] | None = None
    data_path = root / DATA_PATH.format(chunk_index=0, file_index=0)
    try:
        for ep in episodes:
            i = result.episodes
            bad = ep.problems(cameras, size)
            if state_names is not None and tuple(ep.state_names) != state_names:
                bad.append(f"state names {list(ep.state_names)} differ from episode 0's {list(state_names)}")
            if bad:
                raise UsageError(f"episode {i} ({ep.task_key or 'no task key'}) cannot be written: {'; '.join(bad)}")
            state_names = tuple(ep.state_names)
            n, start = ep.length, result.frames
            task_index = tasks.setdefault(ep.instruction, len(tasks))
            frame_index = np.arange(n, dtype=np.int64)
            cols = {"observation.state": ep.state, "action": ep.action,
                    "timestamp": (frame_index / fps).astype(np.float32), "frame_index": frame_index,
                    "episode_index": np.full(n, i, np.int64), "index": np.arange(start, start + n, dtype=np.int64),
                    "task_index": np.full(n, task_index, np.int64)}
            table = pa.table({
                "observation.state": pa.FixedSizeListArray.from_arrays(pa.array(ep.state.reshape(-1), pa.float32()),
                                                                       len(state_names)),
                "action": pa.FixedSizeListArray.from_arrays(pa.array(ep.action.reshape(-1), pa.float32()),
                                                            len(ACTION_NAMES)),
                **{k: pa.array(cols[k]) for k in DEFAULT_FEATURES}})
            if writer is None:
                data_path.parent.mkdir(parents=True, exist_ok=True)
                writer = pq.ParquetWriter(str(data_path), table.schema, compression="snappy", use_dictionary=True)
                for cam in cameras:
                    key = image_key(cam)
                    videos[cam] = _VideoWriter(root / VIDEO_PATH.format(video_key=key, chunk_index=0, file_index=0),
                                               fps, size, codec, options)
            writer.write_table(table)  # one row group per episode, as lerobot writes them
            stats = {k: feature_stats(np.asarray(v)) for k, v in cols.items()}
            for cam in cameras:
                videos[cam].add(ep.images[cam])
                stats[image_key(cam)] = feature_stats(ep.images[cam], image=True)
            for k, s in stats.items():
                totals.setdefault(k, _Stats()).add(s)
            row: dict[str, Any] = {"episode_index": i, "tasks": [ep.instruction], "length": n,
                                   "data/chunk_index": 0, "data/file_index": 0,
                                   "dataset_from_index": start, "dataset_to_index": start + n}
            for cam in cameras:
                key = image_key(cam)
                row.update({f"videos/{key}/chunk_index": 0, f"videos/{key}/file_index": 0,
                            f"videos/{key}/from_timestamp": start / fps, f"videos/{key}/to_timestamp": (start + n) / fps})
            row.update({"meta/episodes/chunk_index": 0, "meta/episodes/file_index": 0})
            row.update(_stats_columns(stats))
            rows.append(row)
            meta = ep.meta()
            meta.pop("state_names")
            wbm_lines.append(json.dumps({"episode_index": i, **meta}, sort_keys=True))
            result.episodes += 1
            result.frames += n
    finally:
        if writer is not None:
            writer.close()
        for v in videos.values():
            v.close()
    if result.episodes == 0:
        raise UsageError("no episode to write: a dataset needs at least one successful episode")
    result.tasks = len(tasks)
    episodes_table = pa.Table.from_pylist(rows)
    (root / EPISODES_PATH).parent.mkdir(parents=True, exist_ok=True)
    pq.write_table(episodes_table, str(root / EPISODES_PATH), compression="snappy")
    pq.write_table(_tasks_table(list(tasks)), str(root / TASKS_PATH), compression="snappy")
    info = {"codebase_version": CODEBASE_VERSION, "robot_type": robot_type, "fps": fps,
            "total_episodes": result.episodes, "total_frames": result.frames, "total_tasks": result.tasks,
            "chunks_size": CHUNKS_SIZE, "data_files_size_in_mb": DATA_FILES_SIZE_IN_MB,
            "video_files_size_in_mb": VIDEO_FILES_SIZE_IN_MB, "data_path": DATA_PATH,
            "video_path": VIDEO_PATH if cameras else None, "features": _features(state_names or (), cameras, size,
                                                                                 fps, codec, reason, options),
            "splits": {"train": f"0:{result.episodes}"}}
    (root / "meta" / "info.json").write_text(dump_json(info), encoding="utf-8")
    (root / "meta" / "stats.json").write_text(dump_json({k: s.to_dict() for k, s in totals.items()}),
                                              encoding="utf-8")
    (root / WBM_EPISODES_PATH).parent.mkdir(parents=True, exist_ok=True)
    (root / WBM_EPISODES_PATH).write_text("".join(line + "\n" for line in wbm_lines), encoding="utf-8")
    if run_info is not None:
        (root / WBM_RUN_PATH).write_text(dump_json(run_info), encoding="utf-8")
    result.files = sorted(p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file())
    return result
