"""Run tasks end to end: build the scene, execute the plan, settle, write the final state, score it."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any, Callable, Sequence


from ...runtime.pool import check_backend, completed_jobs
from ...model.errors import PlanError, TaskError, UsageError, WbmError
from ...model.final_state import FinalState
from ...model.io import dump_json, refuse_overwrite, write_atomic_many
from ...model.plan import Plan, load_plan
from ...model.profile import WorkspaceProfile, load_profile
from ...model.task import Brick, Task
from ...model.taskset import TaskSet, load_taskset, refuse_target_only, task_key, tier_from_path
from ...validators.precheck import load_checked_task
from ..executor.geometry import pose_errors
from ..executor.outcome import StepOutcome
from .record import ERROR, INFEASIBLE, RAN, ROBOT, RunRecord  # noqa: F401  (re-exported)
from .report import render_table, summary_rows  # noqa: F401  (re-exported)
from ..robots import DEFAULT, ROBOTS, check_robot, make_robot, make_scene  # noqa: F401  (re-exported)
from ..world.params import SimParams, load_sim_params
from ..sensors.perception import (CAMERA, KINDS, NOISY, ORACLE, AssumedNoise, PerceptionSpec,  # noqa: F401  (re-exported)
                                  assumed_noise, perception_spec)
from ..world.layout import jitter_initial  # noqa: F401  (re-exported)
from ...runtime.seeds import episode_seed

#: Cameras of ``run --render``'s before | after picture: the whole scene, then close on the product.
BEFORE_CAMERA, AFTER_CAMERA = "external", "target"



def system_name(perception: str, robot: str = ROBOT) -> str:
    """The final state's ``system``: the runner, its robot and its perception."""
    what = {"hand": "mocap Franka-Hand gripper", "panda": "Franka Panda arm"}[robot]
    return f"wbm-gen mujoco runner ({what}, {perception} perception)"


def physics_with(scene, watcher: Callable[[], None] | None) -> Callable[[], None]:
    """One physics step of ``scene``, then ``watcher`` (the event monitor, a frame recorder), as a robot steps it.

    ``mj_step`` is bound here once, not looked up through ``scene.step`` per step: a robot calls this 25 times per
    20 Hz tick, and the lookup (with its ``MUJOCO_GL`` check) cost a tenth of the step.
    """
    from ..world.scene import import_mujoco

    mj_step, model, data = import_mujoco().mj_step, scene.model, scene.data
    if watcher is None:
        def physics_step() -> None:
            mj_step(model, data)
        return physics_step

    def physics_step() -> None:
        mj_step(model, data)
        watcher()
    return physics_step


def step_truth(scene, step, profile: WorkspaceProfile, tol) -> dict[str, Any]:
    """Diagnostics of a step from the simulator's true state (recorded, never decided on)."""
    from ...model.rotation import tilt_of_quat, yaw_of_quat

    pos, q = scene.brick_pose(step.name)
    exy, ez, eyaw, tilt = pose_errors(step, pos, yaw_of_quat(q), tilt_of_quat(q), profile)
    ok = exy <= tol.planar and abs(ez) <= tol.seat_z and eyaw <= tol.yaw and tilt <= tol.tilt
    return {"error_xy": round(exy, 6), "error_z": round(ez, 6), "error_yaw": round(eyaw, 4), "tilt": round(tilt, 4),
            "within_tolerance": bool(ok)}


def refuse_existing_outputs(key: str, out_dir: str | Path, render: bool) -> None:
    """Raise :class:`OutputExistsError` if any file :func:`run_task` would write for task ``key``
    under ``out_dir`` (``<key>.final.yaml``, ``.run.json``, with ``render`` ``.png``) exists."""
    for suffix in (".final.yaml", ".run.json") + ((".png",) if render else ()):
        refuse_overwrite(Path(out_dir) / (key + suffix))


def find_plan(key: str, plans_dir: Path) -> Path | None:
    """The plan file of task ``key`` under ``plans_dir`` (``solve -o`` layout: ``<key>.plan.yaml|json|yml``;
    else the one plan file anywhere under it with the task's file name)."""
    for suffix in (".plan.yaml", ".plan.json", ".plan.yml"):
        p = plans_dir / (key + suffix)
        if p.is_file():
            return p
    hits = sorted(plans_dir.rglob(key.rsplit("/", 1)[-1] + ".plan.*"))
    return hits[0] if len(hits) == 1 else None


def final_state_of(scene, record: RunRecord, blocks: Sequence[Brick] | None = None,
                   perceived: Sequence[Brick] | None = None) -> FinalState:
    """The observed end state: every brick's simulated pose, the times, and whether the hand touches a brick.

    ``blocks``: the bricks as :meth:`Scene.brick_observed` gives them now, if the caller has them already;
    ``perceived``: the initial layout as the perception first reported it (the scorer's ``perceived_initial``).
    """
    blocks = [scene.brick_observed(n) for n in scene.bricks] if blocks is None else list(blocks)
    return FinalState.from_bricks(record.task, blocks, planning_s=None if record.planning_s is None else round(record.planning_s, 6),
                                  wall_s=round(record.wall_s, 3), robot_contact=bool(scene.hand_touches()),
                                  system=system_name(record.perception.get("name", ORACLE), record.robot),
                                  sim_s=round(float(scene.time), 3), perceived_initial=perceived)


def perception_cameras(spec: PerceptionSpec, profile: WorkspaceProfile, params: SimParams):
    """The scene edit a perception needs: the camera perception's overhead RGB-D camera, else None."""
    if spec.kind != CAMERA:
        return None
    from ..sensors.cameras import add_perception_camera

    return lambda s: add_perception_camera(s, profile, params)


def perceived_layout(scene, seen) -> list[Brick] | None:
    """The perception's first full report as bricks (type and colour from the scene, rotation from the perceived
    yaw), or None before it reported."""
    if not seen:
        return None
    from ..world.compose import spawned_bricks

    src = {b.name: b for b in spawned_bricks(scene.task, scene.spawn)}
    return [Brick(n, src[n].type, src[n].color, tuple(round(float(v), 6) for v in o.pos),
                  (0.0, 0.0, round(float(o.yaw), 4))) for n, o in seen.items()]


def run_task(path: str | Path, plan: Plan | str | Path | None = None, *, profile: WorkspaceProfile | None = None,
             params: SimParams | None = None, out_dir: str | Path | None = None, render: bool = False,
             seed: int | None = None, score: bool = True, force: bool = False,
             on_step: Callable[[StepOutcome], None] | None = None, key: str | None = None,
             perception: str | PerceptionSpec = ORACLE, robot: str = ROBOT,
             assumed: AssumedNoise | None = None) -> RunRecord:
    """Run one ground-truth task in simulation and score it.

    Args:
        path: A task file with ``initial_blocks`` (the release's ``ground_truth`` files).
        plan: A :class:`Plan`, a plan file, or None to solve on the fly.
        profile: Workspace profile.
        params: Simulation parameters.
        out_dir: Where ``<key>.final.yaml``, ``<key>.run.json`` (and pictures) go; None writes nothing.
        render: Also write ``<key>.png``: before (the whole scene, ``external`` camera) | after (close on the
            product, ``target`` camera).
        seed: Jitter the initial layout (see :func:`jitter_initial`); None: none.
        score: Score the final state with :func:`wbm_gen.scoring.score_task`.
        force: Overwrite existing outputs (default: refuse, before simulating).
        on_step: Called with each step's outcome.
        key: Task key naming the outputs (default: :func:`wbm_gen.model.taskset.task_key` of ``path``).
        perception: ``oracle`` (exact poses), ``noisy`` or ``camera``, or a :class:`PerceptionSpec` (a noisy one's
            bias and jitter; see :mod:`..sensors.perception`); its generator comes from ``seed`` (0 when None) and
            the task key.
        robot: ``hand`` (the mocap hand) or ``panda`` (the Panda scene, driven through
            :class:`..robots.panda.Panda`); the executor is the same.
        assumed: The perception errors the executor assumes (default: ``executor.assumed_pose_bias`` and
            ``assumed_pose_jitter`` of ``params``); never the perception's true ones, which a robot does not know.

    Returns:
        The run record; user-caused problems (unreadable task, one that fails the checks a run
        presupposes, a target-only file, corrupt plan, a plan for another task, an existing
        output, a perception option that does not fit, an unknown robot) come back as
        ``status='error'`` with one message, never as exceptions.
    """
    t0 = time.perf_counter()
    p = Path(path)
    rec = RunRecord(key or task_key(p), tier_from_path(p), str(p), ERROR, robot=robot)
    prof = profile or load_profile()
    prm = params or load_sim_params()
    try:
        check_robot(robot)
        spec = perception_spec(perception)
        rec.perception = {**spec.to_dict(), "seed": (0 if seed is None else seed) if spec.kind != ORACLE else None}
        # the executor is told assumed errors, not the perception's true ones (a robot does not know its camera's)
        assumed = AssumedNoise(*assumed) if assumed is not None else assumed_noise(prm)
        rec.perception["assumed_bias_mm"] = round(assumed.bias * 1000.0, 6)
        rec.perception["assumed_jitter_mm"] = round(assumed.jitter * 1000.0, 6)
        if out_dir is not None and not force:
            refuse_existing_outputs(rec.task, out_dir, render)  # before simulating: a refusal costs nothing
        task, plan_obj = _task_and_plan(p, plan, prof, rec)
    except WbmError as exc:
        rec.error = str(exc)
        rec.wall_s = time.perf_counter() - t0
        return rec
    if not plan_obj.certified:
        rec.status = INFEASIBLE
        rec.error = plan_obj.reason.message if plan_obj.reason else "certified infeasible"
        rec.wall_s = time.perf_counter() - t0
        return rec
    # the run's episode 0 of the task: its pick-layout jitter and perception draws are eval's episode 0 with --seed
    ep_seed = episode_seed(seed, rec.task)
    scene = make_scene(jitter_initial(task, None if seed is None else ep_seed, prof), prof, prm, robot,
                       edit=perception_cameras(spec, prof, prm))
    images = []
    if render:
        from ..world.render import render_image

        images.append(render_image(scene, BEFORE_CAMERA))
    from ..sensors.perception import make_perception

    from ..sensors.accuracy import summarise_errors

    seen = make_perception(spec, scene, seed=ep_seed)
    rec.perception["note"] = seen.describe()["note"]
    _execute(scene, task, plan_obj, seen, assumed, rec, on_step)
    # a diagnostic of the perception against the truth, never decided on
    rec.perception["accuracy"] = summarise_errors(seen.errors)
    rec.wall_s = time.perf_counter() - t0
    final = final_state_of(scene, rec, perceived=perceived_layout(scene, seen.first))
    if score:
        from ...scoring import score_task

        try:
            rec.score = score_task(task, final, prof, task=rec.task, tier=rec.tier).to_dict()
        except WbmError as exc:
            rec.error = f"scoring failed: {exc}"
    if out_dir is not None:
        if render:
            from ..world.render import render_image

            images.append(render_image(scene, AFTER_CAMERA))
        _write_outputs(rec, final, images, Path(out_dir), force)
    return rec


def _task_and_plan(p: Path, plan: Plan | str | Path | None, prof: WorkspaceProfile, rec: RunRecord) -> tuple[Task, Plan]:
    """The checked task and its plan (solved, given, or read; it must be this task's): sets ``rec.plan_source``
    and ``rec.planning_s``.

    Raises:
        WbmError: the task fails the run's checks or is target-only, the plan is unreadable or for another task.
    """
    task = load_checked_task(p, prof)
    if task.initial_blocks is None:
        raise TaskError("has no initial_blocks (a target-only solver input): run its ground_truth twin, "
                        "or the release root that holds both", file=str(p), path="$")
    if plan is None:
        from ...planner import solve

        plan_obj, rec.plan_source = solve(task, prof, task_path=str(p)), "solved"
    elif isinstance(plan, Plan):
        plan_obj, rec.plan_source = plan, "given"
    else:
        plan_obj, rec.plan_source = load_plan(plan), str(plan)
    if plan_obj.blocks_sha256 != task.blocks_sha256():
        raise PlanError(f"plan {rec.plan_source} is for another target (blocks_sha256 differs)", file=str(p),
                        hint="solve this task again, or pass the plans folder made for it")
    rec.planning_s = None if plan_obj.planning_ms is None else plan_obj.planning_ms / 1000.0
    return task, plan_obj


def _execute(scene, task: Task, plan: Plan, perception, assumed: AssumedNoise, rec: RunRecord,
             on_step: Callable[[StepOutcome], None] | None) -> None:
    """The executor through the motion driver on the scene's robot, the event monitor watching every physics step;
    fills ``rec``'s steps (with the true state's diagnostics), simulated time, warnings and events."""
    from ...scoring.tolerances import load_tolerances
    from ..control.driver import MotionDriver, drive
    from ..executor.process import Executor
    from .events import EventMonitor

    prof, prm = scene.profile, scene.params
    monitor = EventMonitor(scene)
    watchers = [monitor]
    arm = make_robot(scene, physics_with(scene, lambda: [w() for w in watchers]))
    limits = None
    if hasattr(arm.ctl, "setpoint"):  # an arm with joints (the Panda): a real Franka's limits apply
        from .limits import LimitsMonitor

        limits = LimitsMonitor(scene, arm.ctl)
        watchers.append(limits)
    tol = load_tolerances()

    def after_step(o: StepOutcome) -> None:
        if o.status not in ("missing", "grasp_failed"):
            o.truth = step_truth(scene, plan.steps[o.step - 1], prof, tol)
        if on_step is not None:
            on_step(o)

    driver = MotionDriver(arm.spec(), prm, perception, arm.planner(), on_phase=monitor.phase, on_report=after_step)
    driver.start(Executor(driver.state, task, prof, prm, noise=assumed).run_plan(plan))
    rec.steps = drive(driver, arm.proprioception, arm.step)
    rec.sim_s = scene.time
    rec.physics_warnings = scene.warnings()
    # a step the arm's limits cut back is the limits at work, not something gone wrong: the limits report counts them
    cuts = [e for e in arm.events if e.kind == "cut_back"]
    events = monitor.finish(rec.physics_warnings, [e for e in arm.events if e.kind != "cut_back"])
    if limits is not None:
        rec.limits = limits.report(cuts)
        for ev in limits.events:
            ev.state = monitor.state_at(ev.t0)
        events = sorted(events + limits.events, key=lambda ev: ev.t0)
    rec.events = [ev.to_dict() for ev in events]
    rec.presses = [pr.to_dict() for pr in monitor.presses]
    rec.status = RAN


def _write_outputs(rec: RunRecord, final: FinalState, images: list, out: Path, force: bool) -> None:
    """``<key>.final.yaml``, ``<key>.run.json`` (and ``<key>.png`` of ``images``) as one unit; a failure to write
    turns the record into an error."""
    fpath = out / (rec.task + ".final.yaml")
    rec.final_state = str(fpath)
    if rec.score is not None:
        rec.score["final_state"] = str(fpath)
    files: list[tuple[Path, str | bytes]] = [(fpath, final.dumps())]
    if images:
        from ..world.render import png_bytes, side_by_side

        ipath = out / (rec.task + ".png")
        files.append((ipath, png_bytes(side_by_side(images))))
        rec.images.append(str(ipath))
    files.append((out / (rec.task + ".run.json"), dump_json(rec.to_dict())))
    # one unit: a task's final state never lies on disk without its run record (or the reverse)
    try:
        write_atomic_many(files, force=force)
    except WbmError as exc:  # e.g. a full disk: the run happened, its outputs are not there
        rec.status, rec.error, rec.final_state, rec.images = ERROR, f"outputs not written: {exc}", None, []


def _worker(job: tuple) -> RunRecord:
    path, key, plan, out_dir, render, seed, profile_path, force, params_path, seeing, robot = job
    prof = load_profile(profile_path) if profile_path else None
    prm = load_sim_params(params_path) if params_path else None
    return run_task(path, plan, profile=prof, params=prm, out_dir=out_dir, render=render, seed=seed, force=force,
                    key=key, perception=seeing[0], robot=robot, assumed=seeing[1])


def run_files(paths: Sequence[str | Path] | TaskSet, plans_dir: str | Path | None = None, *, workers: int = 1,
              out_dir: str | Path | None = None, render: bool = False, seed: int | None = None,
              profile_path: str | None = None, force: bool = False,
              progress: Callable[[int, int], None] | None = None,
              sim_params_path: str | None = None, perception: str | PerceptionSpec = ORACLE, robot: str = ROBOT,
              backend: str = "local", ray_address: str | None = None,
              assumed: AssumedNoise | None = None) -> list[RunRecord]:
    """Run every task of a set (its ground-truth files), in ``workers`` processes; records in task order.

    ``paths`` are task files, folders, release roots or globs (see
    :func:`wbm_gen.model.taskset.load_taskset`), or a :class:`TaskSet`: a release root runs each
    task once, from its ``ground_truth`` file. ``profile_path`` / ``sim_params_path`` name a
    workspace profile / simulation-parameter file (None: the shipped ones); each worker loads
    them. A task whose plan file is missing from ``plans_dir`` is an ``error`` record, not a
    silent solve. Outputs are named by task key: ``out_dir/tierN/task_NNN.final.yaml``.
    ``perception``, ``robot``, ``assumed``: as for :func:`run_task`.
    ``backend``: ``local`` (processes) or ``ray`` (one Ray task per task, on a local cluster of ``workers``
    CPUs or the one at ``ray_address``; :mod:`wbm_gen.runtime.pool`); the records are the same either way.

    Raises:
        UsageError: a path is missing, two inputs are the same task, a task is known only from a
            target-only (``benchmark_tasks``) file, ``workers`` < 1, or a perception option that
            does not fit (see :func:`perception_spec`), an unknown ``robot``.
        OutputExistsError: an output of some task exists and ``force`` is False (before anything runs).
        LoadError, ProfileError: ``sim_params_path`` cannot be read or lacks a section (checked
            before any task runs).
    """
    if workers < 1:
        raise UsageError(f"workers must be at least 1, got {workers}")
    check_backend(backend, workers, ray_address)
    spec = perception_spec(perception)  # a bad choice is one usage error, before anything runs
    check_robot(robot)
    if sim_params_path:
        load_sim_params(sim_params_path)
    tasks = paths if isinstance(paths, TaskSet) else load_taskset(paths)
    refuse_target_only(tasks)
    if out_dir is not None and not force:
        for t in tasks:
            refuse_existing_outputs(t.key, out_dir, render)
    jobs = []
    for t in tasks:
        plan = None
        if plans_dir is not None:
            plan = find_plan(t.key, Path(plans_dir)) or Path(plans_dir) / (t.key + ".plan.yaml")  # missing: reported
        jobs.append((str(t.ground_truth), t.key, None if plan is None else str(plan),
                     None if out_dir is None else str(out_dir), render, seed, profile_path, force, sim_params_path,
                     (spec, None if assumed is None else tuple(assumed)), robot))
    out: list[RunRecord | None] = [None] * len(jobs)
    # big tasks first so the last worker is not left with a 12-brick task alone
    order = sorted(range(len(jobs)), key=lambda k: -Path(jobs[k][0]).stat().st_size)
    for done, (k, res) in enumerate(completed_jobs(_worker, jobs, workers=workers, backend=backend,
                                                   ray_address=ray_address,
                                                   order=order if workers > 1 or backend != "local" else None), 1):
        out[k] = res
        if progress:
            progress(done, len(jobs))
    return [r for r in out if r is not None]
