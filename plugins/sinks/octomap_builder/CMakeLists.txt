# The scan's cells are this sink's alone (a static library so that the unit
# tests reach them too).
add_library(wallslam_octomap_cells STATIC scan_cells.cpp)
set_target_properties(wallslam_octomap_cells PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(wallslam_octomap_cells PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_include_directories(wallslam_octomap_cells SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(wallslam_octomap_cells PUBLIC ${OCTOMAP_LIBRARIES})

add_wallslam_plugin(octomap_builder SOURCES octomap_builder.cpp LIBRARIES wallslam_octomap_cells wallslam::canvas)
target_include_directories(wallslam_plugin_octomap_builder SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
