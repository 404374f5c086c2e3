# owned by the world work package; library target fleetmap::world
