"""Digests of compiled task scenes (``MjModel`` and start state), so a change to how scenes are composed can be proven to build the same one.

``python tests/sim/model_digest.py --write FILE`` writes the digests of :data:`CASES` from whichever
``wbm_gen`` is on the path. tests/data/world_digests.json was written so from commit c99f8b8, whose
scenes were MJCF text (``scene_xml``), with ``git archive c99f8b8 | tar -x -C /tmp/base`` and
``PYTHONPATH=/tmp/base``; ``tests/sim/test_world.py`` compares today's scenes with it. Issue 18 gave the Panda a real
Franka's drives (``sim/robots/drives.py``): its cases were written again from that commit's MjSpec scenes, after
checking that only the robot's groups (actuator, body, dof, jnt, stat, state) had changed and no hand case had.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

import numpy as np

#: (case id, tier, task, spawn, robot, variant). ``variant``: "" (defaults), "cameras" (the env's policy
#: cameras added through ``edit``), "awake" (island sleeping off), "cells" (an explicit set of live plate cells).
CASES = [(f"tier{t}/{task}:{spawn}:{robot}", t, task, spawn, robot, "")
         for t, task in ((1, "task_001"), (2, "task_005"), (3, "task_010"), (4, "task_001"))
         for spawn in ("initial", "target") for robot in ("hand", "panda")]
CASES += [("tier1/task_001:initial:panda:cameras", 1, "task_001", "initial", "panda", "cameras"),
          ("tier2/task_005:target:hand:awake", 2, "task_005", "target", "hand", "awake"),
          ("tier3/task_010:initial:panda:cells", 3, "task_010", "initial", "panda", "cells")]
#: Fields that name files on this machine (the Panda's mesh folder) rather than describe the model.
_LOCAL = ("paths", "npaths", "nbuffer")
#: Significant bits kept of a float (about 12 decimal digits), and what counts as zero.
_BITS, _TINY = 40, 1e-12


def _canonical(value) -> bytes:
    """Bytes of an array, floats rounded to :data:`_BITS` bits (tiny ones to 0), ints as int64."""
    a = np.asarray(value)
    if a.dtype.kind == "f":
        mant, exp = np.frexp(a.astype(np.float64))
        a = np.atleast_1d(np.ldexp(np.round(mant * 2.0 ** _BITS) / 2.0 ** _BITS, exp))
        a[np.abs(a) < _TINY] = 0.0
        a = a + 0.0  # -0.0 -> 0.0
    elif a.dtype.kind in "iub":
        a = a.astype(np.int64)
    return str(a.shape).encode() + a.tobytes()


def _struct(obj) -> dict:
    """Numeric attributes of a MuJoCo struct (``opt``, ``vis.global_`` ...), name -> value."""
    out = {}
    for k in dir(obj):
        v = None if k.startswith("_") else getattr(obj, k)
        if isinstance(v, (bool, int, float, np.ndarray)):
            out[k] = v
    return out


#: The start state of a scene's data (after ``mj_forward``): the robot's start pose, every body's pose.
_STATE = ("qpos", "qvel", "ctrl", "mocap_pos", "mocap_quat", "xpos", "xquat", "sensordata")


def digest(scene) -> dict:
    """Counts (``n*`` sizes) and a short hash per field group (``body``, ``geom``, ``opt`` ...) of a scene's model, and its start state."""
    model, data = scene.model, scene.data
    sizes, groups = {}, {}
    for k in sorted(dir(model)):
        if k.startswith("_") or k in _LOCAL or k.endswith("_pathadr"):
            continue
        v = getattr(model, k)
        if isinstance(v, int) and k.startswith("n"):
            if v:  # a count of zero is left out
                sizes[k] = int(v)
        elif isinstance(v, np.ndarray):
            groups.setdefault(k.split("_")[0], []).append((k, _canonical(v)))
    groups["names"] = [("names", bytes(model.names))]
    groups["state"] = [(k, _canonical(getattr(data, k))) for k in _STATE]
    structs = {"opt": model.opt, "stat": model.stat}
    structs.update({f"vis.{k}": getattr(model.vis, k) for k in ("global_", "quality", "headlight", "map", "scale", "rgba")})
    for name, obj in structs.items():
        groups[name] = [(k, _canonical(v)) for k, v in sorted(_struct(obj).items())]
    hashes = {}
    for g, parts in sorted(groups.items()):
        h = hashlib.sha256()
        for k, b in parts:
            h.update(k.encode() + b"\0" + b)
        hashes[g] = h.hexdigest()[:16]
    return {"sizes": sizes, "groups": hashes}


def build(dataset: Path, tier: int, task: str, spawn: str, robot: str, variant: str):
    """The scene of one case, through the public scene builders (the same calls before and after)."""
    from wbm_gen.model import load_task
    from wbm_gen.model.profile import load_profile
    from wbm_gen.sim.world.params import load_sim_params, with_overrides

    t = load_task(dataset / "ground_truth" / f"tier{tier}" / f"{task}.yaml")
    prof, prm = load_profile(), load_sim_params()
    kw = {}
    if variant == "awake":
        prm = with_overrides(prm, {"solver": {"sleep": False}})
    if variant == "cells":
        kw["plate_cells"] = {(i, j) for i in range(2, 6) for j in range(3, 5)}
    if robot == "hand":
        from wbm_gen.sim.world.scene import build_scene

        return build_scene(t, prof, prm, spawn, **kw)
    from wbm_gen.sim.robots.panda_model import build_panda_scene

    if variant == "cameras":
        from wbm_gen.sim.sensors.cameras import add_policy_cameras

        kw["edit"] = lambda spec: add_policy_cameras(spec, prof)
    return build_panda_scene(t, prof, prm, spawn, **kw)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--write", metavar="FILE", required=True, help="JSON file of the digests of every case")
    ap.add_argument("--dataset", default=None, help="the released set (default: $WBM_DATASET or the usual place)")
    ap.add_argument("--source", default="", help="what built the models (recorded in the file)")
    args = ap.parse_args(argv)
    import mujoco

    from wbm_gen.model.dataset import default_dataset

    dataset = Path(args.dataset) if args.dataset else default_dataset()
    out = {"mujoco": mujoco.__version__, "source": args.source,
           "cases": {cid: digest(build(dataset, *rest)) for cid, *rest in CASES}}
    cases = ",\n".join(f" {json.dumps(k)}: {json.dumps(v, sort_keys=True)}" for k, v in out.pop("cases").items())
    head = json.dumps(out, sort_keys=True)[:-1]
    Path(args.write).write_text(f'{head}, "cases": {{\n{cases}\n}}}}\n')  # a line a case
    return 0


if __name__ == "__main__":
    sys.exit(main())
