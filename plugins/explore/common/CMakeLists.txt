# What every explorer shares: the explorer node and its parts (surroundings,
# motion control, way home), avoidance, fat scans, choices, edge travel, the
# occupancy grid and its planner. Strategy-only code lives in its
# explorer's folder.
add_library(wallslam_explore SHARED obstacle_memory.cpp avoidance.cpp fat_scan.cpp edge_frame.cpp choices.cpp
  surroundings.cpp motion_control.cpp way_home.cpp explore_parameters.cpp explore_node.cpp edge_travel.cpp
  occupancy_grid.cpp frontiers.cpp)
add_library(wallslam::explore ALIAS wallslam_explore)
target_include_directories(wallslam_explore PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_explore PUBLIC wallslam::core)
install(TARGETS wallslam_explore LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
