# The simulation engine is a library (used by this plugin, the CLI's
# the tests and benchmarks); the plugin wraps it. The world model it
# simulates is the world library (plugins/world).
add_library(wallslam_sim SHARED terrain.cpp scene.cpp simulation.cpp route.cpp world_render.cpp)
add_library(wallslam::sim ALIAS wallslam_sim)
target_include_directories(wallslam_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_sim PUBLIC wallslam::world PRIVATE wallslam::canvas)
install(TARGETS wallslam_sim LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_wallslam_plugin(simulator SOURCES simulator_plugin.cpp LIBRARIES wallslam::sim wallslam::sources_common)
