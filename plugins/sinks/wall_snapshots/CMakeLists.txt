add_wallslam_plugin(wall_snapshots SOURCES wall_snapshots.cpp LIBRARIES ${OpenCV_LIBS})
target_include_directories(wallslam_plugin_wall_snapshots SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
