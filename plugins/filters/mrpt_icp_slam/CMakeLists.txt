add_wallslam_plugin(mrpt_icp_slam SOURCES mrpt_icp_slam.cpp LIBRARIES wallslam::wall_slam wallslam::mrpt mrpt::slam mrpt::maps)
