"""Exit codes of every command, table-driven: 0 ok, 1 findings or failure, 2 usage error (README).

Each row is (argv, expected code, a substring of the output). ``{name}`` in an
argument is a file made by the ``files`` fixture. A nonzero exit never prints a
traceback, and a usage error (2) is one ``wbm-gen...: error:`` line on stderr.
"""

from __future__ import annotations

import os
import shutil
from importlib import resources

import pytest
import yaml

from wbm_gen.cli.main import main

os.environ.setdefault("MUJOCO_GL", "egl")  # render rows: before anything imports mujoco

SIM = resources.files("wbm_gen.data").joinpath("sim.yaml").read_text(encoding="utf-8")
TIERS = resources.files("wbm_gen.data").joinpath("tiers/released.yaml").read_text(encoding="utf-8")


def _sim(change) -> str:
    doc = yaml.safe_load(SIM)
    change(doc)
    return yaml.safe_dump(doc)


@pytest.fixture(scope="module")
def files(dataset, tmp_path_factory):
    d = tmp_path_factory.mktemp("exit_codes")
    gt1 = dataset / "ground_truth" / "tier1" / "task_001.yaml"
    made = {
        "gt1": gt1, "gt4_001": dataset / "ground_truth" / "tier4" / "task_001.yaml",
        "bench1": dataset / "benchmark_tasks" / "tier1" / "task_001.yaml",
        "support25": os.path.join(os.path.dirname(__file__), "..", "data", "invalid", "support_25.yaml"),
        "nope": d / "nope.yaml", "dir": d,
    }
    texts = {
        "not_yaml": "a: [\n",
        "sim_partial": "solver: {}\n",
        "sim_nan": _sim(lambda s: s["solver"].update(timestep=float("nan"))),
        "sim_zero_speed": _sim(lambda s: s["executor"].update(speed=0)),
        "sim_typo": _sim(lambda s: s["solver"].update(timestep_s=0.002)),
        "sim_bool": _sim(lambda s: s["solver"].update(sleep="yes")),
        "tiers_family": TIERS.replace("family: stack", "family: nosuch", 1),
        "fs_malformed": "blocks: 3\n",
        "fs_unknown_type": "blocks:\n- {type: brick_9x9, color: red, pos: [0, 0.148, 0], rotation: [0, 0, 0]}\n",
        "fs_big_quat": "blocks:\n- {type: brick_4x2, color: green, pos: [0, 0.148, 0], quat: [1.0e+308, 1.0e+308, 0, 0]}\n",
    }
    for name, text in texts.items():
        (d / f"{name}.yaml").write_text(text, encoding="utf-8")
        made[name] = d / f"{name}.yaml"
    # the exact final state of tier1/task_001 (scores success), and a plan for check-plan
    exact = d / "fs_exact.yaml"
    shutil.copy(gt1, exact)
    made["fs_exact"] = exact
    assert main(["solve", str(gt1), "-o", str(d / "plans")]) == 0
    made["plan1"] = d / "plans" / "tier1" / "task_001.plan.yaml"  # named by task key, tierN/task_NNN
    (d / "exists.png").write_bytes(b"")
    made["png"] = d / "exists.png"
    made["gen_out"] = d / "gen"
    return made


CASES = [
    # validate
    (["validate", "{gt1}"], 0, "1 files: 1 valid"),
    (["validate", "{support25}"], 1, "support:"),
    (["validate", "{gt1}", "--profile", "{not_yaml}"], 2, "cannot use --profile:"),
    (["validate", "{gt1}", "--tier-profile", "{not_yaml}"], 2, "cannot use --tier-profile:"),
    (["validate", "{gt1}", "--tier-profile", "nosuch"], 2, "cannot use --tier-profile:"),
    (["validate", "{gt1}", "--min-support=1.5"], 2, "argument --min-support: must be a finite number from 0 to 1"),
    (["validate", "{gt1}", "--min-gap", "nan"], 2, "argument --min-gap: must be a finite number >= 0, got 'nan'"),
    (["validate", "{gt1}", "--format", "xml"], 2, "argument --format: invalid choice"),
    # graph
    (["graph", "{gt1}"], 0, '"edges"'),
    (["graph", "{not_yaml}"], 1, "not valid YAML"),
    (["graph", "{nope}"], 2, "no such file or folder"),
    (["graph", "{gt1}", "--profile", "{not_yaml}"], 2, "cannot use --profile:"),
    # stats
    (["stats", "{gt1}"], 0, "tier"),
    (["stats", "{nope}"], 2, "no such file or folder"),
    (["stats", "{gt1}", "--profile", "{nope}"], 2, "cannot use --profile:"),
    # solve
    (["solve", "{gt1}"], 0, "certified"),
    (["solve", "{gt4_001}"], 1, "infeasible"),
    (["solve", "{nope}"], 2, "no such file or folder"),
    (["solve", "{gt1}", "--workers=0"], 2, "argument --workers: must be an integer from 1 to 256, got '0'"),
    (["solve", "{gt1}", "--profile", "{not_yaml}"], 2, "cannot use --profile:"),
    # check-plan
    (["check-plan", "{gt1}", "{plan1}"], 0, "valid"),
    (["check-plan", "{gt1}", "{not_yaml}"], 1, "not valid YAML"),
    (["check-plan", "{gt1}", "{nope}"], 2, "no such file or folder"),
    (["check-plan", "{gt1}", "{plan1}", "--profile", "{not_yaml}"], 2, "cannot use --profile:"),
    # generate (the rows that exit 2 stop before writing anything)
    (["generate", "--tier", "1", "-n", "1", "-o", "{gen_out}", "-q"], 0, ""),
    (["generate", "--tier", "1", "-n", "1", "-o", "{gen_out}", "-q"], 2, "already there"),
    (["generate", "--tier", "1", "-o", "{dir}/g2", "--tier-profile", "{tiers_family}"], 2,
     "cannot use --tier-profile: {tiers_family} $.tiers.1.generator.family: unknown generator family 'nosuch'"),
    (["generate", "--tier", "1", "-o", "{dir}/g3", "--tier-profile", "{not_yaml}"], 2, "cannot use --tier-profile:"),
    (["generate", "--tier", "1", "-o", "{dir}/g4", "--profile", "{not_yaml}"], 2, "cannot use --profile:"),
    (["generate", "--tier", "9", "-o", "{dir}/g5"], 2, "no generator for tier 9"),
    (["generate", "--tier", "1", "-n", "0"], 2, "argument -n: must be an integer from 1 to 1000000, got '0'"),
    (["--tier", "1", "--seed=-1"], 2, "argument --seed: must be an integer >= 0, got '-1'"),
    # score
    (["score", "--ground-truth", "{gt1}", "--final-states", "{fs_exact}"], 0, "Tier 1"),
    (["score", "--ground-truth", "{gt1}", "--final-states", "{fs_malformed}"], 1,
     "{fs_malformed}:1 $.blocks: must be a list of bricks"),
    (["score", "--ground-truth", "{gt1}", "--final-states", "{fs_unknown_type}"], 1,
     "$.blocks[0].type: unknown type 'brick_9x9'"),
    (["score", "--ground-truth", "{gt1}", "--final-states", "{nope}"], 2, "no such file or folder"),
    (["score", "--ground-truth", "{gt1}", "--final-states", "{fs_exact}", "--tolerances", "{not_yaml}"], 2,
     "cannot use --tolerances:"),
    (["score", "--ground-truth", "{gt1}", "--final-states", "{fs_exact}", "--profile", "{not_yaml}"], 2,
     "cannot use --profile:"),
    # run (only rows that stop before simulating, and an infeasible task, which is not run)
    (["run", "{gt4_001}", "-q"], 0, "certified infeasible, not run"),
    (["run", "{nope}"], 2, "no such file or folder"),
    (["run", "{gt1}", "--render"], 2, "give -o DIR"),
    (["run", "{gt1}", "--sim-params", "{nope}"], 2, "no such file or folder"),
    (["run", "{gt1}", "--sim-params", "{not_yaml}"], 2, "cannot use --sim-params: {not_yaml}:2: not valid YAML"),
    (["run", "{gt1}", "--sim-params", "{sim_partial}"], 2, "cannot use --sim-params: {sim_partial}: missing section"),
    (["run", "{gt1}", "--sim-params", "{sim_nan}"], 2, "$.solver.timestep: must be a finite number >= 0"),
    (["run", "{gt1}", "--sim-params", "{sim_zero_speed}"], 2, "$.executor.speed: must be > 0"),
    (["run", "{gt1}", "--sim-params", "{sim_typo}"], 2, "$.solver: unknown key(s) timestep_s"),
    (["run", "{gt1}", "--sim-params", "{sim_bool}"], 2, "$.solver.sleep: must be true or false"),
    (["run", "{gt1}", "--profile", "{not_yaml}"], 2, "cannot use --profile:"),
    (["run", "{gt1}", "--workers=nan"], 2, "argument --workers: must be an integer from 1 to 256, got 'nan'"),
    # render (only rows that stop before any OpenGL)
    (["render", "{gt1}", "-o", "{png}"], 2, "exists"),
    (["render", "{bench1}", "-o", "{dir}/r.png", "--view", "initial"], 2, "has no initial_blocks"),
    (["render", "{gt1}", "-o", "{dir}/r.png", "--width=4000"], 2, "argument --width: must be an integer from 1 to 1920"),
    (["render", "{gt1}", "-o", "{dir}/r.png", "--profile", "{not_yaml}"], 2, "cannot use --profile:"),
]


@pytest.mark.parametrize("argv,code,text", CASES, ids=[" ".join(a) for a, _, _ in CASES])
def test_exit_code(files, capsys, argv, code, text):
    fill = {k: str(v) for k, v in files.items()}
    got = main([a.format(**fill) for a in argv])
    cap = capsys.readouterr()
    assert got == code, cap.err
    assert text.format(**fill) in cap.out + cap.err
    assert "Traceback" not in cap.err
    if code == 2:
        errors = [line for line in cap.err.splitlines() if ": error:" in line]
        assert len(errors) == 1, cap.err


def test_score_writes_its_report_even_when_it_exits_1(files, capsys, tmp_path):
    # the exit code says a file was malformed; the set is still scored and reported (one failed row)
    report = tmp_path / "r.json"
    code = main(["score", "--ground-truth", str(files["gt1"]), "--final-states", str(files["fs_malformed"]),
                 "--format", "json", "-o", str(report)])
    assert code == 1 and '"status": "error"' in report.read_text()
    assert capsys.readouterr().err.count("wbm-gen: error:") == 1


def test_score_of_a_huge_quaternion_is_not_a_success(files, capsys):
    # [1e308, 1e308, 0, 0] is [1, 1, 0, 0] scaled: a 90 deg roll. Normalising it naively overflowed
    # (w*w = inf) to the identity, so the tilted brick scored as placed
    code = main(["score", "--ground-truth", str(files["gt1"]), "--final-states", str(files["fs_big_quat"]),
                 "--format", "json"])
    out = capsys.readouterr().out
    assert code == 0 and '"success": false' in out and "tilted 90.0 deg" in out
