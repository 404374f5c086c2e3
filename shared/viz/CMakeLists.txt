# owned by the viz work package; library target fleetmap::viz
