# libwallslam_carmen: reads CARMEN logs and the DP-SLAM text format (plain or
# gzip), repairs their times into an event stream, and perturbs odometry with
# seeded noise. MRPT-free: it needs only the core and zlib. An adapter at the
# I/O edge like core/mrpt: `wallslam import-carmen` and the carmen_player
# source plugin both read logs through it.
find_package(ZLIB REQUIRED)
add_library(wallslam_carmen SHARED
  carmen_log.cpp carmen_parse.cpp carmen_timeline.cpp gz_line_reader.cpp laser_params.cpp
  carmen_import.cpp laser_mount.cpp line_fields.cpp odometry_noise.cpp range_saturation.cpp repair_report.cpp reset_odometry_rule.cpp time_repair.cpp)
add_library(wallslam::carmen ALIAS wallslam_carmen)
target_include_directories(wallslam_carmen PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
# zlib is public: callers (the tests) write gzip logs with it too.
target_link_libraries(wallslam_carmen PUBLIC wallslam::core ZLIB::ZLIB)
install(TARGETS wallslam_carmen LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
