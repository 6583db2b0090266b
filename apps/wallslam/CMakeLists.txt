# The one CLI. It knows the kernel (pipelines, registry, evaluation), the
# MRPT and CARMEN adapters (rawlogs, CARMEN logs) and the world library
# (maps against a survey);
# every method it runs comes in through the plugins a pipeline names.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(wallslam ${APP_SOURCES})
target_link_libraries(wallslam PRIVATE wallslam::core wallslam::mrpt wallslam::carmen wallslam::world wallslam::canvas CLI11::CLI11)
install(TARGETS wallslam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
