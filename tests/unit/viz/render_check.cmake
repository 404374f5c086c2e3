# Runs `fleetmap render` on a world and checks its outputs (CTest, label integration).
#   cmake -DFLEETMAP=<binary> -DWORLD=<world file> -DOUT=<dir> -DPOSE=<X,Y,THETA> -P render_check.cmake
# Two runs: with the default pose (OUT/default) and at POSE, a pose that sees walls (OUT/pose).
# Each must exit 0, write world.svg and scan.svg, report both paths, and draw the obstacles;
# the POSE run's scan.svg must stroke FULL edges blue and FREE edges red over a yellow region.
foreach(var FLEETMAP WORLD OUT POSE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "render_check.cmake: -D${var}=... is required")
  endif()
endforeach()

function(count_matches out regex text)
  string(REGEX MATCHALL "${regex}" found "${text}")
  list(LENGTH found n)
  set(${out} ${n} PARENT_SCOPE)
endfunction()

function(render dir)
  file(REMOVE_RECURSE "${dir}")
  execute_process(COMMAND "${FLEETMAP}" render --world "${WORLD}" --out "${dir}" ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "fleetmap render ${ARGN} exited with ${rc}:\n${out}\n${err}")
  endif()
  foreach(name world.svg scan.svg)
    if(NOT EXISTS "${dir}/${name}")
      message(FATAL_ERROR "missing ${dir}/${name}")
    endif()
    file(READ "${dir}/${name}" text)
    if(NOT text MATCHES "^<\\?xml" OR NOT text MATCHES "<svg xmlns=\"http://www.w3.org/2000/svg\"")
      message(FATAL_ERROR "${dir}/${name} is not an SVG document")
    endif()
    if(NOT err MATCHES "wrote [^\n]*${name}")
      message(FATAL_ERROR "fleetmap render did not report where ${name} was written:\n${err}")
    endif()
    count_matches(obstacles "<path[^>]*fill=\"#9e9e9e\"" "${text}")
    if(obstacles LESS 10)
      message(FATAL_ERROR "${dir}/${name} draws only ${obstacles} obstacles")
    endif()
  endforeach()
endfunction()

render("${OUT}/default")
render("${OUT}/pose" "--pose=${POSE}")
file(READ "${OUT}/pose/scan.svg" scan_svg)
count_matches(full "<line[^>]*stroke=\"#0050ff\"" "${scan_svg}")
count_matches(free "<line[^>]*stroke=\"#e00000\"" "${scan_svg}")
count_matches(fill "<path[^>]*fill=\"#ffe600\"" "${scan_svg}")
# One line of each colour is the legend's swatch; the region's edges add the rest.
if(full LESS 2 OR free LESS 2 OR NOT fill EQUAL 1)
  message(FATAL_ERROR "scan.svg at ${POSE}: ${full} blue lines, ${free} red lines, ${fill} yellow regions")
endif()
message(STATUS "render ok: ${full} blue and ${free} red lines at ${POSE}")
