# Checks that the installed pcl_ibs package is usable from a separate project:
#   cmake -DBUILD_DIR=<pcl_ibs build> -DSOURCE_DIR=<tests/consumer> -DWORK_DIR=<scratch>
#         -P run_consumer.cmake
# installs BUILD_DIR into WORK_DIR/prefix, configures and builds SOURCE_DIR against that prefix
# in WORK_DIR/build, and runs the consumer. Any failing step is fatal and prints its output.
cmake_minimum_required(VERSION 3.16)

foreach(var BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer.cmake: -D${var}=... is required")
  endif()
endforeach()

set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
# A fresh prefix each time, so files removed from the install rules do not linger and hide a
# broken package; the consumer build dir is kept so reruns are incremental.
file(REMOVE_RECURSE ${prefix})
file(MAKE_DIRECTORY ${WORK_DIR})

# run_step(<name> <command...>): runs the command, fails with its output if it fails.
function(run_step name)
  execute_process(COMMAND ${ARGN}
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "consumer check: step '${name}' failed (${result})\n"
      "command: ${cmd}\n--- stdout ---\n${out}\n--- stderr ---\n${err}")
  endif()
  message(STATUS "consumer check: ${name}: ok")
  set(step_output "${out}${err}" PARENT_SCOPE)
endfunction()

run_step(install ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

if(NOT EXISTS ${prefix}/lib/cmake/pcl_ibs/pcl_ibsConfig.cmake
   AND NOT EXISTS ${prefix}/lib64/cmake/pcl_ibs/pcl_ibsConfig.cmake)
  file(GLOB_RECURSE configs ${prefix}/*Config.cmake)
  message(FATAL_ERROR "consumer check: no pcl_ibsConfig.cmake under ${prefix}/lib*/cmake/pcl_ibs "
    "(found: ${configs})")
endif()

set(configure_args -S ${SOURCE_DIR} -B ${build} -DCMAKE_PREFIX_PATH=${prefix}
  -DCMAKE_BUILD_TYPE=Release)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE_PROGRAM})
endif()
run_step(configure ${CMAKE_COMMAND} ${configure_args})
run_step(build ${CMAKE_COMMAND} --build ${build})

set(consumer_exe ${build}/consumer)
if(NOT EXISTS ${consumer_exe})
  message(FATAL_ERROR "consumer check: the build produced no 'consumer' executable in ${build}")
endif()
run_step(run ${consumer_exe})
message(STATUS "${step_output}")
