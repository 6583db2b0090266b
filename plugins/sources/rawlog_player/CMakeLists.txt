add_wallslam_plugin(rawlog_player SOURCES rawlog_player.cpp LIBRARIES wallslam::mrpt wallslam::sources_common)
