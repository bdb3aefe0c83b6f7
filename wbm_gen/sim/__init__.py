"""Bundled MuJoCo runner: physical Duplo scenes, the Franka Panda (or an idealised mocap hand), a plan executor, scored runs.

The only package that imports mujoco (lazily, inside functions; ``MUJOCO_GL``
defaults to ``egl`` so pictures work without a display). Bricks hold by stud
physics alone: no teleporting, snapping, welds or kinematic attachment.

Driving the scene with your own executor or policy::

    from wbm_gen.model import load_task
    from wbm_gen.sim import GripperControl, build_scene

    scene = build_scene(load_task("ground_truth/tier1/task_001.yaml"))   # bricks on the pick plates
    hand = GripperControl(scene)            # mocap-driven Franka-Hand-like gripper
    pos, quat = scene.brick_pose("4x2_brick_1")   # ground truth; an executor uses a Perception instead
    hand.move_to((pos[0], pos[1], 0.15), yaw=0.0)  # hand origin = fingertips' lower end, centred
    hand.open(0.068); hand.move_to((pos[0], pos[1], pos[2] + 0.0191 - 0.012))
    hand.grip(0.0638)                       # spring grip of ``gripper.grip_force`` N per finger
    ...; scene.run_for(1.0)                 # let it settle
    final = [scene.brick_observed(n) for n in scene.bricks]   # Brick poses for a FinalState

The Panda is driven the same way: ``build_panda_scene(task)`` and ``PandaControl(scene)`` (the hand's
interface, through the 20 Hz delta-pose controller of :mod:`.controller`).

Modules: :mod:`.params` (``wbm_gen/data/sim.yaml``), :mod:`.scene` (MJCF from the
catalog), :mod:`.gripper`, :mod:`.robot` (the Panda's model), :mod:`.controller`, :mod:`.panda`,
:mod:`.reach` (reachability), :mod:`.executor` (the paper's state machine), :mod:`.triage`,
:mod:`.perception` (oracle / noisy brick poses), :mod:`.events` (the runner's monitor),
:mod:`.runner` (run, final state, score, tables), :mod:`.render`, :mod:`.physics`
(clutch force, drift, speed), :mod:`.episode` (a policy-driven episode with cameras, for
:mod:`wbm_gen.env`), :mod:`.observed` (the executor's robot driven by observations: the scripted policy).
"""

from .executor.process import Executor, StepOutcome
from .robots.mocap_hand import GripperControl, Robot
from .world.params import SimParams, load_sim_params, with_overrides
from .sensors.perception import NoisyPerception, Perception, make_perception
from .run.runner import RunRecord, final_state_of, render_table, run_files, run_task, summary_rows
from .world.scene import Scene, build_scene

__all__ = ["Executor", "GripperControl", "NoisyPerception", "Perception", "Robot", "RunRecord", "Scene", "SimParams",
           "StepOutcome", "make_perception",
           "build_scene", "final_state_of", "load_sim_params", "render_table", "run_files", "run_task",
           "summary_rows", "with_overrides"]
