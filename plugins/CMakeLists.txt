# The world library first (the simulator and sinks link it), then every
# plugin folder; each plugin is its own shared module (see
# cmake/WallslamPlugin.cmake), each kind's common/ a library its plugins link.
add_subdirectory(world)
file(GLOB PLUGIN_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*/*")
foreach(dir IN LISTS PLUGIN_DIRS)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()
