add_library(wallslam_walls SHARED hough.cpp segments.cpp wall_extractor.cpp wall_messages.cpp)
add_library(wallslam::walls ALIAS wallslam_walls)
target_include_directories(wallslam_walls PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_walls PUBLIC wallslam::features)
install(TARGETS wallslam_walls LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_wallslam_plugin(hough_walls SOURCES hough_walls_plugin.cpp LIBRARIES wallslam::walls)
