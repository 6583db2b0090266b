add_wallslam_plugin(trajectory_plot SOURCES trajectory_plot.cpp LIBRARIES wallslam::sim ${OpenCV_LIBS})
target_include_directories(wallslam_plugin_trajectory_plot SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
