# (filled in by the roadmap_worker work)
