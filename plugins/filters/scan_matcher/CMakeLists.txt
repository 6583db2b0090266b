add_library(wallslam_scan_matching SHARED point_to_line_icp.cpp motion_noise_scale.cpp scan_matcher_parameters.cpp)
add_library(wallslam::scan_matching ALIAS wallslam_scan_matching)
target_include_directories(wallslam_scan_matching PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_scan_matching PUBLIC wallslam::core)
install(TARGETS wallslam_scan_matching LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_wallslam_plugin(scan_matcher SOURCES scan_matcher_plugin.cpp LIBRARIES wallslam::scan_matching wallslam::features)
