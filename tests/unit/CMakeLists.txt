# One subdirectory per library, mirroring shared/ (STYLE.md).
foreach(dir geometry common io world sim perception map planner agent viz dds config tools exploration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
