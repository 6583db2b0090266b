add_wallslam_plugin(explore_report SOURCES explore_report.cpp explore_drawing.cpp LIBRARIES wallslam::world wallslam::canvas)
