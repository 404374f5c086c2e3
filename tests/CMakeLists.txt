add_subdirectory(unit)
add_subdirectory(layering)
add_subdirectory(integration)
