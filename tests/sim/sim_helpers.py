"""Helpers of the simulation tests: drive an executor phase by phase, as the runner does."""

from __future__ import annotations

from wbm_gen.model.profile import load_profile
from wbm_gen.sim import Executor, MotionDriver, Perception, build_scene, drive, load_sim_params, make_robot
from wbm_gen.sim.control.commands import Observe
from wbm_gen.sim.run.events import EventMonitor
from wbm_gen.sim.run.runner import physics_with


def observe_with(ex, perception) -> None:
    """Run the executor's observe phase against ``perception`` (the one command it yields is an Observe)."""
    gen = ex.observe()
    cmd = next(gen)
    assert isinstance(cmd, Observe)
    try:
        gen.send(perception.observe(cmd.names))
    except StopIteration:
        pass


class Wired:
    """The runner's wiring on the hand scene of ``task``: scene, event monitor, robot, driver, executor.

    ``on_phase(scene, state, brick)`` is called at every phase change too (a test's hook).
    """

    def __init__(self, task, profile=None, on_phase=None, scene=None, perception=None, noise=(0.0, 0.0)):
        profile = profile or load_profile()
        params = load_sim_params()
        self.scene = scene or build_scene(task, profile)
        self.monitor = EventMonitor(self.scene)
        self.robot = make_robot(self.scene, physics_with(self.scene, self.monitor))

        def phase(state, brick):
            self.monitor.phase(state, brick)
            if on_phase is not None:
                on_phase(self.scene, state, brick)

        self.driver = MotionDriver(self.robot.spec(), params, perception or Perception(self.scene),
                                   self.robot.planner(), on_phase=phase)
        self.ex = Executor(self.driver.state, task, profile, params, noise=noise)

    def run(self, process):
        """Drive ``process`` (a generator of the executor's) to its end; its return value."""
        self.driver.start(process)
        return drive(self.driver, self.robot.proprioception, self.robot.step)
