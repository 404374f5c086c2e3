fleetmap_add_test(dds_conversions_test
  SOURCES conversions_test.cpp serialization_test.cpp profiles_test.cpp domain_ports_test.cpp
    network_interfaces_test.cpp
  LINKS fleetmap::dds LABEL unit)

# Two participants in one process on a per-process domain id, loopback-only profile.
fleetmap_add_test(dds_loopback_test
  SOURCES loopback_test.cpp
  LINKS fleetmap::dds LABEL integration TIMEOUT 60)
