"""demos_info: the summary of a dataset, and findings that name the file and the numbers when a file disagrees."""

from __future__ import annotations

import json
import shutil

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from wbm_gen.demos.info import demos_info
from wbm_gen.model.errors import LoadError, UsageError

DATA = "data/chunk-000/file-000.parquet"


@pytest.fixture
def copy(tier1_dataset, tmp_path):
    out = tmp_path / "ds"
    shutil.copytree(tier1_dataset, out)
    return out


def _rewrite(path, fn):
    t = pq.read_table(path)
    pq.write_table(fn(t), path)


def test_a_whole_dataset_has_no_finding(tier1_dataset, tier1_episodes):
    info = demos_info(tier1_dataset)
    assert info.findings == []
    assert (info.episodes, info.frames, info.fps) == (2, sum(e.length for e in tier1_episodes), 20)
    assert info.cameras == ["observation.images.agentview", "observation.images.eye_in_hand"]
    assert info.episodes_per_tier == {1: 2} and info.tasks_per_tier == {1: 2}
    assert info.attempted is None  # written by the writer alone: no run record, no success rate to tell
    assert "ok: every file agrees" in info.render()


def test_a_timestamp_off_is_found_with_its_numbers(copy):
    def shift(t):
        ts = t.column("timestamp").to_pylist()
        ts[5] += 0.01
        return t.set_column(t.column_names.index("timestamp"), "timestamp", pa.array(ts, pa.float32()))

    _rewrite(copy / DATA, shift)
    found = demos_info(copy).findings
    assert len(found) == 1
    assert f"{copy / DATA}: episode 0 frame 5 has timestamp 0.260000 s, frame_index / fps = 0.250000 s" == found[0]


def test_a_lost_frame_breaks_counts_and_continuity(copy, tier1_episodes):
    n = sum(e.length for e in tier1_episodes)
    _rewrite(copy / DATA, lambda t: pa.concat_tables([t.slice(0, 10), t.slice(11)]))
    found = "\n".join(demos_info(copy).findings)
    assert f"{copy / DATA}: {n - 1} rows, meta/info.json total_frames {n}" in found
    assert "index is not 0.." in found and "row 10 has index 11" in found
    assert "episode 0 frame 10 (row 10) has frame_index 11" in found
    assert f"episode 0 has length {tier1_episodes[0].length}, {DATA} holds {tier1_episodes[0].length - 1}" in found


def test_info_json_that_claims_more_frames_is_contradicted_by_every_file(copy, tier1_episodes):
    p = copy / "meta" / "info.json"
    info = json.loads(p.read_text())
    info["total_frames"] += 3
    info["features"]["action"]["shape"] = [6]
    p.write_text(json.dumps(info))
    found = "\n".join(demos_info(copy).findings)
    n = sum(e.length for e in tier1_episodes)
    assert f"{n} rows, meta/info.json total_frames {n + 3}" in found
    assert "column 'action' is float32 [7], meta/info.json says float32 [6]" in found
    for cam in ("agentview", "eye_in_hand"):
        assert f"observation.images.{cam}/chunk-000/file-000.mp4: {n} frames, meta/info.json total_frames {n + 3}" \
            in found


def test_tasks_without_the_pandas_index_are_found(copy):
    _rewrite(copy / "meta" / "tasks.parquet", lambda t: t.replace_schema_metadata(None))
    assert demos_info(copy).findings == [f"{copy / 'meta' / 'tasks.parquet'}: no pandas index 'task' in the schema "
                                         "metadata (lerobot reads the tasks by it)"]


def test_not_a_dataset_is_one_error(tmp_path):
    with pytest.raises(LoadError, match="meta/info.json: missing: not a LeRobot dataset"):
        demos_info(tmp_path)
    with pytest.raises(UsageError, match="is not a folder"):
        demos_info(tmp_path / "nothing")
