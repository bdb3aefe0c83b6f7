"""Demonstration datasets: episodes from a producer (the env's scripted policy), written as LeRobot v3.0.

One concept per module: :mod:`.episode` (what a producer hands over), :mod:`.lerobot` (the v3.0 writer),
:mod:`.info` (reading a dataset back and checking it against ``meta/info.json``), :mod:`.holdout` (no
target of an evaluation set in the training data), :mod:`.produce` (tasks -> episodes -> dataset, with a
resumable journal) and :mod:`.synthetic` (a kinematic producer without physics, for the writer's tests
and benchmarks). Heavy imports (pyarrow, av, ray) stay inside the functions that need them.
"""
