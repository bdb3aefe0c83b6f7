"""Runs: the runner (run a task, its final state and score, batches), run records and tables, the event monitor, failure triage."""
