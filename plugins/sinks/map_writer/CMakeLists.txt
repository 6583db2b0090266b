add_wallslam_plugin(map_writer SOURCES map_writer.cpp map_drawing.cpp LIBRARIES wallslam::sim ${OpenCV_LIBS})
target_include_directories(wallslam_plugin_map_writer SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
