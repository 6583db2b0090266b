# What the sources share: the stamp regulariser (re-stamping from a
# stream's rate when its stamps jitter out of order).
add_library(wallslam_sources_common SHARED stamp_regulariser.cpp)
add_library(wallslam::sources_common ALIAS wallslam_sources_common)
target_include_directories(wallslam_sources_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_sources_common PUBLIC wallslam::core)
install(TARGETS wallslam_sources_common LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
