# dds: RAII participant / typed writer and reader, return-code conversion, and the one place where
# core messages meet the generated IDL types (conversions*.cpp). Layer "dds" of ARCHITECTURE.md:
# cores never link it. QoS comes from config/dds/fastdds_profiles.xml (topics.hpp names profiles).
fleetmap_add_library(dds
  SOURCES conversions.cpp conversions_planner.cpp domain_ports.cpp network_interfaces.cpp
    participant.cpp return_code.cpp sample_codec.cpp security.cpp
  PUBLIC_LINKS fleetmap::common fleetmap::messages fleetmap::idl fastrtps fastcdr)
