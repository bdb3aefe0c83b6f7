"""make_dataset: failures counted and not written, the same parquet for every backend,
and a run interrupted with Ctrl-C that --resume completes with nothing lost or duplicated."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pyarrow.parquet as pq
import pytest

from wbm_gen.demos.produce import journal_dir, make_dataset
from wbm_gen.demos.synthetic import synthetic_episode
from wbm_gen.model.errors import OutputExistsError, UsageError, WbmError

from conftest import SIZE

CMD = [sys.executable, "-m", "wbm_gen.cli.entry"]
PARQUETS = ("data/chunk-000/file-000.parquet", "meta/episodes/chunk-000/file-000.parquet", "meta/tasks.parquet")


def _ctrl_c_default() -> None:
    """In the child before it runs: SIGINT's default action, even where this test run was started with SIGINT
    ignored (``cmd &`` in a non-interactive shell), which the child would inherit and so never be interrupted."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _tables(root):
    return {rel: pq.read_table(root / rel) for rel in PARQUETS}


def _fails_task_002(ref, seed, cameras, size, fps):
    ep = synthetic_episode(ref, seed, cameras, size, fps)
    if ref.key == "tier1/task_002":
        ep.success, ep.detail = False, "dropped the brick"
    return ep


def test_failures_are_counted_and_listed_not_written(tier1_set, tmp_path):
    res = make_dataset(tier1_set, tmp_path / "d", _fails_task_002, episodes_per_task=2, cameras=(), holdout=[])
    assert (res.attempted, res.episodes, res.success_rate) == (4, 2, 0.5)
    assert [(f.task, f.task_episode, f.detail) for f in res.failures] == [("tier1/task_002", 0, "dropped the brick"),
                                                                          ("tier1/task_002", 1, "dropped the brick")]
    lines = [json.loads(x) for x in (tmp_path / "d" / "meta" / "wbm_gen" / "episodes.jsonl").read_text().splitlines()]
    assert [(r["task_key"], r["task_episode"]) for r in lines] == [("tier1/task_001", 0), ("tier1/task_001", 1)]
    run = json.loads((tmp_path / "d" / "meta" / "wbm_gen" / "run.json").read_text())
    assert run["attempted"] == 4 and len(run["failures"]) == 2
    assert not journal_dir(tmp_path / "d").exists()  # the journal goes once the dataset is in place


def _always_fails(ref, seed, cameras, size, fps):
    raise RuntimeError("no controller")


def test_no_success_writes_nothing_and_keeps_the_journal(tier1_set, tmp_path):
    with pytest.raises(WbmError, match=r"no episode succeeded \(2 tried; tier1/task_001 episode 0: RuntimeError: "
                                       "no controller"):
        make_dataset(tier1_set, tmp_path / "d", _always_fails, cameras=(), holdout=[])
    assert not (tmp_path / "d").exists() and journal_dir(tmp_path / "d").is_dir()


def test_target_only_tasks_and_bad_options_are_usage_errors(dataset, tier1_set, tmp_path):
    with pytest.raises(UsageError, match="target-only"):
        make_dataset([dataset / "benchmark_tasks" / "tier1" / "task_001.yaml"], tmp_path / "d", synthetic_episode,
                     holdout=[])
    with pytest.raises(UsageError, match="cameras must be distinct"):
        make_dataset(tier1_set, tmp_path / "d", synthetic_episode, cameras=("a", "a"), holdout=[])
    with pytest.raises(UsageError, match="size must be even"):
        make_dataset(tier1_set, tmp_path / "d", synthetic_episode, size=33, holdout=[])
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_existing_dataset_needs_force_and_resume_of_a_complete_one_does_nothing(tier1_set, tmp_path):
    out = tmp_path / "d"
    make_dataset(tier1_set, out, synthetic_episode, cameras=(), holdout=[])
    before = (out / PARQUETS[0]).read_bytes()
    with pytest.raises(OutputExistsError, match="--force"):
        make_dataset(tier1_set, out, synthetic_episode, cameras=(), holdout=[])
    res = make_dataset(tier1_set, out, synthetic_episode, cameras=(), holdout=[], resume=True)
    assert res.written is None and res.episodes == 2
    res = make_dataset(tier1_set, out, synthetic_episode, cameras=(), holdout=[], seed=9, force=True)
    assert res.written.episodes == 2 and (out / PARQUETS[0]).read_bytes() != before  # other seed, other path


def test_resume_with_other_options_is_refused(tier1_set, tmp_path):
    out = tmp_path / "d"
    with pytest.raises(WbmError):
        make_dataset(tier1_set, out, _always_fails, cameras=(), holdout=[])
    with pytest.raises(UsageError, match="cannot resume: the interrupted run had other producer, seed"):
        make_dataset(tier1_set, out, synthetic_episode, cameras=(), holdout=[], seed=4, resume=True)
    with pytest.raises(OutputExistsError, match="--resume"):
        make_dataset(tier1_set, out, synthetic_episode, cameras=(), holdout=[])


@pytest.fixture(scope="module")
def local_dataset(tier1_set, tmp_path_factory):
    out = tmp_path_factory.mktemp("local") / "d"
    make_dataset(tier1_set, out, synthetic_episode, episodes_per_task=3, cameras=("agentview",), size=SIZE,
                 holdout=[], workers=1)
    return out


def test_two_local_workers_give_the_same_parquet_as_one(tier1_set, local_dataset, tmp_path):
    out = tmp_path / "d"
    make_dataset(tier1_set, out, synthetic_episode, episodes_per_task=3, cameras=("agentview",), size=SIZE,
                 holdout=[], workers=2)
    for rel in PARQUETS + ("meta/info.json", "meta/stats.json", "meta/wbm_gen/episodes.jsonl"):
        assert (out / rel).read_bytes() == (local_dataset / rel).read_bytes(), rel


def test_ray_backend_on_a_local_cluster_gives_identical_parquet_tables(tier1_set, local_dataset, tmp_path):
    if os.environ.get("CI"):
        import ray  # CI installs the extra (.ci/run): its absence there is a failure, not a skip
    else:
        ray = pytest.importorskip("ray")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        out = tmp_path / "d"
        make_dataset(tier1_set, out, synthetic_episode, episodes_per_task=3, cameras=("agentview",), size=SIZE,
                     holdout=[], backend="ray", workers=2)
    finally:
        ray.shutdown()
    ray_tables, local_tables = _tables(out), _tables(local_dataset)
    for rel in PARQUETS:
        assert ray_tables[rel].equals(local_tables[rel]), rel
        assert (out / rel).read_bytes() == (local_dataset / rel).read_bytes(), rel


def _wait_for_entry(journal, proc, seconds=120.0):
    end = time.monotonic() + seconds
    while proc.poll() is None and time.monotonic() < end:
        if journal.is_dir() and any((journal / "episodes").rglob("*.npz")):
            return
        time.sleep(0.005)


def _gone(group: int, seconds: float = 10.0) -> None:
    """No process of the run's group is left: workers are terminated, and multiprocessing's resource tracker
    (a helper of the spawn start method) ends once it sees the parent gone, a moment later."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        try:
            os.killpg(group, 0)
        except ProcessLookupError:
            return
        time.sleep(0.05)
    pytest.fail(f"processes of group {group} outlived the run by {seconds} s")


#: Episodes per task of the interrupted run: measured here, 2 x 10 synthetic episodes take 1.7-1.9 s from
#: the first journalled one to the end (assembly included), well past the longest wait below.
EPISODES = 10


@pytest.mark.parametrize("delay", [0.0, 0.4])
def test_ctrl_c_then_resume_completes_the_dataset_with_nothing_lost_or_duplicated(tier1_set, tmp_path, delay):
    args = ["demos", str(tier1_set), "--producer", "synthetic", "--episodes-per-task", str(EPISODES),
            "--cameras", "agentview", "--size", str(SIZE), "--holdout", "none", "--workers", "2", "-q"]
    whole = tmp_path / "whole"
    subprocess.run([*CMD, *args, "-o", str(whole)], check=True, timeout=300, capture_output=True)
    out = tmp_path / "cut"
    proc = subprocess.Popen([*CMD, *args, "-o", str(out)], start_new_session=True, preexec_fn=_ctrl_c_default,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    # from the first journalled episode (the run is then under way in both workers), plus 0 or 0.4 s
    _wait_for_entry(journal_dir(out), proc)
    assert proc.poll() is None, "the run ended before its first journalled episode was seen"
    time.sleep(delay)
    os.killpg(proc.pid, signal.SIGINT)  # what a terminal's Ctrl-C does: the whole foreground group
    rc = proc.wait(timeout=60)
    err = proc.stderr.read()
    assert (rc, err) == (130, "wbm-gen: interrupted\n"), (rc, err)
    _gone(proc.pid)
    assert not out.exists() and journal_dir(out).is_dir()
    kept = sorted(p.relative_to(journal_dir(out)).as_posix() for p in journal_dir(out).rglob("*.npz"))
    assert 1 <= len(kept) <= 2 * EPISODES  # what had finished; an interrupt during assembly leaves them all
    subprocess.run([*CMD, *args, "-o", str(out), "--resume"], check=True, timeout=300, capture_output=True)
    lines = [json.loads(x) for x in (out / "meta" / "wbm_gen" / "episodes.jsonl").read_text().splitlines()]
    assert sorted((r["task_key"], r["task_episode"]) for r in lines) == \
        [(f"tier1/task_00{t}", i) for t in (1, 2) for i in range(EPISODES)]
    for rel in PARQUETS + ("meta/info.json", "meta/stats.json", "meta/wbm_gen/episodes.jsonl", "meta/wbm_gen/run.json"):
        assert (out / rel).read_bytes() == (whole / rel).read_bytes(), rel
    assert not journal_dir(out).exists()


def test_the_api_writes_what_demos_info_reads(tier1_set, tmp_path):
    import wbm_gen

    res = wbm_gen.make_demos(tier1_set, tmp_path / "d", "synthetic", cameras=(), holdout=[])
    info = wbm_gen.demos_info(tmp_path / "d")
    assert (res.episodes, info.episodes, info.findings, info.success_rate) == (2, 2, [], 1.0)
    with pytest.raises(UsageError, match="producer must be one of scripted, synthetic"):
        wbm_gen.make_demos(tier1_set, tmp_path / "e", "vla")


def test_a_file_where_the_dataset_goes_is_refused_before_any_episode(tier1_set, tmp_path):
    (tmp_path / "d").write_text("mine")
    with pytest.raises(UsageError, match="is not a folder"):
        make_dataset(tier1_set, tmp_path / "d", _always_fails, cameras=(), holdout=[], force=True)
    assert (tmp_path / "d").read_text() == "mine" and not journal_dir(tmp_path / "d").exists()


def test_the_assumed_noise_is_bound_into_the_scripted_producer_and_its_journal_name(tier1_set, tmp_path, capsys):
    import functools

    from wbm_gen.cli.main import main
    from wbm_gen.demos.produce import _producer_name, scripted_episode

    # the journal names the producer with the bound noise, so a resume with another is a different run (refused)
    plain, bound = _producer_name(scripted_episode), _producer_name(functools.partial(scripted_episode,
                                                                                     assumed=(0.002, 0.0)))
    assert plain == "wbm_gen.demos.produce.scripted_episode" and bound == plain + "(assumed=(0.002, 0.0))"
    # the synthetic producer assumes nothing: the flag with it is one usage line
    argv = ["demos", str(tier1_set), "-o", str(tmp_path / "d"), "--producer", "synthetic", "--holdout", "none",
            "--assumed-bias-mm", "1", "-q"]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--producer scripted" in err[0] and not (tmp_path / "d").exists()
