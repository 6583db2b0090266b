add_library(wallslam_cekf SHARED cekf_backend.cpp)
add_library(wallslam::cekf ALIAS wallslam_cekf)
target_include_directories(wallslam_cekf PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_cekf PUBLIC wallslam::wall_slam)
install(TARGETS wallslam_cekf LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_wallslam_plugin(cekf SOURCES cekf_plugin.cpp LIBRARIES wallslam::cekf)
