# The sweep driver's sources are added to granclock_app here (issue #3).
