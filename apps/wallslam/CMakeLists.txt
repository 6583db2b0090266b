file(GLOB APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(wallslam ${APP_SOURCES})
target_link_libraries(wallslam PRIVATE wallslam::core wallslam::mrpt wallslam::sim wallslam::walls
  wallslam::endpoints CLI11::CLI11)
install(TARGETS wallslam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
