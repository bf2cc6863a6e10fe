# (filled in by the plan work)
