# Bad --pose values must give exit status 2 and an error naming the flag and the value.
#   cmake -DFLEETMAP=<binary> -DWORLD=<world file> -DOUT=<dir> -DINSIDE=<X,Y,THETA in a wall>
#         -P render_bad_pose.cmake
foreach(var FLEETMAP WORLD OUT INSIDE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "render_bad_pose.cmake: -D${var}=... is required")
  endif()
endforeach()
set(bad "1,2" "1,2,3,4" "a,b,c" "nan,0,0" "1,inf,0" "1e9,0,0" "${INSIDE}" "")
foreach(pose IN LISTS bad)
  execute_process(COMMAND "${FLEETMAP}" render --world "${WORLD}" --out "${OUT}" "--pose=${pose}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "--pose='${pose}': exit status ${rc}, expected 2\n${out}\n${err}")
  endif()
  if(NOT err MATCHES "--pose")
    message(FATAL_ERROR "--pose='${pose}': stderr does not name the flag:\n${err}")
  endif()
  string(FIND "${err}" "'${pose}'" at)
  if(NOT pose STREQUAL "" AND at EQUAL -1)
    message(FATAL_ERROR "--pose='${pose}': stderr does not quote the value:\n${err}")
  endif()
endforeach()
message(STATUS "every bad --pose gave exit status 2 naming the flag")

# The scale flag is checked the same way.
foreach(px 0 -3 nan 1e9)
  execute_process(COMMAND "${FLEETMAP}" render --world "${WORLD}" --out "${OUT}" "--px-per-m=${px}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "--px-per-m")
    message(FATAL_ERROR "--px-per-m=${px}: exit status ${rc}, expected 2 naming the flag\n${err}")
  endif()
endforeach()
