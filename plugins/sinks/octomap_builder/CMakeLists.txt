add_wallslam_plugin(octomap_builder SOURCES octomap_builder.cpp LIBRARIES ${OCTOMAP_LIBRARIES} wallslam::canvas)
target_include_directories(wallslam_plugin_octomap_builder SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
