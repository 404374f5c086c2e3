# planner selection library (being written)
