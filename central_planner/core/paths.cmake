# planner paths library (being written)
