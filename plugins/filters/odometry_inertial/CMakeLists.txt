add_library(wallslam_dead_reckoning SHARED
  dead_reckoning_parameters.cpp inertial_integrator.cpp odometry_buffer.cpp heading_fusion.cpp motion_model.cpp
  tilt_buffer.cpp encoder_glitch_filter.cpp turn_slip_calibration.cpp)
add_library(wallslam::dead_reckoning ALIAS wallslam_dead_reckoning)
target_include_directories(wallslam_dead_reckoning PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_dead_reckoning PUBLIC wallslam::core)
install(TARGETS wallslam_dead_reckoning LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_wallslam_plugin(odometry_inertial SOURCES odometry_inertial.cpp LIBRARIES wallslam::dead_reckoning)
