add_wallslam_plugin(trajectory_plot SOURCES trajectory_plot.cpp LIBRARIES wallslam::world wallslam::canvas)
