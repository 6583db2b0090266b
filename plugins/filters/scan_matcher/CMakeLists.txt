add_library(wallslam_scan_matching SHARED point_to_line_icp.cpp motion_noise_scale.cpp scan_matcher_parameters.cpp
  laser_mount_estimate.cpp carmen_laser_mount.cpp)
add_library(wallslam::scan_matching ALIAS wallslam_scan_matching)
target_include_directories(wallslam_scan_matching PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
# carmen: the mount of a log that does not state it (carmen_laser_mount.hpp).
target_link_libraries(wallslam_scan_matching PUBLIC wallslam::core wallslam::carmen)
install(TARGETS wallslam_scan_matching LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_wallslam_plugin(scan_matcher SOURCES scan_matcher_plugin.cpp LIBRARIES wallslam::scan_matching wallslam::features)
