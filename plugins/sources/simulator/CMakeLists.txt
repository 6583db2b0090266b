# The simulation engine is a library (used by this plugin, the CLI's
# simulate and eval-features commands, and the tests); the plugin wraps it.
add_library(wallslam_sim SHARED world.cpp terrain.cpp scene.cpp simulation.cpp route.cpp world_render.cpp world_survey.cpp)
add_library(wallslam::sim ALIAS wallslam_sim)
target_include_directories(wallslam_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_sim PUBLIC wallslam::core PRIVATE ${OpenCV_LIBS})
target_include_directories(wallslam_sim SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
install(TARGETS wallslam_sim LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_wallslam_plugin(simulator SOURCES simulator_plugin.cpp LIBRARIES wallslam::sim)
