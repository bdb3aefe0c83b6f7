"""The public API: the README's example runs as written, importing is light, the CLI's rules hold."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import wbm_gen

README = Path(__file__).resolve().parents[1] / "README.md"
API = ["load_task", "load_taskset", "validate", "graph", "solve", "check_plan", "generate", "score", "run",
       "evaluate", "make_demos", "demos_info"]


def _library_example() -> str:
    text = README.read_text(encoding="utf-8")
    section = text[text.index("## Library"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_library_example_runs(dataset, tmp_path, monkeypatch, capsys):
    os.environ.setdefault("MUJOCO_GL", "egl")
    (tmp_path / "workbenchmark-dataset").symlink_to(dataset, target_is_directory=True)
    monkeypatch.chdir(tmp_path)
    exec(compile(_library_example(), "README.md", "exec"), {})
    # tier1/task_001, certified, 3 generated tasks, ran, and the run succeeds (the oracle run is 100 %)
    assert capsys.readouterr().out.split() == ["tier1/task_001", "certified", "3", "ran", "1.0"]
    assert (tmp_path / "runs" / "tier1" / "task_001.final.yaml").is_file()
    assert len(list((tmp_path / "generated" / "ground_truth" / "tier2").glob("*.yaml"))) == 3


def test_import_wbm_gen_exposes_the_api_and_imports_nothing_heavy():
    code = ("import sys, wbm_gen; names = [n for n in %r if callable(getattr(wbm_gen, n))]; "
            "print(len(names), sorted(m for m in ('mujoco', 'numpy', 'yaml', 'scipy', 'shapely', 'networkx') "
            "if m in sys.modules))" % API)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split(maxsplit=1) == [str(len(API)), "[]\n"]
    imports = subprocess.run([sys.executable, "-X", "importtime", "-c", "import wbm_gen"], capture_output=True,
                             text=True, check=True).stderr
    assert "mujoco" not in imports


def test_an_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError):
        wbm_gen.no_such_thing  # noqa: B018


def test_api_run_never_overwrites_without_force(dataset, tmp_path):
    out = tmp_path / "runs"
    final = out / "tier1" / "task_001.final.yaml"
    final.parent.mkdir(parents=True)
    final.write_text("mine")
    with pytest.raises(wbm_gen.OutputExistsError):
        wbm_gen.run(dataset / "ground_truth" / "tier1" / "task_001.yaml", out_dir=out)
    assert final.read_text() == "mine"


def test_api_run_task_and_write_png_refuse_by_default(dataset, tmp_path):
    import numpy as np

    from wbm_gen.sim import run_task
    from wbm_gen.sim.world.render import write_png

    (tmp_path / "tier1").mkdir()
    (tmp_path / "tier1" / "task_001.run.json").write_text("{}")
    rec = run_task(dataset / "ground_truth" / "tier1" / "task_001.yaml", out_dir=tmp_path)
    assert rec.status == "error" and "exists" in rec.error and rec.sim_s == 0.0
    png = tmp_path / "a.png"
    png.write_bytes(b"mine")
    with pytest.raises(wbm_gen.OutputExistsError):
        write_png(png, np.zeros((2, 2, 3), np.uint8))
    assert png.read_bytes() == b"mine"


@pytest.mark.parametrize("call", [
    lambda d: wbm_gen.solve(d / "benchmark_tasks" / "tier1" / "task_001.yaml", press_model="sideways"),
    lambda d: wbm_gen.check_plan(d / "benchmark_tasks" / "tier1" / "task_001.yaml", d / "nope.plan.yaml"),
    lambda d: wbm_gen.load_taskset(d / "nope"),
    lambda d: wbm_gen.score(d / "nope", d),
    lambda d: wbm_gen.solve(42),
    lambda d: wbm_gen.run(d / "benchmark_tasks" / "tier1" / "task_001.yaml"),
])
def test_api_errors_are_the_projects_own(dataset, call):
    with pytest.raises(wbm_gen.WbmError):
        call(dataset)


def test_validate_task_parses_the_tier_profile_once(dataset, monkeypatch):
    import wbm_gen.validators as v
    from wbm_gen.model import load_profile, load_task

    calls = []
    real = v.load_tier_profile
    monkeypatch.setattr(v, "load_tier_profile", lambda *a, **k: calls.append(a) or real(*a, **k))
    monkeypatch.setattr(v, "_RELEASED", [])
    prof = load_profile()
    files = sorted((dataset / "ground_truth" / "tier4").glob("task_0[0-4]*.yaml"))
    for f in files:
        v.validate_task(load_task(f), prof)
    assert len(files) == 49 and len(calls) == 1
