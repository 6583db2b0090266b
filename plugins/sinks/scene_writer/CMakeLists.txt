add_wallslam_plugin(scene_writer SOURCES scene_writer.cpp LIBRARIES mrpt::opengl)
