"""Every number a final state can hold: scored exactly, or refused with one located line.

Positions, rotations, quaternions of any magnitude (huge, tiny, subnormal, zero),
ints beyond float range, bools, NaN and infinities, timings: ``score`` either
takes a value and scores it as its normalised equivalent (an independently
normalised quaternion, an angle reduced modulo 360 with fractions), or raises a
:class:`FinalStateError` naming the file and the field; never an overflow, a
traceback or a false success. The JSON Schema takes what the loader takes.
"""

from __future__ import annotations

import math
from decimal import Decimal, localcontext
from fractions import Fraction

import pytest
import yaml
from hypothesis import HealthCheck, event, given, settings, strategies as st
from scipy.spatial.transform import Rotation

from wbm_gen.model import load_task
from wbm_gen.model.errors import WbmError
from wbm_gen.model.final_state import FinalStateError, final_state_from_document, load_final_state, quat_to_rpy
from wbm_gen.model.io import load_yaml_text
from wbm_gen.scoring import load_tolerances, score_task, validate_final_state

TASKS = ("tier1/task_001", "tier2/task_004", "tier3/task_010", "tier4/task_002")
SETTINGS = settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])

#: Numbers of every kind a YAML or JSON file can carry, edge cases weighted in.
numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-10**400, 10**400),
    st.integers(-2000, 2000),
    st.booleans(),
    st.sampled_from([0.0, -0.0, 5e-324, 1e-320, -1e-310, 1e-300, 1e300, 1e308, -1.7976931348623157e308,
                     10**309, -(10**309), 2**53 + 1, 1000, 1000.0000000001, -1000, 1e9, 1e9 + 1, 360, -720.5]),
)


def _exact_doc(task) -> dict:
    """The exact target as a final-state document (the task's own numbers)."""
    return {"format": "wbm-final-state/1", "task": "t",
            "blocks": [{"name": b.name, "type": b.type, "color": b.color, "pos": list(b.pos),
                        "rotation": list(b.rotation)} for b in task.blocks],
            "timing": {"planning_s": 1.0, "wall_s": 2.0}, "robot_contact": False}


def _quat_of_yaw(yaw_deg: float, scale=1.0) -> list:
    """The yaw as a quaternion times ``scale``; an int scale gives ints (to a 1e-9 relative step),
    since a float times an int beyond float range raises OverflowError in Python itself."""
    h = math.radians(yaw_deg) / 2
    q = [math.cos(h), 0.0, 0.0, math.sin(h)]
    if isinstance(scale, bool):
        return [scale] * 4
    if isinstance(scale, int):
        return [round(c * 10**9) * scale for c in q]
    return [c * scale for c in q]


def _normalised(doc: dict) -> dict:
    """The equivalent document with every number in its normal form, computed without the loader's code:
    positions and times as floats, angles reduced into [0, 360) as fractions, quaternions scaled to unit
    length in 60-digit decimals."""
    out = {k: v for k, v in doc.items()}
    out["blocks"] = []
    for b in doc["blocks"]:
        nb = dict(b, pos=[float(c) for c in b["pos"]])
        if "rotation" in b:
            nb["rotation"] = [float(Fraction(a) % 360) for a in b["rotation"]]
        else:
            with localcontext() as ctx:
                ctx.prec = 60
                d = [Decimal(c) for c in b["quat"]]
                n = sum(c * c for c in d).sqrt()
                nb["quat"] = [float(c / n) for c in d]
        out["blocks"].append(nb)
    if doc.get("timing"):
        out["timing"] = {k: float(v) for k, v in doc["timing"].items()}
    return out


def _metrics(row) -> tuple:
    return (row.success, row.accuracy, row.stability_violation_rate, row.bricks_ok, row.connections_ok,
            row.bricks_detached, row.extra_bricks, row.bricks_in_area, row.planning_s, row.wall_s)


def _write(tmp_path, doc, name="fs.yaml"):
    p = tmp_path / name
    p.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    return p


@pytest.fixture(scope="module")
def tasks(dataset):
    return {k: load_task(dataset / "ground_truth" / f"{k}.yaml") for k in TASKS}


@pytest.fixture(scope="module")
def tol():
    return load_tolerances()


# ----------------------------------------------------------------------------- quaternions


def test_huge_quaternion_is_its_unit_direction_not_the_identity():
    # (1, 1, 0, 0)/sqrt 2 = (cos 45, sin 45, 0, 0): a 90 deg roll; 1e308 * 1e308 overflowed to inf before
    assert quat_to_rpy([1e308, 1e308, 0, 0]) == pytest.approx((90, 0, 0))
    assert quat_to_rpy([10**400, 10**400, 0, 0]) == pytest.approx((90, 0, 0))  # ints beyond float range


@pytest.mark.parametrize("q", [[1e-320, 0, 0, 0], [5e-324, 0, 0, 0], [1e-200, 0, 0, 0], [-1e-320, 0, 0, 0]])
def test_tiny_and_subnormal_quaternions_are_the_identity(q):
    # before: the norm (squares underflow to 0) was < 1e-9 and the brick was refused as "zero norm"
    assert quat_to_rpy(q) == (0.0, 0.0, 0.0)


def test_subnormal_quaternion_keeps_its_direction():
    # 5e-324 is the smallest subnormal; (s, s, 0, 0) is the same 90 deg roll as (1, 1, 0, 0)
    assert quat_to_rpy([5e-324, 5e-324, 0, 0]) == pytest.approx((90, 0, 0))


@pytest.mark.parametrize("q", [[0, 0, 0, 0], [0.0, -0.0, 0, 0]])
def test_zero_quaternion_is_refused(q):
    with pytest.raises(ValueError, match="zero norm"):
        quat_to_rpy(q)


@pytest.mark.filterwarnings("ignore:Gimbal lock")  # those examples are skipped below
@given(st.lists(st.floats(-1, 1), min_size=4, max_size=4).filter(lambda q: max(map(abs, q)) > 1e-3),
       st.integers(-1000, 1000))
def test_quat_to_rpy_agrees_with_scipy_at_any_scale(q, k):
    # scaling by 2**k is exact (no component leaves the normal range for these k and |q| >= 1e-3 * 2**-1000 >
    # 2**-1022... except when it does: then skip), so the rotation must not change
    scaled = [math.ldexp(c, k) for c in q]
    if any(c != 0 and (abs(c) < 2.3e-308 or math.isinf(c)) for c in scaled):
        return
    r = Rotation.from_quat([q[1], q[2], q[3], q[0]])  # scipy is scalar-last
    roll, pitch, yaw = r.as_euler("xyz", degrees=True)  # extrinsic x, y, z: R = Rz Ry Rx
    if abs(pitch) > 89:  # gimbal lock: roll and yaw are not unique
        return
    got = quat_to_rpy(scaled)
    assert got[1] == pytest.approx(pitch, abs=1e-7)
    for a, b in ((got[0], roll), (got[2], yaw)):
        assert abs((a - b + 180) % 360 - 180) < 1e-7


# ----------------------------------------------------------------------------- the loader's located lines


BASE = "blocks:\n- {type: brick_4x2, color: green, pos: [0.0, 0.148, 0.0], rotation: [0, 0, 0]}\n"


@pytest.mark.parametrize("text,where,words", [
    (BASE.replace("pos: [0.0,", "pos: [.nan,"), "$.blocks[0].pos[0]", "finite number, got nan"),
    (BASE.replace("pos: [0.0,", "pos: [-.inf,"), "$.blocks[0].pos[0]", "finite number, got -inf"),
    (BASE.replace("0.148", "true"), "$.blocks[0].pos[1]", "finite number, got True"),
    (BASE.replace("0.148", "1e-3"), "$.blocks[0].pos[1]", "YAML reads 1e-3 as text"),
    (BASE.replace("0.148", "1000.5"), "$.blocks[0].pos[1]", "within +-1000 (metres), got 1000.5"),
    (BASE.replace("0.148", "1" + "0" * 400), "$.blocks[0].pos[1]", "an integer of 401 digits"),
    (BASE.replace("rotation: [0, 0, 0]", "rotation: [0, .nan, 0]"), "$.blocks[0].rotation[1]", "got nan"),
    (BASE.replace("rotation: [0, 0, 0]", "quat: [1, 0, .inf, 0]"), "$.blocks[0].quat[2]", "got inf"),
    (BASE.replace("rotation: [0, 0, 0]", "quat: [0, 0, 0, -0.0]"), "$.blocks[0].quat", "zero norm"),
    (BASE + "timing: {wall_s: 1.0e+10}\n", "$.timing.wall_s", "at most 1e+09"),
    (BASE + "timing: {wall_s: .inf}\n", "$.timing.wall_s", "non-negative number of seconds"),
    (BASE + "timing: {planning_s: false}\n", "$.timing.planning_s", "got False"),
    (BASE + "robot_contact: 0\n", "$.robot_contact", "true or false"),
])
def test_bad_numbers_are_one_located_error(text, where, words):
    with pytest.raises(FinalStateError) as info:
        final_state_from_document(load_yaml_text(text, "fs.yaml"))
    msg = str(info.value)
    assert info.value.path == where and msg.startswith("fs.yaml:") and words in msg and "\n" not in msg


def test_too_many_bricks_is_refused_like_the_schema():
    doc = {"blocks": [{"type": "brick_2x2", "color": "red", "pos": [0, 0, 0], "rotation": [0, 0, 0]}
                      for _ in range(1001)]}  # separate dicts: the same one would be a YAML alias
    with pytest.raises(FinalStateError, match="at most 1000 bricks"):
        final_state_from_document(load_yaml_text(yaml.safe_dump(doc), "fs.yaml"))
    assert validate_final_state(doc) != []


def test_huge_int_angles_are_reduced_exactly():
    # 360 * 10**400 + 90 is 90 modulo 360; float() of it would overflow, float(10**20 + 90) would drop the 90
    text = BASE.replace("rotation: [0, 0, 0]", f"rotation: [0, {360 * 10**20}, {360 * 10**400 + 90}]")
    fs = final_state_from_document(load_yaml_text(text, "fs.yaml"))
    assert fs.blocks[0].rotation == (0, 0.0, 90.0)


# ----------------------------------------------------------------------------- scoring


def test_huge_and_tiny_quaternions_score_like_unit_ones(tasks, profile, tol, tmp_path):
    task = tasks["tier3/task_010"]
    doc = _exact_doc(task)
    for scale in (1e308 / 2, 1e-320, 5e-324, 10**400, -3):
        for b, t in zip(doc["blocks"], task.blocks):
            b.pop("rotation", None)
            b["quat"] = _quat_of_yaw(t.yaw, scale)
        # subnormal scales keep few digits (5e-324 is one bit), but the released yaws (multiples of 90
        # deg) have components 0, +-1 or +-sqrt(1/2) and survive
        row = score_task(task, load_final_state(_write(tmp_path, doc)), profile, tol)
        assert row.success and row.accuracy == 1.0, (scale, row.failures)


@SETTINGS
@given(task_key=st.sampled_from(TASKS), data=st.data())
def test_arbitrary_numbers_score_as_their_normal_form_or_are_refused(tasks, profile, tol, tmp_path, task_key, data):
    task = tasks[task_key]
    doc = _exact_doc(task)
    n = len(doc["blocks"])
    for _ in range(data.draw(st.integers(1, 3))):
        i = data.draw(st.integers(0, n - 1))
        b = doc["blocks"][i]
        field = data.draw(st.sampled_from(["pos", "rotation", "quat", "timing", "robot_contact"]))
        if field == "quat":  # the target's yaw as a quaternion of arbitrary magnitude, maybe perturbed
            b.pop("rotation", None)
            scale = data.draw(numbers)
            b["quat"] = _quat_of_yaw(task.blocks[i].yaw, scale)
            if data.draw(st.booleans()):
                b["quat"][data.draw(st.integers(0, 3))] = data.draw(numbers)
        elif field in ("pos", "rotation"):
            key = field if field in b else "pos"
            b[key][data.draw(st.integers(0, 2))] = data.draw(numbers)
        elif field == "timing":
            doc["timing"][data.draw(st.sampled_from(["planning_s", "wall_s", "sim_s"]))] = data.draw(numbers)
        else:
            doc["robot_contact"] = data.draw(st.one_of(st.booleans(), numbers))
    path = _write(tmp_path, doc)
    try:
        row = score_task(task, load_final_state(path), profile, tol)
    except WbmError as exc:
        assert isinstance(exc, FinalStateError)
        assert str(path) in str(exc) and "$." in str(exc) and "\n" not in str(exc)
        event("refused")
        return
    event("accepted, success" if row.success else "accepted, failure")
    same = score_task(task, load_final_state(_write(tmp_path, _normalised(doc), "normal.yaml")), profile, tol)
    assert _metrics(row) == _metrics(same)


# ----------------------------------------------------------------------------- schema and loader agree


def _schema_extras_ok(doc) -> bool:
    """What the loader checks and a JSON Schema cannot: finite floats (JSON has no NaN/Infinity), a
    non-zero quaternion, unique names."""
    def finite(v):
        return not isinstance(v, float) or math.isfinite(v)

    for b in doc["blocks"]:
        if not all(finite(c) for k in ("pos", "rotation", "quat") for c in b.get(k, [])):
            return False
        if "quat" in b and all(c == 0 for c in b["quat"]):
            return False
    names = [b["name"] for b in doc["blocks"] if "name" in b]
    return len(names) == len(set(names)) and all(finite(v) for v in (doc.get("timing") or {}).values())


brick_docs = st.fixed_dictionaries(
    {"type": st.just("brick_2x2"), "color": st.just("red"),
     "pos": st.lists(numbers, min_size=2, max_size=4)},
    optional={"name": st.sampled_from(["a", "b"]), "rotation": st.lists(numbers, min_size=3, max_size=3),
              "quat": st.lists(numbers, min_size=3, max_size=4)})
final_docs = st.fixed_dictionaries(
    {"blocks": st.lists(brick_docs, max_size=3)},
    optional={"timing": st.one_of(st.none(), st.fixed_dictionaries({}, optional={
        "planning_s": numbers, "wall_s": numbers, "sim_s": st.one_of(st.none(), numbers)})),
        "robot_contact": st.one_of(st.none(), st.booleans(), numbers)})


@settings(max_examples=300, deadline=None)
@given(final_docs)
def test_schema_accepts_exactly_what_the_loader_accepts(doc):
    text = yaml.safe_dump(doc)
    try:
        final_state_from_document(load_yaml_text(text, "fs.yaml"))
        loader = True
    except FinalStateError:
        loader = False
    data = load_yaml_text(text, "fs.yaml").data
    schema = validate_final_state(data) == []
    event(f"loader {'accepts' if loader else 'refuses'}")
    assert loader == (schema and _schema_extras_ok(data)), validate_final_state(data)
