# owned by the perception work package; library target fleetmap::perception
