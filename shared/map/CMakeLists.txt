# map library (being written)
