# What both wall extractors use: a scan turned into points in the robot
# frame (pitch/roll corrected, ground returns marked), and the weighted line
# fit with its covariance.
add_library(wallslam_features SHARED scan_points.cpp line_fit.cpp)
add_library(wallslam::features ALIAS wallslam_features)
target_include_directories(wallslam_features PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_features PUBLIC wallslam::core)
install(TARGETS wallslam_features LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
