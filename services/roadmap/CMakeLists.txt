# (filled in by the roadmap work)
