"""Operating-system edge cases through every command that reads or writes files: one line, exit 1 or 2.

Special files and over-long names as inputs; outputs under a file, onto a folder, with over-long
names, or on a full disk; and Ctrl-C while the command line is still importing.
"""

from __future__ import annotations

import errno
import json
import os
import subprocess
import sys

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from wbm_gen.cli.main import main
from wbm_gen.model import io as io_mod
from wbm_gen.model import load_yaml_file

LONG = "n" * 300  # over NAME_MAX (255) of every Linux file system


@pytest.fixture
def task(dataset):
    return str(dataset / "ground_truth" / "tier1" / "task_001.yaml")


def _one_line_error(capsys, *needles):
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.count("\n") == 1 and err.startswith("wbm-gen: error: "), err
    for needle in needles:
        assert needle in err, err
    return err


def _tmp_files(root):
    return [p for p in root.rglob("*") if p.name.endswith(".tmp")]


# ---- inputs: a FIFO with no writer, an endless device, a name over the limit --------------------------

@pytest.fixture(params=["fifo", "device", "long name"])
def bad_input(request, tmp_path):
    if request.param == "fifo":
        p = tmp_path / "task_001.yaml"
        os.mkfifo(p)  # nobody writes: a plain open() would wait forever
        return str(p), "FIFO"
    if request.param == "device":
        return "/dev/zero", "character device"  # never ends, st_size 0
    return str(tmp_path / (LONG + ".yaml")), "longer than the file system allows"


def _run_with_timeout(argv, seconds=60):
    """The command in a subprocess, so a reader that blocks fails the test instead of hanging it."""
    return subprocess.run([sys.executable, "-m", "wbm_gen.cli.entry", *argv], capture_output=True, text=True,
                          timeout=seconds)


@pytest.mark.parametrize("command", ["validate", "solve", "render", "graph", "check-plan"])
def test_a_special_or_unnameable_input_is_one_clear_error(tmp_path, bad_input, command, task):
    path, needle = bad_input
    argv = {"validate": ["validate", path], "solve": ["solve", path, "-o", str(tmp_path / "plans")],
            "render": ["render", path, "-o", str(tmp_path / "x.png")], "graph": ["graph", path],
            "check-plan": ["check-plan", task, path]}[command]
    r = _run_with_timeout(argv)
    # a path that cannot even be looked up is a wrong argument (2), except to validate, which reports
    # every path it is given as a finding (1); a special file is an unreadable input (1) everywhere
    unnameable = path.endswith(LONG + ".yaml") and command != "validate"
    assert r.returncode == (2 if unnameable else 1) and "Traceback" not in r.stderr
    said = r.stdout + r.stderr
    assert needle in said and (path in said or os.path.basename(path)[:40] in said)
    assert not (tmp_path / "plans").exists() and not (tmp_path / "x.png").exists()


# ---- outputs: under a file, onto a folder, a name over the limit ---------------------------------------

def _output_argv(command, out, task):
    return {"solve": ["solve", task, "-o", out],
            "generate": ["generate", "--tier", "1", "-n", "1", "--workers", "1", "-q", "-o", out],
            "score": ["score", "--ground-truth", task, "--final-states", task, "-o", out],
            "render": ["render", task, "-o", out, "--width", "32", "--height", "24"]}[command]


#: Where each command's -o points so that its first file lands on a given path
_FIRST_FILE = {"solve": "tier1/task_001.plan.yaml", "generate": "ground_truth/tier1/task_001.yaml"}


@pytest.mark.parametrize("command", ["solve", "generate", "score", "render"])
@pytest.mark.parametrize("case", ["parent is a file", "target is a folder", "long name"])
def test_an_output_that_can_never_be_written_is_a_usage_error_before_any_work(tmp_path, capsys, task, command,
                                                                               case):
    (tmp_path / "plain").write_text("x")
    if case == "parent is a file":
        out, needles = str(tmp_path / "plain" / "sub"), [f"{tmp_path / 'plain'} is a file, not a folder"]
    elif case == "long name":
        out, needles = str(tmp_path / LONG), ["longer than the file system allows"]
    else:
        out, needles = str(tmp_path / "taken"), ["is a folder"]
        target = tmp_path / "taken" / _FIRST_FILE[command] if command in _FIRST_FILE else tmp_path / "taken"
        target.mkdir(parents=True)
    before = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*"))
    assert main(_output_argv(command, out, task)) == 2
    _one_line_error(capsys, *needles)
    assert sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*")) == before


@pytest.mark.parametrize("command", ["solve", "generate", "score", "render"])
def test_a_full_disk_is_one_line_exit_1_and_leaves_no_partial_file(tmp_path, capsys, monkeypatch, task, command):
    def full(fd, data):
        os.write(fd, data[: len(data) // 2])  # half of it fitted
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(io_mod, "_write_all", full)
    out = tmp_path / ("out.txt" if command == "score" else "out.png" if command == "render" else "out")
    assert main(_output_argv(command, str(out), task)) == 1
    _one_line_error(capsys, "no space left on the device", str(out))
    assert [p for p in tmp_path.rglob("*") if p.is_file()] == [] and _tmp_files(tmp_path) == []


def test_files_are_written_with_the_users_umask(tmp_path, capsys, task):
    old = os.umask(0o022)
    try:
        assert main(_output_argv("solve", str(tmp_path / "plans"), task)) == 0
        assert main(_output_argv("generate", str(tmp_path / "gen"), task)) == 0
    finally:
        os.umask(old)
    files = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert len(files) == 5 and {oct(p.stat().st_mode & 0o777) for p in files} == {"0o644"}  # 0666 & ~022


# ---- Ctrl-C while the command line is still importing ---------------------------------------------------

#: Runs a command with Ctrl-C (a KeyboardInterrupt, what Python's SIGINT handler raises) injected at the
#: moment the module named in argv[1] is imported: exactly what an early Ctrl-C does, without a race.
_INJECT = """
import sys
victim = sys.argv.pop(1)

class CtrlC:
    def find_spec(self, name, path=None, target=None):
        if name == victim:
            raise KeyboardInterrupt
        return None

sys.meta_path.insert(0, CtrlC())
from wbm_gen.cli.entry import main
sys.exit(main())
"""

_LIST = """
import json, sys
from wbm_gen.cli import entry
before = set(sys.modules)
sys.argv = ["wbm-gen", *sys.argv[1:]]
try:
    entry.main()
finally:
    print(json.dumps(sorted(set(sys.modules) - before)), file=sys.__stderr__)
"""


def _commands(task, out):
    return {"validate": ["validate", task],
            "generate": ["generate", "--tier", "1", "-n", "1", "--workers", "1", "-q", "-o", str(out)]}


class _Startup(dict):
    """Command -> the modules it imports once the entry module runs; a short repr for hypothesis."""

    def __repr__(self) -> str:
        return f"<imports of {', '.join(self)}>"


@pytest.fixture(scope="module")
def imported_after_the_guard(dataset, tmp_path_factory):
    """Per command, the modules it imports once the entry module runs (its whole start-up)."""
    tmp = tmp_path_factory.mktemp("imports")
    task = str(dataset / "ground_truth" / "tier1" / "task_001.yaml")
    out = _Startup()
    for name, argv in _commands(task, tmp / "gen").items():
        r = subprocess.run([sys.executable, "-c", _LIST, *argv], capture_output=True, text=True, timeout=120)
        out[name] = [m for m in json.loads(r.stderr.strip().splitlines()[-1]) if not m.startswith("_")]
        assert len(out[name]) > 50  # jsonschema, numpy, the validators...: most of the first half second
    return out


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_ctrl_c_during_any_import_is_one_line_and_130(imported_after_the_guard, task, tmp_path_factory, data):
    command = data.draw(st.sampled_from(sorted(imported_after_the_guard)))
    victim = data.draw(st.sampled_from(imported_after_the_guard[command]))
    out = tmp_path_factory.mktemp("gen") / "o"
    r = subprocess.run([sys.executable, "-c", _INJECT, victim, *_commands(task, out)[command]], capture_output=True,
                       text=True, timeout=120)
    assert (r.returncode, r.stderr) == (130, "wbm-gen: interrupted\n"), r.stderr[-500:]
    if out.exists():  # interrupted after it took the folder (the solver is imported lazily): recorded so
        man = load_yaml_file(out / "manifest.yaml").data["runs"]["tier1"]
        assert (man["status"], man["completed"]) == ("interrupted", 0)
        assert sorted(p.name for p in out.iterdir()) == ["manifest.yaml"]


def test_ctrl_c_while_the_package_itself_imports(dataset):
    # wbm_gen/__init__.py imports nothing eagerly, so even wbm_gen.model loads inside the entry's guard
    task = str(dataset / "ground_truth" / "tier1" / "task_001.yaml")
    r = subprocess.run([sys.executable, "-c", _INJECT, "wbm_gen.model.geometry", "validate", task],
                       capture_output=True, text=True, timeout=120)
    assert (r.returncode, r.stderr) == (130, "wbm-gen: interrupted\n")
