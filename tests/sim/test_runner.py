"""run_files with several workers: the same simulated outcomes and records, in input order, as one worker."""

from __future__ import annotations

import yaml

from wbm_gen.sim.run.runner import run_files

# measured on the host, not simulated: they differ from run to run whatever the workers
WALL_CLOCK = {"wall_s", "planning_s", "real_time_factor"}


def _simulated(value, out_dir=None):
    """A record (or final state) without its wall-clock fields, its output paths relative to ``out_dir``."""
    if isinstance(value, dict):
        return {k: _simulated(v, out_dir) for k, v in value.items() if k not in WALL_CLOCK}
    if isinstance(value, list):
        return [_simulated(v, out_dir) for v in value]
    if out_dir is not None and isinstance(value, str) and value.startswith(str(out_dir)):
        return "OUT" + value[len(str(out_dir)):]
    return value


def test_two_workers_give_the_one_worker_records_in_input_order(gt, tmp_path):
    # task_035 (498 bytes) before task_006 (511 bytes): the pool starts the bigger file first, so the
    # records come back out of input order unless run_files puts them back
    paths = [gt(1, "task_035"), gt(1, "task_006")]
    assert paths[0].stat().st_size < paths[1].stat().st_size
    one = [r.to_dict() for r in run_files(paths, workers=1, out_dir=tmp_path / "one")]
    two = [r.to_dict() for r in run_files(paths, workers=2, out_dir=tmp_path / "two")]
    assert [r["task"] for r in one] == [r["task"] for r in two] == ["tier1/task_035", "tier1/task_006"]
    assert [r["path"] for r in two] == [str(p) for p in paths]
    assert all(r["status"] == "ran" and r["score"]["success"] for r in one)  # the oracle builds tier 1
    assert [_simulated(r, tmp_path / "two") for r in two] == [_simulated(r, tmp_path / "one") for r in one]
    assert one[0]["final_state"] == str(tmp_path / "one" / "tier1" / "task_035.final.yaml")
    assert [r["sim_s"] for r in two] == [r["sim_s"] for r in one] and all(r["sim_s"] > 0 for r in one)
    for key in ("task_035", "task_006"):
        a = yaml.safe_load((tmp_path / "one" / "tier1" / f"{key}.final.yaml").read_text(encoding="utf-8"))
        b = yaml.safe_load((tmp_path / "two" / "tier1" / f"{key}.final.yaml").read_text(encoding="utf-8"))
        assert _simulated(b) == _simulated(a) and len(a["blocks"]) == 2


def test_a_noisy_run_repeats_exactly_for_its_seed(gt):
    from wbm_gen.sim import run_task

    a, b, c = (run_task(gt(1, "task_001"), perception="noisy", seed=s).to_dict()
               for s in (5, 5, 6))
    assert _simulated(a) == _simulated(b)
    # another seed draws other errors (and jitters the layout otherwise): the executor aimed elsewhere
    assert [s["error_xy"] for s in a["steps"]] != [s["error_xy"] for s in c["steps"]]


def test_a_perception_option_that_does_not_fit_is_refused_before_running(gt):
    import pytest

    from wbm_gen.model import UsageError
    from wbm_gen.sim import run_task

    from wbm_gen.sim.sensors.perception import PerceptionSpec

    rec = run_task(gt(1, "task_001"), perception=PerceptionSpec("noisy", bias_mm=float("nan")))
    assert rec.status == "error" and "bias mm must be a finite number" in rec.error and rec.sim_s == 0.0
    with pytest.raises(UsageError, match="add --perception noisy"):
        run_files([gt(1, "task_001")], perception=PerceptionSpec("oracle", jitter_mm=1.0))
    with pytest.raises(UsageError, match="oracle, noisy, camera"):
        run_files([gt(1, "task_001")], perception="sonar")
