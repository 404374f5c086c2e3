# idl: the service's wire types, generated from fleetmap.idl by fastddsgen 2.3 at build time.
# Generated code is never committed; it lands in <build>/idl/generated/fleetmap/idl/ and code
# includes it as "fleetmap/idl/fleetmap.h" and "fleetmap/idl/fleetmapPubSubTypes.h" (through
# shared/dds/idl_types.hpp). Only shared/dds and node code may include it; cores never do.
# The generated sources are not ours: they build without fleetmap's -Werror, and their include
# directory is SYSTEM so that our own targets keep -Werror when they include the headers.
set(FLEETMAP_IDL_FILE ${CMAKE_CURRENT_SOURCE_DIR}/fleetmap.idl)
set(FLEETMAP_IDL_ROOT ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(FLEETMAP_IDL_OUT ${FLEETMAP_IDL_ROOT}/fleetmap/idl)
set(FLEETMAP_IDL_TMP ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen_tmp)
set(FLEETMAP_IDL_OUTPUTS
  ${FLEETMAP_IDL_OUT}/fleetmap.h
  ${FLEETMAP_IDL_OUT}/fleetmap.cxx
  ${FLEETMAP_IDL_OUT}/fleetmapPubSubTypes.h
  ${FLEETMAP_IDL_OUT}/fleetmapPubSubTypes.cxx)

# fastddsgen refuses an output directory that does not exist, so make it first.
add_custom_command(
  OUTPUT ${FLEETMAP_IDL_OUTPUTS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FLEETMAP_IDL_OUT} ${FLEETMAP_IDL_TMP}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -d ${FLEETMAP_IDL_OUT} -t ${FLEETMAP_IDL_TMP}
          ${FLEETMAP_IDL_FILE}
  DEPENDS ${FLEETMAP_IDL_FILE}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "fastddsgen: generating C++ types from idl/fleetmap.idl"
  VERBATIM)

add_library(fleetmap_idl STATIC
  ${FLEETMAP_IDL_OUT}/fleetmap.cxx
  ${FLEETMAP_IDL_OUT}/fleetmapPubSubTypes.cxx)
add_library(fleetmap::idl ALIAS fleetmap_idl)
target_include_directories(fleetmap_idl SYSTEM PUBLIC ${FLEETMAP_IDL_ROOT})
target_compile_features(fleetmap_idl PUBLIC cxx_std_20)
target_link_libraries(fleetmap_idl PUBLIC fastrtps fastcdr)
set_target_properties(fleetmap_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
