add_wallslam_plugin(wall_snapshots SOURCES wall_snapshots.cpp LIBRARIES wallslam::canvas)
