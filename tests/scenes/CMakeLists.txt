# (filled in by the scenes work)
