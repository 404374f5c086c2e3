add_test(NAME layering_core_is_pure
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_core_layers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering_core_is_pure PROPERTIES LABELS unit)
# The check itself must be able to fail: it must reject a fixture that includes DDS and YAML.
add_test(NAME layering_check_rejects_bad_core
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_core_layers.sh ${PROJECT_SOURCE_DIR}
          tests/layering/fixtures/bad_core)
set_tests_properties(layering_check_rejects_bad_core PROPERTIES LABELS unit WILL_FAIL TRUE)
