add_wallslam_plugin(carmen_player SOURCES carmen_player.cpp LIBRARIES wallslam::carmen wallslam::scan_matching)
