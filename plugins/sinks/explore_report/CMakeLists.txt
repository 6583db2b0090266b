add_wallslam_plugin(explore_report SOURCES explore_report.cpp explore_drawing.cpp LIBRARIES wallslam::sim ${OpenCV_LIBS})
target_include_directories(wallslam_plugin_explore_report SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
