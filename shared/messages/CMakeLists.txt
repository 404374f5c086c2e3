add_library(fleetmap_messages INTERFACE)
add_library(fleetmap::messages ALIAS fleetmap_messages)
target_link_libraries(fleetmap_messages INTERFACE fleetmap::geometry)
