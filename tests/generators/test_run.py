"""generators/run.py: file names, the output lock, resume's checks, and what a failed run leaves."""

from __future__ import annotations

import errno
import fcntl
import os
import subprocess
import sys

import pytest

from wbm_gen.generators import generate
from wbm_gen.generators import run as run_mod
from wbm_gen.generators.run import LOCK, MANIFEST, task_paths
from wbm_gen.model import io as io_mod
from wbm_gen.model import load_yaml_file
from wbm_gen.model.errors import LoadError, OutputExistsError, UsageError, WbmError
from wbm_gen.generators.task import GenOptions


def _tree(root):
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def _run_record(out, tier):
    return load_yaml_file(out / MANIFEST).data["runs"][f"tier{tier}"]


def assert_manifest_matches_disk(out, tier):
    """Every task the manifest records has its three files with the recorded sha256s; no other
    task file of the tier is on disk; no temp file anywhere."""
    r = _run_record(out, tier)
    recorded = set()
    for e in r["tasks"]:
        for kind in ("benchmark_task", "ground_truth", "plan"):
            assert run_mod._sha(out / e[kind]) == e["sha256"][kind]
            recorded.add(e[kind])
    on_disk = {p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file()
               and p.relative_to(out).parts[0] in ("benchmark_tasks", "ground_truth", "plans")
               and p.parent.name == f"tier{tier}"}
    assert on_disk == recorded and r["completed"] == len(r["tasks"])
    assert not [p for p in out.rglob("*") if p.name.endswith(".tmp")]


@pytest.mark.parametrize("index, name", [(1, "task_001"), (51, "task_051"), (999, "task_999"),
                                         (1000, "task_1000"), (12345, "task_12345")])
def test_names_depend_on_the_index_alone(index, name):
    # the release's three digits (task_001 .. task_100), widened only when the number needs it
    assert task_paths(4, index) == (f"benchmark_tasks/tier4/{name}.yaml", f"ground_truth/tier4/{name}.yaml",
                                    f"plans/tier4/{name}.plan.yaml")


def test_a_slice_writes_the_names_and_bytes_of_a_full_run(tmp_path):
    # before: a run of -n 10 --start 995 ended at 1004 and so named every task with four digits
    generate(1, 3, 7, tmp_path / "slice", workers=1, start=998)
    names = sorted(p.name for p in (tmp_path / "slice" / "ground_truth" / "tier1").iterdir())
    assert names == ["task_1000.yaml", "task_998.yaml", "task_999.yaml"]
    generate(1, 2, 7, tmp_path / "part", workers=1, start=999)
    a, b = _tree(tmp_path / "slice"), _tree(tmp_path / "part")
    assert a["ground_truth/tier1/task_999.yaml"] == b["ground_truth/tier1/task_999.yaml"]
    assert a["plans/tier1/task_1000.plan.yaml"] == b["plans/tier1/task_1000.plan.yaml"]


def test_a_second_run_into_a_held_folder_is_refused_naming_the_lock(tmp_path):
    tmp_path.joinpath(LOCK).write_text("4242\n")
    fd = os.open(tmp_path / LOCK, os.O_RDWR)
    fcntl.flock(fd, fcntl.LOCK_EX)  # what a running generate holds
    try:
        with pytest.raises(WbmError) as exc:
            generate(1, 2, 0, tmp_path, workers=1)
    finally:
        os.close(fd)
    assert str(tmp_path / LOCK) in str(exc.value) and "pid 4242" in str(exc.value)
    assert sorted(p.name for p in tmp_path.iterdir()) == [LOCK]  # nothing written, the holder's lock kept


def test_a_stale_lock_of_a_dead_run_is_taken_over_and_removed(tmp_path):
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    tmp_path.joinpath(LOCK).write_text(dead.stdout)  # a killed run's file: its pid is gone, so is its flock
    generate(1, 2, 0, tmp_path, workers=1)
    assert not (tmp_path / LOCK).exists()
    assert_manifest_matches_disk(tmp_path, 1)


def test_two_runs_at_once_into_one_folder(tmp_path):
    """Tier 3 and tier 4 started together: each either finishes, or is refused naming the lock, and
    the manifest then records exactly the runs that finished."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    cmd = [sys.executable, "-m", "wbm_gen.cli.entry", "generate", "-n", "3", "--seed", "2", "-o", str(tmp_path),
           "--workers", "1", "-q"]
    procs = [subprocess.Popen([*cmd, "--tier", str(t)], stderr=subprocess.PIPE, text=True, env=env) for t in (3, 4)]
    outcomes = [(p.wait(120), p.stderr.read()) for p in procs]
    finished = [t for t, (rc, _) in zip((3, 4), outcomes) if rc == 0]
    for rc, err in outcomes:
        assert rc == 0 and err == "" or rc == 1 and LOCK in err and err.count("\n") == 1
    assert finished
    assert sorted(load_yaml_file(tmp_path / MANIFEST).data["runs"]) == [f"tier{t}" for t in finished]
    for t in finished:
        assert_manifest_matches_disk(tmp_path, t)
    assert not (tmp_path / LOCK).exists()


def test_resume_never_overwrites_a_changed_file_without_force(tmp_path):
    generate(2, 3, 4, tmp_path, workers=1)
    before = _tree(tmp_path)
    edited = tmp_path / "ground_truth" / "tier2" / "task_002.yaml"
    edited.write_text(edited.read_text() + "# my note\n")
    with pytest.raises(OutputExistsError) as exc:
        generate(2, 3, 4, tmp_path, workers=1, resume=True)
    assert str(edited) in str(exc.value) and "sha256" in str(exc.value)
    assert edited.read_text().endswith("# my note\n")
    res = generate(2, 3, 4, tmp_path, workers=1, resume=True, force=True)
    assert [t.index for t in res.tasks] == [2] and _tree(tmp_path) == before


def test_resume_regenerates_missing_files_and_keeps_identical_ones(tmp_path):
    generate(2, 3, 4, tmp_path, workers=1)
    before = _tree(tmp_path)
    (tmp_path / "plans" / "tier2" / "task_003.plan.yaml").unlink()
    res = generate(2, 3, 4, tmp_path, workers=1, resume=True)
    assert [t.index for t in res.tasks] == [3] and _tree(tmp_path) == before


@pytest.mark.parametrize("text, needle", [
    ("runs: [1, 2\n", "not valid YAML"),
    ("- just a list\n", "no 'runs' mapping"),
    ("runs:\n  tier2: 7\n", "not a run record"),
])
def test_a_corrupt_manifest_is_one_clear_error(tmp_path, text, needle):
    (tmp_path / MANIFEST).write_text(text)
    for resume in (False, True):
        # a well-formed manifest whose tier-2 record is broken still says a tier-2 run is there
        expected = OutputExistsError if needle == "not a run record" and not resume else LoadError
        with pytest.raises(expected) as exc:
            generate(2, 2, 4, tmp_path, workers=1, resume=resume)
        assert str(tmp_path / MANIFEST) in str(exc.value)
        assert expected is OutputExistsError or needle in str(exc.value)
    assert (tmp_path / MANIFEST).read_text() == text and sorted(p.name for p in tmp_path.iterdir()) == [MANIFEST]


def test_a_task_record_that_points_elsewhere_is_refused(tmp_path):
    generate(2, 2, 4, tmp_path, workers=1)
    m = (tmp_path / MANIFEST).read_text()
    (tmp_path / MANIFEST).write_text(m.replace("ground_truth/tier2/task_002.yaml", "../../etc/passwd"))
    with pytest.raises(LoadError, match=r"tasks\[1\]"):
        generate(2, 2, 4, tmp_path, workers=1, resume=True)


@pytest.mark.parametrize("resume", [False, True])
def test_a_folder_where_a_task_file_goes_stops_the_run_before_it_starts(tmp_path, resume):
    if resume:
        generate(2, 2, 4, tmp_path, workers=1)
        (tmp_path / "plans" / "tier2" / "task_002.plan.yaml").unlink()
    (tmp_path / "plans" / "tier2" / "task_002.plan.yaml").mkdir(parents=True)
    before = _tree(tmp_path)
    with pytest.raises(UsageError, match="is a folder"):
        generate(2, 2, 4, tmp_path, workers=1, resume=resume, force=True)
    assert _tree(tmp_path) == before


@pytest.mark.parametrize("options", [GenOptions(distractors=12), GenOptions(initial_yaw="random")])
def test_a_usage_error_writes_nothing(tmp_path, options):
    out = tmp_path / "new" / "deeper"
    with pytest.raises(UsageError):
        generate(1, 2, 0, out, workers=1, options=options)
    assert list(tmp_path.iterdir()) == []  # not even the folders
    generate(1, 1, 0, tmp_path / "old", workers=1)
    before = _tree(tmp_path / "old")
    with pytest.raises(UsageError):
        generate(2, 2, 0, tmp_path / "old", workers=2, options=options)
    assert _tree(tmp_path / "old") == before


def test_a_failure_mid_run_leaves_whole_tasks_and_a_matching_manifest(tmp_path, monkeypatch):
    cut = tmp_path / "cut"
    real = os.replace
    renames = []

    def full_at_the_ninth(src, dst):
        renames.append(dst)
        if len(renames) == 9:  # tasks 1 and 2 are renames 1-3 and 5-7, the first manifest 4: task 3's second file
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        real(src, dst)

    monkeypatch.setattr(io_mod.os, "replace", full_at_the_ninth)
    with pytest.raises(LoadError, match="no space left"):
        generate(3, 5, 1, cut, workers=1)
    monkeypatch.setattr(io_mod.os, "replace", real)
    assert renames[8].name == "task_003.yaml" and renames[8].parent.parent.name == "ground_truth"
    r = _run_record(cut, 3)
    assert r["status"] == "failed" and [e["index"] for e in r["tasks"]] == [1, 2]
    assert_manifest_matches_disk(cut, 3)
    assert not (cut / LOCK).exists()
    generate(3, 5, 1, tmp_path / "whole", workers=1)
    generate(3, 5, 1, cut, workers=1, resume=True)
    assert _tree(cut) == _tree(tmp_path / "whole")
