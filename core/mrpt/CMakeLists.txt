# libwallslam_mrpt: MRPT at the I/O edge — rawlogs read and written, and
# conversions between MRPT observations and the bus messages.
file(GLOB MRPT_IO_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(wallslam_mrpt SHARED ${MRPT_IO_SOURCES})
add_library(wallslam::mrpt ALIAS wallslam_mrpt)
set_target_properties(wallslam_mrpt PROPERTIES EXPORT_NAME mrpt
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(wallslam_mrpt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(ZLIB REQUIRED)
target_link_libraries(wallslam_mrpt PUBLIC wallslam_core mrpt::obs PRIVATE ZLIB::ZLIB)
install(TARGETS wallslam_mrpt EXPORT wallslamTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/wallslam DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
