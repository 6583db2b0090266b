add_wallslam_plugin(rawlog_writer SOURCES rawlog_writer.cpp LIBRARIES wallslam::mrpt)
