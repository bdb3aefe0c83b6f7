"""The task's world: parameters, its composition (table, plates, bricks, lights, cameras), the compiled scene, physics checks, pictures."""
