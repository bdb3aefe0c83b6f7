"""The plan executor: a decision process (a generator of motion commands), what it believes, its geometry and its step outcomes."""
