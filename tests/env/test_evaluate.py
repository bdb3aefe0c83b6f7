"""``wbm-gen eval`` and ``wbm_gen.evaluate``: a module:attr policy end to end, refusals, random scores 0, videos,
and the README's example policy."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np

from wbm_gen.cli.main import main
from wbm_gen.env.evaluate import evaluate, mp4_bytes, render_report
from wbm_gen.model.final_state import load_final_state

README = Path(__file__).resolve().parents[2] / "README.md"


class Sway:
    """A tiny third-party policy: left, right, left ... 1 cm per step, gripper open; counts its resets."""

    resets = 0

    def reset(self, info):
        Sway.resets += 1
        self.k = 0

    def act(self, obs):
        self.k += 1
        return np.array([0.2 if self.k % 2 else -0.2, 0, 0, 0, 0, 0, -1.0])


def test_module_attr_policy_runs_through_wbm_gen_eval(tier1, tmp_path, capsys):
    out = tmp_path / "evals"
    Sway.resets = 0
    argv = ["eval", str(tier1), "--policy", f"{__name__}:Sway", "--max-steps", "12", "-o", str(out), "-q"]
    assert main(argv) == 0
    text = capsys.readouterr().out
    assert "Success rate (%)" in text and "1 truncated" in text
    assert Sway.resets == 1
    record = json.loads((out / "tier1" / "task_001.run.json").read_text())
    assert record["policy"] == f"{__name__}:Sway" and record["steps"] == 12 and record["truncated"]
    # the step log holds the policy's own actions: +0.2, -0.2, ... in x
    assert [row["action"][0] for row in record["log"][:3]] == [0.2, -0.2, 0.2]
    final = out / "tier1" / "task_001.final.yaml"
    assert load_final_state(final).task == "tier1/task_001"
    # the scorer reads it: swaying in the air builds nothing
    assert main(["score", "--ground-truth", str(tier1), "--final-states", str(final), "--format", "json"]) == 0
    scored = json.loads(capsys.readouterr().out)
    assert scored["summary"]["overall"]["success"] == 0.0

    # a second evaluation into the same folder is refused before anything runs, naming the file
    before = final.stat().st_mtime_ns
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "task_001.final.yaml" in err and "--force" in err and len(err.strip().splitlines()) == 1
    assert final.stat().st_mtime_ns == before and Sway.resets == 1
    assert main(argv + ["--force"]) == 0


def test_bad_policy_is_one_usage_line(tier1, capsys):
    assert main(["eval", str(tier1), "--policy", "no_such_module_xyz:P"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "cannot import module 'no_such_module_xyz'" in err[0]
    # the scripted policy perceives bricks through state observations only: refused before anything runs
    assert main(["eval", str(tier1), "--policy", "scripted", "--obs", "rgb"]) == 2
    assert "use --obs state" in capsys.readouterr().err


def test_random_policy_runs_and_scores_zero(tier1):
    [rec] = evaluate(str(tier1), "random", max_steps=40, seed=1)
    assert rec.status == "ran" and rec.steps == 40 and rec.truncated and not rec.success
    report = render_report([rec])
    assert re.search(r"Success rate \(%\)\s+0\.0", report)


def test_mp4_bytes_decode_to_the_frames():
    import io

    import av

    frames = [np.full((32, 48, 3), 40 * k, np.uint8) for k in range(5)]
    with av.open(io.BytesIO(mp4_bytes(frames))) as box:
        got = [f.to_ndarray(format="rgb24") for f in box.decode(video=0)]
    assert len(got) == 5 and got[0].shape == (32, 48, 3)
    # lossy, but a flat grey survives within a few levels
    assert abs(int(got[3].mean()) - 120) <= 3


def _readme_example() -> str:
    text = README.read_text(encoding="utf-8")
    section = text[text.index("## Evaluate your policy"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_policy_example_runs(dataset, tmp_path, monkeypatch, capsys):
    (tmp_path / "workbenchmark-dataset").symlink_to(dataset, target_is_directory=True)
    monkeypatch.chdir(tmp_path)
    exec(compile(_readme_example(), "README.md", "exec"), {})
    lines = capsys.readouterr().out.splitlines()
    # tier1/task_001's first brick (the file: green brick_4x2 at the plate centre, layer 0)
    assert lines[0].startswith("1. the green 4x2 brick 4x2_brick_1: layer 0")
    # it never grips: the budget runs out (40 steps), nothing is built, no connection realised
    assert lines[1].split() == ["40", "False", "0.0"]


def test_the_readme_observation_table_is_the_space(tier1):
    from wbm_gen.env.assembly import AssemblyEnv

    text = README.read_text(encoding="utf-8")
    section = text[text.index("## Evaluate your policy"):text.index("| action | range | meaning |")]
    documented = set()
    for row in re.findall(r"^\| (`[^|]+)\|", section, re.M):
        documented.update(re.findall(r"`([a-z0-9_]+)`", row))
    rgb = AssemblyEnv(task=tier1, obs_mode="rgb", depth=True, segmentation=True).observation_space
    state = AssemblyEnv(task=tier1, obs_mode="state").observation_space
    assert documented == set(rgb) | set(state)


def test_episodes_per_task_go_to_their_own_folders(tier1, tmp_path):
    recs = evaluate(str(tier1), "random", episodes_per_task=2, max_steps=5, out_dir=tmp_path, seed=2)
    assert [r.name for r in recs] == ["episode_0/tier1/task_001", "episode_1/tier1/task_001"]
    assert all((tmp_path / f"episode_{k}" / "tier1" / "task_001.final.yaml").is_file() for k in (0, 1))
    # each episode resets with its own seed (runtime.seeds.episode_seed(2, key, k)), so the random policy acts apart
    logs = [json.loads((tmp_path / f"{r.name}.run.json").read_text())["log"] for r in recs]
    assert recs[0].seed != recs[1].seed and logs[0][0]["action"] != logs[1][0]["action"]
