"""A kinematic episode producer without physics: the hand flies the certified plan, bricks follow the grip.

It is not a demonstration of anything a robot did (``Episode.detail`` says so): it exists so the dataset
writer, the journal, the backends and the benchmarks can be exercised and timed without the simulator.
Each step of the task's ABD plan becomes waypoints (above the brick's pick pose, down, close, up, above
its target, down, open, up), flown at the delta-pose controller's top speed (5 cm per control step), with
the episode seed's Gaussian jitter (2 mm) on every waypoint; the action is the OSC_POSE command that moves
the hand there (``dx..daz`` in [-1, 1] for 5 cm / 0.5 rad, ``grip`` -1 open / +1 closed). Cameras draw a
top-down picture of the table (a shaded background, the plates, every brick in its colour, the hand) over
the whole workspace (``agentview``) or a 0.3 m window around the hand (any other name).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..model.io import file_sha256
from ..model.taskset import TaskRef
from .episode import Episode

STATE_NAMES = ("eef_x", "eef_y", "eef_z", "eef_yaw", "gripper_width")
#: The controller's largest translation per control step (robosuite OSC_POSE's output_max), m.
MAX_STEP = 0.05
HOME = (0.2, -0.1, 0.25)
OPEN, CLOSED = 0.08, 0.03
RGB = {"red": (200, 30, 30), "blue": (30, 60, 200), "green": (30, 160, 60), "yellow": (230, 200, 30)}
STUD = 0.016


def instruction(n_bricks: int) -> str:
    """The language task of a build with ``n_bricks`` bricks."""
    return f"build the target structure from the {n_bricks} bricks on the pick area"


def _path(waypoints: list[tuple[np.ndarray, float]]) -> tuple[np.ndarray, np.ndarray]:
    """Hand positions (T, 3) and gripper widths (T,) flying through ``waypoints`` at :data:`MAX_STEP` per frame."""
    pos, grip = [waypoints[0][0]], [waypoints[0][1]]
    for target, width in waypoints[1:]:
        d = target - pos[-1]
        k = max(1, int(np.ceil(np.linalg.norm(d) / MAX_STEP)))
        start = pos[-1]
        for j in range(1, k + 1):
            pos.append(start + d * j / k)
            grip.append(width)
    return np.array(pos), np.array(grip)


def _picture(size: int, hand: np.ndarray, bricks: list[tuple[np.ndarray, str, float, float]], window) -> np.ndarray:
    (x0, x1), (y0, y1) = window
    img = np.empty((size, size, 3), np.uint8)
    shade = np.linspace(0, 1, size)[:, None]
    img[...] = (np.array([90, 100, 120]) + shade[..., None] * np.array([60, 50, 40])).astype(np.uint8)[:, :1]
    px = lambda x: int(round((x - x0) / (x1 - x0) * (size - 1)))  # noqa: E731
    py = lambda y: int(round((y1 - y) / (y1 - y0) * (size - 1)))  # noqa: E731

    def box(cx, cy, hx, hy, rgb):
        a, b = sorted((px(cx - hx), px(cx + hx)))
        c, d = sorted((py(cy - hy), py(cy + hy)))
        img[max(c, 0):max(min(d + 1, size), 0), max(a, 0):max(min(b + 1, size), 0)] = rgb

    box(0.0, 0.15, 0.192, 0.192, (200, 200, 190))  # assembly plate
    for (x, y, z), color, hx, hy in sorted(bricks, key=lambda b: b[0][2]):
        lift = min(60, int(z * 400))  # higher bricks drawn lighter: a depth cue a policy can see
        box(x, y, hx, hy, tuple(min(255, c + lift) for c in RGB.get(color, (128, 128, 128))))
    box(hand[0], hand[1], 0.008, 0.008, (20, 20, 20))
    return img


def synthetic_episode(task_ref: TaskRef, episode_seed: int, cameras: tuple[str, ...], size: int, fps: int) -> Episode:
    """One kinematic episode of ``task_ref`` (see the module); a task the planner cannot certify, or one
    without a pick layout, is a failed episode."""
    from ..model.task import load_task
    from ..planner.search import solve

    task = load_task(task_ref.path)
    base = dict(task_key=task_ref.key, tier=task_ref.tier, task_sha256=file_sha256(task_ref.path))
    if task.initial_blocks is None:
        return Episode.failure("the task has no pick layout (a target-only file)", **base)
    plan = dataclasses.replace(solve(task), planning_ms=None)  # the time would make the metadata differ per run
    if not plan.certified:
        return Episode.failure("the planner found no assembly order", plan=plan.to_dict(), **base)
    rng = np.random.default_rng(episode_seed)
    jitter = lambda p: np.asarray(p, float) + rng.normal(0.0, 0.002, 3)  # noqa: E731
    start = {b.name: b for b in task.initial_blocks}
    target = {b.name: b for b in task.blocks}
    waypoints = [(np.asarray(HOME, float), OPEN)]
    segments = []  # (first waypoint index, last, brick name): while held, the brick rides with the hand
    for step in plan.steps:
        a, b = start[step.name].pos, target[step.name].pos
        first = len(waypoints)
        grasp = jitter((a[0], a[1], a[2] + 0.03))
        waypoints += [(jitter((a[0], a[1], a[2] + 0.12)), OPEN), (grasp, OPEN), (grasp, CLOSED)]
        waypoints += [(jitter((a[0], a[1], a[2] + 0.12)), CLOSED), (jitter((b[0], b[1], b[2] + 0.14)), CLOSED),
                      (jitter((b[0], b[1], b[2] + 0.03)), CLOSED)]
        segments.append((first + 2, len(waypoints) - 1, step.name))
        waypoints += [(waypoints[-1][0], OPEN), (jitter((b[0], b[1], b[2] + 0.14)), OPEN)]
    waypoints.append((np.asarray(HOME, float), OPEN))
    hand, width = _path(waypoints)
    # frame of each waypoint in the flown path, to know when each brick is held
    counts = [0]
    for (p, _), (q, _) in zip(waypoints, waypoints[1:]):
        counts.append(counts[-1] + max(1, int(np.ceil(np.linalg.norm(q - p) / MAX_STEP))))
    n = len(hand)
    state = np.zeros((n, len(STATE_NAMES)), np.float32)
    state[:, :3], state[:, 4] = hand, width
    action = np.zeros((n, 7), np.float32)
    action[:-1, :3] = np.clip((hand[1:] - hand[:-1]) / MAX_STEP, -1, 1)
    action[:, 6] = np.where(np.append(width[1:], width[-1]) < OPEN, 1.0, -1.0)
    images: dict[str, list[np.ndarray]] = {c: [] for c in cameras}
    dims = {}
    for bk in task.initial_blocks:
        nx, ny = (int(s) for s in bk.type.rsplit("_", 1)[-1].split("x"))
        hx, hy = nx * STUD / 2, ny * STUD / 2
        dims[bk.name] = (hy, hx) if round(bk.yaw / 90) % 2 else (hx, hy)
    for k in range(n if cameras else 0):
        bricks = []
        for name, bk in start.items():
            where = np.asarray(bk.pos, float)
            for s0, s1, held in segments:
                if held == name and k >= counts[s1]:
                    where = np.asarray(target[name].pos, float)
                elif held == name and counts[s0] <= k < counts[s1]:
                    where = hand[k] - (0, 0, 0.03)
            bricks.append((where, bk.color, *dims[name]))
        for cam in cameras:
            window = ((-0.3, 0.9), (-0.5, 0.5)) if cam == "agentview" else \
                ((hand[k][0] - 0.15, hand[k][0] + 0.15), (hand[k][1] - 0.15, hand[k][1] + 0.15))
            images[cam].append(_picture(size, hand[k], bricks, window))
    return Episode(instruction(len(task.blocks)), state, STATE_NAMES, action,
                   {c: np.stack(v) for c, v in images.items()}, success=True, plan=plan.to_dict(),
                   detail="kinematic (no physics): wbm_gen.demos.synthetic", **base)
