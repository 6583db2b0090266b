find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Where tests find the source tree (share/ data, the read-only datasets next
# to the project) and the built CLI.
set(TEST_DEFINITIONS
  WALLSLAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  WALLSLAM_BINARY_DIR="${CMAKE_BINARY_DIR}"
  WALLSLAM_CLI="$<TARGET_FILE:wallslam>")

add_library(wallslam_test_support STATIC support/test_support.cpp)
target_include_directories(wallslam_test_support PUBLIC support)
target_link_libraries(wallslam_test_support PUBLIC wallslam::core GTest::gtest)
target_compile_definitions(wallslam_test_support PUBLIC ${TEST_DEFINITIONS})

file(GLOB UNIT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
add_executable(wallslam_unit_tests ${UNIT_TESTS})
target_link_libraries(wallslam_unit_tests PRIVATE wallslam_test_support wallslam::mrpt wallslam::sim
  wallslam::dead_reckoning wallslam::scan_matching wallslam::walls wallslam::endpoints wallslam::ekf wallslam::cekf wallslam::explore
  wallslam_decision_machine wallslam_explore_graph wallslam::carmen wallslam::canvas wallslam::sources_common wallslam_octomap_cells wallslam_pose_consistency
  GTest::gtest_main GTest::gmock yaml-cpp wallslam_mutator)
add_dependencies(wallslam_unit_tests wallslam)
gtest_discover_tests(wallslam_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

file(GLOB INTEGRATION_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/integration/*.cpp")
add_executable(wallslam_integration_tests ${INTEGRATION_TESTS})
target_link_libraries(wallslam_integration_tests PRIVATE wallslam_test_support wallslam::mrpt
  wallslam::ekf wallslam::cekf GTest::gtest_main mrpt::opengl ${OCTOMAP_LIBRARIES})
target_include_directories(wallslam_integration_tests SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
add_dependencies(wallslam_integration_tests wallslam)
gtest_discover_tests(wallslam_integration_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 LABELS integration)

# A plugin built outside the tree against the installed package.
add_test(NAME out_of_tree_plugin
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DBINARY_DIR=${CMAKE_BINARY_DIR}
    -DWORK_DIR=${CMAKE_BINARY_DIR}/out_of_tree_test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin/run_test.cmake)
set_tests_properties(out_of_tree_plugin PROPERTIES TIMEOUT 600 LABELS integration)

add_library(wallslam_bench_support STATIC bench/support/wall_baselines.cpp)
target_link_libraries(wallslam_bench_support PUBLIC wallslam::walls ${OpenCV_LIBS})
target_include_directories(wallslam_bench_support SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

file(GLOB BENCHMARKS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp")
foreach(src IN LISTS BENCHMARKS)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_include_directories(${name} PRIVATE bench)
  target_link_libraries(${name} PRIVATE wallslam_test_support wallslam::sim wallslam::walls wallslam::endpoints
    wallslam::dead_reckoning wallslam::ekf wallslam::cekf wallslam_bench_support benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE ${TEST_DEFINITIONS})
  # Benchmarks run in full by hand; the suite only checks they start and finish.
  # Every benchmark once, but the city-sized maps (`/5000`): their memory is for `make bench`.
  add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.001 --benchmark_filter=-/5000$)
  set_tests_properties(${name}_smoke PROPERTIES TIMEOUT 300 LABELS bench)
endforeach()

# The wall extractor against the simulator's truth (a development tool).
add_executable(eval_features bench/eval_features/eval_features.cpp bench/eval_features/feature_evaluation.cpp)
target_link_libraries(eval_features PRIVATE wallslam::sim wallslam::walls wallslam::endpoints CLI11::CLI11)
add_test(NAME eval_features_smoke
  COMMAND eval_features ${CMAKE_SOURCE_DIR}/share/worlds/test_yard.yaml --route ${CMAKE_SOURCE_DIR}/share/worlds/test_yard_route.yaml --scans 40)
set_tests_properties(eval_features_smoke PROPERTIES TIMEOUT 300 LABELS bench
  PASS_REGULAR_EXPRESSION "\"recall\"")
add_subdirectory(fuzz)
