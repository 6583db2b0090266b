add_library(wallslam_ekf SHARED ekf_backend.cpp)
add_library(wallslam::ekf ALIAS wallslam_ekf)
target_include_directories(wallslam_ekf PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_ekf PUBLIC wallslam::wall_slam)
install(TARGETS wallslam_ekf LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_wallslam_plugin(ekf SOURCES ekf_plugin.cpp LIBRARIES wallslam::ekf)
