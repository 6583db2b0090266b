add_wallslam_plugin(graph SOURCES graph_plugin.cpp LIBRARIES wallslam::explore)
