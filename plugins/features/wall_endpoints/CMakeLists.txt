add_library(wallslam_endpoints SHARED endpoint_detector.cpp)
add_library(wallslam::endpoints ALIAS wallslam_endpoints)
target_include_directories(wallslam_endpoints PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_endpoints PUBLIC wallslam::features)
install(TARGETS wallslam_endpoints LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_wallslam_plugin(wall_endpoints SOURCES wall_endpoints_plugin.cpp LIBRARIES wallslam::endpoints)
