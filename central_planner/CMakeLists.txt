# central planner: issue 3 (core) and issue 4 (node)
