# The one CLI. It knows the kernel (pipelines, registry, evaluation), the
# MRPT and CARMEN adapters (rawlogs, CARMEN logs) and the world library
# (maps against a survey), and the scan matching that places the laser of a
# CARMEN log that does not say where it sits (import-carmen);
# every method it runs comes in through the plugins a pipeline names.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(wallslam ${APP_SOURCES})
target_link_libraries(wallslam PRIVATE wallslam::core wallslam::mrpt wallslam::carmen wallslam::scan_matching wallslam::world wallslam::canvas CLI11::CLI11)
install(TARGETS wallslam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
