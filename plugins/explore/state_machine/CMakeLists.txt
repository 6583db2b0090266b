add_wallslam_plugin(state_machine SOURCES state_machine_plugin.cpp LIBRARIES wallslam::explore)
