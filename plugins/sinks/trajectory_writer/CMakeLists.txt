# The consistency check is this sink's alone (a static library so that the
# unit tests reach it too).
add_library(wallslam_pose_consistency STATIC pose_consistency.cpp)
set_target_properties(wallslam_pose_consistency PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(wallslam_pose_consistency PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_pose_consistency PUBLIC wallslam::core)

add_wallslam_plugin(trajectory_writer SOURCES trajectory_writer.cpp LIBRARIES wallslam_pose_consistency)
