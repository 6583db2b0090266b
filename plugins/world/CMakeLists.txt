# The world model — a site's buildings, fences, vegetation, terrain
# features, movers — read from a world file, and its survey as the map
# evaluation sees it. A library, not a plugin: the simulator builds its
# scene from it; the sinks and `wallslam eval` measure maps against it.
add_library(wallslam_world SHARED world.cpp world_survey.cpp world_writer.cpp city_generator.cpp)
add_library(wallslam::world ALIAS wallslam_world)
target_include_directories(wallslam_world PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_world PUBLIC wallslam::core)
install(TARGETS wallslam_world LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
