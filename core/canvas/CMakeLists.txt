# wallslam::canvas: pictures of a site in metres, drawn with OpenCV: the
# Figure (one layout and drawing style, written as PNG and SVG) and the
# lower-level Canvas. Only the code that draws pictures links it.
add_library(wallslam_canvas STATIC src/figure.cpp src/figure_png.cpp src/figure_svg.cpp)
add_library(wallslam::canvas ALIAS wallslam_canvas)
set_target_properties(wallslam_canvas PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(wallslam_canvas PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(wallslam_canvas SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(wallslam_canvas PUBLIC wallslam::core Eigen3::Eigen ${OpenCV_LIBS})
