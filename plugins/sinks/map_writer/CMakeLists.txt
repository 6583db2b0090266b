add_wallslam_plugin(map_writer SOURCES map_writer.cpp map_drawing.cpp LIBRARIES wallslam::world wallslam::canvas)
