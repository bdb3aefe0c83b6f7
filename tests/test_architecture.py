"""The package's shape: imports point down the layers, and light commands stay light."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

PKG = Path(__file__).resolve().parents[1] / "wbm_gen"

#: Which wbm_gen sub-packages each layer may import (architecture.md: imports point down only).
#: The validators sit just above the model: the solver and the scorer refuse, through them,
#: input their verdict would be meaningless on (issue 10, item 6).
ALLOWED = {
    "model": {"model"},
    # how commands run (worker pool, output lock, Ctrl-C, seeds): on the model only, under everything that fans out
    "runtime": {"model", "runtime"},
    "validators": {"model", "validators"},
    "planner": {"model", "validators", "runtime", "planner"},
    "scoring": {"model", "validators", "scoring"},
    "analysis": {"model", "analysis"},
    "generators": {"model", "validators", "planner", "runtime", "generators"},
    "sim": {"model", "validators", "planner", "scoring", "runtime", "sim"},
    # the environment sits on the runner
    "env": {"model", "validators", "planner", "scoring", "runtime", "sim", "env"},
    # demonstration datasets sit on the env (issue 12), which sits on sim
    "demos": {"model", "validators", "planner", "scoring", "runtime", "sim", "env", "demos"},
    "cli": {"model", "validators", "planner", "scoring", "analysis", "generators", "runtime", "sim", "env", "demos",
            "cli"},
}

def _imports(path: Path) -> set[str]:
    """wbm_gen sub-packages imported by a module (absolute or relative)."""
    tree = ast.parse(path.read_text())
    rel = path.relative_to(PKG).parts
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = list(rel[:-1])[: len(rel) - node.level]
                mod = [*base, *(node.module.split(".") if node.module else [])]
                if mod:
                    out.add(mod[0])
                elif node.names:
                    out.update(a.name for a in node.names)
            elif node.module and node.module.startswith("wbm_gen."):
                out.add(node.module.split(".")[1])
        elif isinstance(node, ast.Import):
            out.update(a.name.split(".")[1] for a in node.names if a.name.startswith("wbm_gen."))
    return out


def test_imports_point_down_the_layers():
    bad = []
    for layer, allowed in ALLOWED.items():
        for path in (PKG / layer).rglob("*.py"):
            extra = {m for m in _imports(path) if m in ALLOWED} - allowed
            if extra:
                bad.append((path.relative_to(PKG).as_posix(), sorted(extra)))
    assert bad == []


def test_only_sim_imports_mujoco():
    offenders = [p.relative_to(PKG).as_posix() for p in PKG.rglob("*.py")
                 if "sim" not in p.relative_to(PKG).parts and "import mujoco" in p.read_text()]
    assert offenders == []


def test_validate_stays_light():
    code = ("import sys, wbm_gen, wbm_gen.validators, wbm_gen.cli.main; wbm_gen.cli.main.build_parser();"
            "heavy = [m for m in ('mujoco', 'fcl', 'manifold3d', 'trimesh') if m in sys.modules]; print(heavy)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_every_subpackage_is_shipped():
    import pytest

    tomllib = pytest.importorskip("tomllib")  # Python >= 3.11
    listed = set(tomllib.loads((PKG.parent / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {"wbm_gen." + p.parent.relative_to(PKG).as_posix().replace("/", ".") if p.parent != PKG else "wbm_gen"
             for p in PKG.rglob("__init__.py")}
    assert found | {"wbm_gen.schema"} == listed


def test_no_threads_in_the_simulator_or_the_environment():
    """One executor path, synchronous: the runner and the env's scripted policy drive the executor in the caller's
    thread (issue 17), so nothing in sim/ or env/ imports threading or queue."""
    offenders = []
    for layer in ("sim", "env"):
        for path in (PKG / layer).rglob("*.py"):
            tree = ast.parse(path.read_text())
            names = {a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
            names |= {(n.module or "").split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
            if names & {"threading", "queue", "concurrent", "_thread"}:
                offenders.append(path.relative_to(PKG).as_posix())
    assert offenders == []


def test_sim_env_and_demos_modules_stay_under_400_lines():
    long = {p.relative_to(PKG).as_posix(): n for layer in ("sim", "env", "demos") for p in (PKG / layer).rglob("*.py")
            if (n := len(p.read_text().splitlines())) > 400}
    assert long == {}
