"""The task's world: the scene composed with MjSpec (table, plates, bricks, cameras) with a robot attached, the simulation parameters, physics checks, pictures."""
