"""The LeRobot v3.0 writer, read back by an independent reader: pyarrow for every parquet, av for every video.

Nothing here uses the writer's or demos_info's code to read: the expected values come from meta/info.json
(what LeRobot's loader trusts) and from the episodes handed to the writer.
"""

from __future__ import annotations

import json
from fractions import Fraction

import av
import numpy as np
import pyarrow.parquet as pq
import pytest
from hypothesis import given, settings, strategies as st

from wbm_gen.demos.episode import ACTION_NAMES, Episode
from wbm_gen.demos.lerobot import _Stats, feature_stats, write_dataset
from wbm_gen.model.errors import OutputExistsError, UsageError

from conftest import CAMERAS, FPS, SIZE


def _info(root):
    return json.loads((root / "meta" / "info.json").read_text())


def test_two_tier1_episodes_read_back_with_pyarrow_agree_with_info_json(tier1_dataset, tier1_episodes):
    info = _info(tier1_dataset)
    lengths = [e.length for e in tier1_episodes]
    assert info["codebase_version"] == "v3.0" and info["fps"] == FPS
    # both tasks move 2 bricks: one instruction, one task row
    assert (info["total_episodes"], info["total_frames"], info["total_tasks"]) == (2, sum(lengths), 1)
    data = pq.read_table(tier1_dataset / info["data_path"].format(chunk_index=0, file_index=0))
    feats = info["features"]
    assert data.num_rows == info["total_frames"]
    for name, ft in feats.items():
        if ft["dtype"] == "video":
            continue
        col = data.column(name)
        values = np.array(col.to_pylist())
        assert values.dtype.kind == ("f" if ft["dtype"].startswith("float") else "i")
        assert list(values.shape[1:]) == ([] if ft["shape"] == [1] else ft["shape"]), name
        if ft["shape"] != [1]:
            assert col.type.value_type == ft["dtype"].replace("float32", "float")  # arrow's name of float32
    assert feats["action"]["names"] == list(ACTION_NAMES)
    ep = np.array(data.column("episode_index").to_pylist())
    fi = np.array(data.column("frame_index").to_pylist())
    # index continuity: 0..N-1 in row order; episodes contiguous and in order
    assert data.column("index").to_pylist() == list(range(info["total_frames"]))
    assert ep.tolist() == [0] * lengths[0] + [1] * lengths[1]
    assert fi.tolist() == list(range(lengths[0])) + list(range(lengths[1]))
    ts = np.array(data.column("timestamp").to_pylist())
    assert np.abs(ts - fi / FPS).max() < 1e-4  # lerobot's tolerance_s
    # the numbers are the episodes' own, bit for bit (float32 in, float32 out)
    state = np.array(data.column("observation.state").to_pylist(), np.float32)
    assert np.array_equal(state, np.concatenate([e.state for e in tier1_episodes]))
    action = np.array(data.column("action").to_pylist(), np.float32)
    assert np.array_equal(action, np.concatenate([e.action for e in tier1_episodes]))
    # per-episode table: lengths, frame ranges and video time ranges against the frames
    rows = pq.read_table(tier1_dataset / "meta/episodes/chunk-000/file-000.parquet").to_pylist()
    assert [r["episode_index"] for r in rows] == [0, 1] and [r["length"] for r in rows] == lengths
    assert [(r["dataset_from_index"], r["dataset_to_index"]) for r in rows] == [(0, lengths[0]),
                                                                                 (lengths[0], sum(lengths))]
    for cam in CAMERAS:
        key = f"observation.images.{cam}"
        spans = [t for r in rows for t in (r[f"videos/{key}/from_timestamp"], r[f"videos/{key}/to_timestamp"])]
        assert spans == pytest.approx([0.0, lengths[0] / FPS, lengths[0] / FPS, sum(lengths) / FPS], abs=1e-9)
    assert [r["tasks"] for r in rows] == [[e.instruction] for e in tier1_episodes]
    # per-episode stats of the state: numpy over that episode's rows
    first = state[:lengths[0]]
    assert rows[0]["stats/observation.state/mean"] == pytest.approx(first.mean(axis=0).tolist(), abs=1e-6)
    assert rows[0]["stats/observation.state/count"] == [lengths[0]]


def test_tasks_parquet_keeps_the_pandas_index(tier1_dataset, tier1_episodes):
    t = pq.read_table(tier1_dataset / "meta" / "tasks.parquet")
    meta = json.loads(t.schema.metadata[b"pandas"])
    # lerobot reads it with pandas.read_parquet and looks tasks up by the index named 'task'
    assert meta["index_columns"] == ["task"]
    # each distinct instruction once, in the order first met (both tier-1 tasks move two bricks)
    assert t.column("task").to_pylist() == [tier1_episodes[0].instruction] == [tier1_episodes[1].instruction]
    assert t.column("task_index").to_pylist() == [0]
    assert t.num_rows == 1


def test_every_video_read_back_with_av_agrees_with_info_json(tier1_dataset, tier1_episodes):
    info = _info(tier1_dataset)
    for cam in CAMERAS:
        key = f"observation.images.{cam}"
        ft = info["features"][key]
        assert ft["dtype"] == "video" and ft["shape"] == [SIZE, SIZE, 3]
        path = tier1_dataset / info["video_path"].format(video_key=key, chunk_index=0, file_index=0)
        with av.open(str(path)) as c:
            s = c.streams.video[0]
            assert s.codec_context.codec.type == "video"
            frames = [(f.pts * f.time_base, f.to_ndarray(format="rgb24")) for f in c.decode(s)]
        assert len(frames) == info["total_frames"]
        assert [t for t, _ in frames] == [Fraction(k, FPS) for k in range(info["total_frames"])]
        got = np.stack([img for _, img in frames]).astype(np.int16)
        assert got.shape[1:] == tuple(ft["shape"])
        want = np.concatenate([e.images[cam] for e in tier1_episodes]).astype(np.int16)
        # lossy video (CRF 30): a few levels of 255 off on average, and frame by frame the same picture: where
        # the scene moved between frames k and k+2, decoded frame k is nearer source k than source k+2 (an
        # order or offset error would make it nearer the other about half the time); measured 96 % and 95 %
        assert np.abs(got - want).mean() < 4.0
        sse = lambda a, b: ((a - b).astype(np.float64) ** 2).sum(axis=(1, 2, 3))  # noqa: E731
        moved = np.abs(want[:-2] - want[2:]).sum(axis=(1, 2, 3)) > 0
        assert moved.sum() > len(want) // 2
        assert (sse(got[:-2], want[:-2]) < sse(got[:-2], want[2:]))[moved].mean() > 0.9
        if "libsvtav1" in av.codecs_available:
            assert ft["info"]["video.codec"] == "av1" and ft["info"]["wbm_gen.encoder"] == "libsvtav1"


def test_stats_json_is_the_stats_of_all_frames(tier1_dataset, tier1_episodes):
    stats = json.loads((tier1_dataset / "meta" / "stats.json").read_text())
    state = np.concatenate([e.state for e in tier1_episodes]).astype(np.float64)
    s = stats["observation.state"]
    assert s["count"] == [len(state)]
    assert s["mean"] == pytest.approx(state.mean(axis=0).tolist(), abs=1e-9)
    assert s["std"] == pytest.approx(state.std(axis=0).tolist(), abs=1e-9)
    assert s["min"] == pytest.approx(state.min(axis=0).tolist()) and s["max"] == pytest.approx(state.max(axis=0).tolist())
    img = np.concatenate([e.images["agentview"] for e in tier1_episodes]).reshape(-1, 3) / 255.0
    a = stats["observation.images.agentview"]
    # lerobot's image stats: per channel, shape (3, 1, 1), on the 0-1 scale
    assert np.array(a["mean"]).shape == (3, 1, 1)
    assert np.array(a["mean"]).ravel() == pytest.approx(img.mean(axis=0), abs=1e-9)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.integers(1, 12), min_size=1, max_size=6), st.integers(0, 2**31))
def test_pooled_stats_equal_the_stats_of_the_concatenation(lengths, seed):
    rng = np.random.default_rng(seed)
    parts = [rng.normal(rng.uniform(-5, 5), rng.uniform(0.1, 3), (n, 3)) for n in lengths]
    pooled = _Stats()
    for p in parts:
        pooled.add(feature_stats(p))
    whole = np.concatenate(parts)
    d = pooled.to_dict()
    assert d["count"] == [len(whole)]
    assert d["mean"] == pytest.approx(whole.mean(axis=0).tolist(), abs=1e-9)
    assert d["std"] == pytest.approx(whole.std(axis=0).tolist(), abs=1e-9)


def test_same_episodes_same_parquet_bytes_and_overwrite_needs_force(tier1_dataset, tier1_episodes, tmp_path):
    out = tmp_path / "again"
    write_dataset(out, tier1_episodes, fps=FPS, cameras=CAMERAS, size=SIZE)
    for rel in ("data/chunk-000/file-000.parquet", "meta/episodes/chunk-000/file-000.parquet", "meta/tasks.parquet",
                "meta/info.json", "meta/stats.json", "meta/wbm_gen/episodes.jsonl"):
        assert (out / rel).read_bytes() == (tier1_dataset / rel).read_bytes(), rel
    before = (out / "meta" / "info.json").read_bytes()
    with pytest.raises(OutputExistsError, match="--force"):
        write_dataset(out, tier1_episodes[:1], fps=FPS, cameras=CAMERAS, size=SIZE)
    assert (out / "meta" / "info.json").read_bytes() == before
    write_dataset(out, tier1_episodes[:1], fps=FPS, cameras=CAMERAS, size=SIZE, force=True)
    assert _info(out)["total_episodes"] == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["again"]  # no staging or old copy left behind


def test_an_unwritable_episode_is_refused_by_name_and_nothing_is_written(tier1_episodes, tmp_path):
    e = tier1_episodes[1]
    bad = Episode(e.instruction, e.state.copy(), e.state_names, e.action, e.images, task_key="tier1/task_002")
    bad.state[3, 1] = np.nan
    with pytest.raises(UsageError, match=r"episode 1 \(tier1/task_002\).*NaN"):
        write_dataset(tmp_path / "x", [tier1_episodes[0], bad], fps=FPS, cameras=CAMERAS, size=SIZE)
    assert list(tmp_path.iterdir()) == []


def test_state_only_dataset_has_no_video(tier1_episodes, tmp_path):
    eps = [Episode(e.instruction, e.state, e.state_names, e.action) for e in tier1_episodes]
    write_dataset(tmp_path / "s", eps, fps=FPS)
    info = _info(tmp_path / "s")
    assert not [k for k, f in info["features"].items() if f["dtype"] == "video"]
    assert not (tmp_path / "s" / "videos").exists() and info["video_path"] is None
