"""``wbm-gen validate`` end to end: exit codes, text and JSON output, no tracebacks."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from wbm_gen.cli.main import main

DATA = Path(__file__).resolve().parents[1] / "data"


def run(capsys, *argv):
    code = main(list(argv))
    cap = capsys.readouterr()
    return code, cap.out, cap.err


def test_valid_folder_exits_0_with_summary(capsys):
    code, out, _ = run(capsys, "validate", str(DATA / "valid"))
    assert code == 0
    assert out.strip().splitlines()[-1].startswith("6 files: 6 valid, 0 invalid; 0 errors")


def test_findings_exit_1_in_path_line_check_message_form(capsys):
    path = DATA / "invalid" / "support_25.yaml"
    code, out, _ = run(capsys, "validate", str(path))
    assert code == 1
    first = out.splitlines()[0]
    assert first.startswith(f"{path}:27: support: 4x2_brick_3: only 25%")


def test_json_output_shape(capsys):
    code, out, _ = run(capsys, "validate", "--format", "json", str(DATA / "invalid" / "two_towers.yaml"),
                       str(DATA / "valid" / "unknown_key.yaml"))
    assert code == 1
    data = json.loads(out)
    assert set(data) == {"files", "summary"}
    f0 = data["files"][0]
    assert set(f0) == {"path", "valid", "findings"} and f0["valid"] is False
    assert set(f0["findings"][0]) == {"check", "severity", "message", "bricks", "value", "limit", "location", "line"}
    assert data["files"][1]["valid"] is True
    s = data["summary"]
    assert s["files"] == 2 and s["errors"] == 1 and s["warnings"] == 2
    assert s["by_check"]["connectivity"] == {"error": 1, "warning": 0}


def test_quiet_prints_errors_only(capsys):
    code, out, _ = run(capsys, "validate", "-q", str(DATA / "valid"))
    assert code == 0 and out == ""


def test_missing_file_is_a_finding_not_a_crash(capsys, tmp_path):
    code, out, err = run(capsys, "validate", str(tmp_path / "nope.yaml"))
    assert code == 1 and "no such file" in out and "Traceback" not in err


def test_fifty_megabyte_file(capsys, tmp_path):
    big = tmp_path / "big.yaml"
    with open(big, "wb") as fh:
        fh.truncate(50 * 1024 * 1024)
    code, out, _ = run(capsys, "validate", str(big))
    assert code == 1 and "MB limit" in out


def test_usage_errors_exit_2(capsys, tmp_path):
    assert run(capsys, "validate")[0] == 2
    assert run(capsys, "validate", "--tier-profile", str(tmp_path / "none.yaml"), str(DATA / "valid"))[0] == 2
    assert run(capsys, "validate", "--profile", str(tmp_path / "none.yaml"), str(DATA / "valid"))[0] == 2
    assert run(capsys, "validate", "--format", "xml", str(DATA / "valid"))[0] == 2
    assert run(capsys, "validate", str(tmp_path))[0] == 2  # a folder without task files
    assert run(capsys, "frobnicate")[0] == 2


def test_forced_tier(capsys):
    code, out, _ = run(capsys, "validate", "--tier", "1", str(DATA / "valid" / "target_only.yaml"))
    assert code == 1 and ": tier: 3 bricks; tier 1" in out


def test_limits_from_the_command_line(capsys):
    path = str(DATA / "valid" / "cantilever_gt.yaml")
    assert run(capsys, "validate", path)[0] == 0
    code, out, _ = run(capsys, "validate", "--min-support", "0.9", path)
    assert code == 1 and "support" in out
    code, out, _ = run(capsys, "validate", "--min-gap", "0.2", path)
    assert code == 1 and "pick_clearance" in out


def test_version_and_help(capsys):
    code, out, _ = run(capsys, "--version")
    assert code == 0 and out.startswith("wbm-gen ")
    code, out, _ = run(capsys, "--help")
    assert code == 0 and "validate" in out and "generate" in out


def test_console_script_runs_without_traceback(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("blocks:\n- name: a\n  name: b\n")
    proc = subprocess.run([sys.executable, "-m", "wbm_gen.cli.main", "validate", str(bad)],
                          capture_output=True, text=True)
    assert proc.returncode == 1
    assert "duplicate key 'name'" in proc.stdout and "Traceback" not in proc.stderr


@pytest.mark.parametrize("name", ["alias_bomb.yaml", "not_utf8.yaml", "empty.yaml", "nan_pos.yaml"])
def test_broken_files_give_one_line(capsys, name):
    code, out, err = run(capsys, "validate", "-q", str(DATA / "invalid" / name))
    assert code == 1 and len(out.strip().splitlines()) == 1 and err == ""


def test_json_output_matches_its_schema(capsys):
    from jsonschema import Draft202012Validator

    from wbm_gen.model.findings import CHECKS
    from wbm_gen.validators.schema import load_schema

    schema = load_schema("validation_report")
    assert schema["$defs"]["check"]["enum"] == list(CHECKS)
    code, out, _ = run(capsys, "validate", "--format", "json", str(DATA / "invalid"), str(DATA / "valid"))
    assert code == 1
    Draft202012Validator(schema).validate(json.loads(out))


def test_control_characters_give_one_line(capsys, tmp_path):
    p = tmp_path / "nul.yaml"
    p.write_bytes(b"blocks:\x00\n")
    code, out, _ = run(capsys, "validate", "-q", str(p))
    assert code == 1 and len(out.strip().splitlines()) == 1 and "not valid YAML" in out
