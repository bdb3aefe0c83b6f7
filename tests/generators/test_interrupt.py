"""Ctrl-C on a real ``wbm-gen generate`` (the whole process group, workers included) at a random moment."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from wbm_gen.generators.run import LOCK, MANIFEST
from wbm_gen.model import load_yaml_file

from test_run import _tree, assert_manifest_matches_disk  # the same invariant as the in-process tests

#: The console script's own module, so the test runs what ``wbm-gen`` runs, whatever PATH holds.
CMD = [sys.executable, "-m", "wbm_gen.cli.entry"]
#: Two workers, so the interrupt also hits worker processes. Long enough that every interrupt lands inside
#: the run: measured here, 80 tier-3 tasks take 1.4-2.6 s from the moment the run holds its folder, while the
#: test waits at most MAX_DELAY from then (a slower or busier machine only widens that margin).
ARGS = ["generate", "--tier", "3", "-n", "80", "--seed", "5", "--workers", "2", "-q"]
MAX_DELAY = 0.5


def _ctrl_c_default() -> None:
    """In the child before it runs: SIGINT's default action, even where this test run was started with SIGINT
    ignored (``cmd &`` in a non-interactive shell), which the child would inherit and so never be interrupted."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


class _Files(dict):
    """A folder's files by relative path; a short repr keeps hypothesis' failure report readable."""

    def __repr__(self) -> str:
        return f"<{len(self)} files>"


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    out = tmp_path_factory.mktemp("whole") / "o"
    subprocess.run([*CMD, *ARGS, "-o", str(out)], check=True, timeout=300)
    return _Files(_tree(out))


def _wait_for(path, proc, seconds=120.0):
    end = time.monotonic() + seconds
    while not path.exists() and proc.poll() is None and time.monotonic() < end:
        time.sleep(0.002)


@settings(max_examples=5, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(delay=st.floats(0.0, MAX_DELAY))
def test_ctrl_c_at_any_moment_leaves_whole_tasks_and_resume_completes_the_run(tmp_path_factory, uninterrupted,
                                                                              delay):
    out = tmp_path_factory.mktemp("cut") / "o"
    proc = subprocess.Popen([*CMD, *ARGS, "-o", str(out)], start_new_session=True, preexec_fn=_ctrl_c_default,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    # from the moment the run holds its folder (Python's own start-up is test_os_edges' business), plus
    # 0-0.5 s: the first task is written ~0.2 s from there, so some examples land before it and the others
    # between tasks or while writing one; none may land after the run ended (see ARGS)
    _wait_for(out, proc)
    assert proc.poll() is None, "the run ended before it held its folder"
    time.sleep(delay)
    os.killpg(proc.pid, signal.SIGINT)  # what a terminal's Ctrl-C does: the whole foreground group
    rc = proc.wait(timeout=60)  # never hangs
    err = proc.stderr.read()
    assert (rc, err) == (130, "wbm-gen: interrupted\n"), (rc, err)
    with pytest.raises(ProcessLookupError):
        os.killpg(proc.pid, 0)  # no worker outlived the run
    if (out / MANIFEST).exists():
        assert_manifest_matches_disk(out, 3)
        run = load_yaml_file(out / MANIFEST).data["runs"]["tier3"]
        assert run["status"] == "interrupted" and run["completed"] < 80
    else:  # interrupted before it had written anything, and so it left nothing
        assert not out.exists() or not [p for p in out.rglob("*") if p.is_file()]
    assert not (out / LOCK).exists()
    subprocess.run([*CMD, *ARGS, "-o", str(out), "--resume"], check=True, timeout=300)
    assert _tree(out) == uninterrupted
