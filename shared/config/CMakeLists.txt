# owned by the config work package; library target fleetmap::config
