# Installs the build tree into a prefix, builds the example plugin against
# it with find_package(wallslam), and runs it through WALLSLAM_PLUGIN_PATH.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(STEP_OUTPUT "${out}" PARENT_SCOPE)
endfunction()

step(${CMAKE_COMMAND} --install "${BINARY_DIR}" --prefix "${WORK_DIR}/prefix")
step(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/out_of_tree_plugin" -B "${WORK_DIR}/build" -G Ninja
     -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix")
step(${CMAKE_COMMAND} --build "${WORK_DIR}/build")

set(ENV{WALLSLAM_PLUGIN_PATH} "${WORK_DIR}/build/plugins")
step("${WORK_DIR}/prefix/bin/wallslam" plugins)
foreach(name scan_stats rawlog_player)
  string(FIND "${STEP_OUTPUT}" "${name}" found)
  if(found EQUAL -1)
    message(FATAL_ERROR "installed wallslam does not list ${name}:\n${STEP_OUTPUT}")
  endif()
endforeach()

set(rawlog "/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog")
if(NOT EXISTS "${rawlog}")
  message(STATUS "SENA rawlog not installed: listed the plugin, did not run it")
  return()
endif()
file(WRITE "${WORK_DIR}/p.yaml" "nodes:
  - { name: source, plugin: rawlog_player, params: { file: \"${rawlog}\" }, publishes: { scan: SCAN } }
  - { name: stats, plugin: scan_stats, subscribes: { scan: SCAN } }
")
step("${WORK_DIR}/prefix/bin/wallslam" run "${WORK_DIR}/p.yaml" --out "${WORK_DIR}/out" -q)
file(READ "${WORK_DIR}/out/scan_stats.txt" stats)
if(NOT stats MATCHES "scans 225")
  message(FATAL_ERROR "unexpected output of the out-of-tree plugin: ${stats}")
endif()
message(STATUS "out-of-tree plugin built, listed and run: ${stats}")
