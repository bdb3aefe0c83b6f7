"""Bundled MuJoCo runner: physical Duplo scenes, the Franka Panda (or an idealised mocap hand), a plan executor, scored runs.

The only package that imports mujoco (lazily, inside functions; ``MUJOCO_GL`` defaults to ``egl`` so
pictures work without a display). Bricks hold by stud physics alone: no teleporting, snapping, welds or
kinematic attachment. Layers, each importing only those before it:

- :mod:`.world`: the task's scene (table, plates, bricks, cameras) with a robot attached, the simulation
  parameters (``wbm_gen/data/sim.yaml``), physics checks, pictures;
- :mod:`.robots`: one :class:`~.robots.base.Robot` interface, the Panda and the mocap hand, a registry by name;
- :mod:`.control`: the arm's and the hand's 20 Hz delta-pose controllers, the motion commands, and the motion
  driver that turns an executor's commands into one action per tick;
- :mod:`.sensors`: the whitelisting simulator view a robot sees through, perception, cameras;
- :mod:`.executor`: the plan executor, a decision process (a generator of commands), its geometry and outcomes;
- :mod:`.run`: the runner (run, final state, score, tables), the event monitor, failure triage.

Driving the scene with the executor, as the runner does::

    from wbm_gen.model import load_profile, load_task
    from wbm_gen.planner import solve
    from wbm_gen.sim import Executor, MotionDriver, drive, load_sim_params, make_perception, make_robot, make_scene

    task, profile, params = load_task("ground_truth/tier1/task_001.yaml"), load_profile(), load_sim_params()
    scene = make_scene(task, profile, params)       # the Panda at the profile's base, bricks on the pick plates
    robot = make_robot(scene)                       # it sees only its own joints, sensors and sites
    driver = MotionDriver(robot.spec(), params, make_perception("oracle", scene), robot.planner())
    driver.start(Executor(driver.state, task, profile, params).run_plan(solve(task)))
    outcomes = drive(driver, robot.proprioception, robot.step)   # one action per 20 Hz tick
"""

from .control.driver import MotionDriver, drive
from .executor.outcome import StepOutcome
from .executor.process import Executor
from .robots import make_robot, make_scene
from .robots.base import Robot
from .run.runner import RunRecord, final_state_of, render_table, run_files, run_task, summary_rows
from .sensors.perception import NoisyPerception, Perception, make_perception
from .world.params import SimParams, load_sim_params, with_overrides
from .world.scene import Scene, build_scene

__all__ = ["Executor", "MotionDriver", "NoisyPerception", "Perception", "Robot", "RunRecord", "Scene", "SimParams",
           "StepOutcome", "build_scene", "drive", "final_state_of", "load_sim_params", "make_perception",
           "make_robot", "make_scene", "render_table", "run_files", "run_task", "summary_rows",
           "with_overrides"]
