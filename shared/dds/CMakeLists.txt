# owned by the dds work package; library target fleetmap::dds
