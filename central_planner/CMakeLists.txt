# central planner: core in issue 3, DDS node in issue 4 (see README.md here)
