add_wallslam_plugin(frontier SOURCES frontier_plugin.cpp LIBRARIES wallslam::explore)
