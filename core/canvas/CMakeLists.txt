# wallslam::canvas: a top-down picture of a site in metres, drawn with
# OpenCV. Header-only; only the code that draws pictures links it.
add_library(wallslam_canvas INTERFACE)
add_library(wallslam::canvas ALIAS wallslam_canvas)
target_include_directories(wallslam_canvas INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(wallslam_canvas SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(wallslam_canvas INTERFACE Eigen3::Eigen ${OpenCV_LIBS})
