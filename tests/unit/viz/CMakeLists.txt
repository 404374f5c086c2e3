fleetmap_add_test(viz_test
  SOURCES svg_test.cpp scene_test.cpp
  LINKS fleetmap::viz LABEL unit)

# `fleetmap render` end to end on a real KTH floor plan (Aydemir et al., IROS 2012).
if(TARGET fleetmap)
  set(render_world ${PROJECT_SOURCE_DIR}/config/worlds/kth/50041193.world)
  add_test(NAME viz_render_kth
    COMMAND ${CMAKE_COMMAND} -DFLEETMAP=$<TARGET_FILE:fleetmap> -DWORLD=${render_world}
            -DOUT=${PROJECT_BINARY_DIR}/test_output/viz/render_kth -DPOSE=5,31,0
            -P ${CMAKE_CURRENT_SOURCE_DIR}/render_check.cmake)
  # POSE stands in a room of that floor (its walls in range); INSIDE lies in its west outer wall.
  add_test(NAME viz_render_bad_pose
    COMMAND ${CMAKE_COMMAND} -DFLEETMAP=$<TARGET_FILE:fleetmap> -DWORLD=${render_world}
            -DOUT=${PROJECT_BINARY_DIR}/test_output/viz/render_bad_pose -DINSIDE=-31.7,0,0
            -P ${CMAKE_CURRENT_SOURCE_DIR}/render_bad_pose.cmake)
  set_tests_properties(viz_render_kth viz_render_bad_pose PROPERTIES LABELS integration TIMEOUT 120)
endif()
