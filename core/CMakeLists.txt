# libwallslam_core: the kernel every plugin and the CLI share: the plugin
# API, registry, pipeline, bus, messages, geometry, the map file, io and
# evaluation. MRPT-free and OpenCV-free, so third-party plugins need only
# LCM, Eigen and yaml-cpp. Beside it, two adapters in their own libraries:
# mrpt/ (rawlogs and MRPT types) and canvas/ (pictures with OpenCV).
file(GLOB WALLSLAM_MESSAGES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/msgs/*.lcm")
wallslam_lcm_gen(wallslam_msgs
  OUTPUT_DIR "${CMAKE_BINARY_DIR}/generated"
  MESSAGES ${WALLSLAM_MESSAGES})
add_library(wallslam::msgs ALIAS wallslam_msgs)

file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(wallslam_core SHARED ${CORE_SOURCES})
add_library(wallslam::core ALIAS wallslam_core)
set_target_properties(wallslam_core PROPERTIES EXPORT_NAME core OUTPUT_NAME wallslam_core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(wallslam_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wallslam_core
  PUBLIC wallslam_msgs Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp ${CMAKE_DL_LIBS})
target_compile_definitions(wallslam_core PRIVATE
  WALLSLAM_PLUGIN_RELDIR="../${WALLSLAM_PLUGIN_INSTALL_DIR}")
# Plugins built against the installed core get the same Eigen allocator.
target_compile_definitions(wallslam_core PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)

install(TARGETS wallslam_core wallslam_msgs EXPORT wallslamTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/wallslam DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY "${CMAKE_BINARY_DIR}/generated/wallslam_msgs" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${WALLSLAM_MESSAGES} DESTINATION "${CMAKE_INSTALL_DATADIR}/wallslam/msgs")

add_subdirectory(mrpt)
add_subdirectory(canvas)
add_subdirectory(carmen)
