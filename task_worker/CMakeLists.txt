# (filled in by the task_worker work)
