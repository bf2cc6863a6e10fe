# (filled in by the symbolic work)
