# (filled in by the apps work)
