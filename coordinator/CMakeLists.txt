# (filled in by the coordinator work)
