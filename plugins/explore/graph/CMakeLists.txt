# The exploration graph is this explorer's alone (a static library so that
# the unit tests reach it too).
add_library(wallslam_explore_graph STATIC explore_graph.cpp choice_view.cpp)
target_include_directories(wallslam_explore_graph PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_explore_graph PUBLIC wallslam::explore)

add_wallslam_plugin(graph SOURCES graph_plugin.cpp LIBRARIES wallslam_explore_graph)
