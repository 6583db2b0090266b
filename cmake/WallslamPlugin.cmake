# add_wallslam_plugin(<name> SOURCES <src>... [LIBRARIES <lib>...] [DESTINATION <dir>])
#
# Builds one plugin as its own shared module named wallslam_plugin_<name>.so,
# which the plugin loader finds by that prefix. Inside the wallslam tree the
# module lands in <build>/lib/wallslam/plugins; a third-party project chooses
# its own output and install directory and points WALLSLAM_PLUGIN_PATH there.
function(add_wallslam_plugin name)
  cmake_parse_arguments(ARG "" "DESTINATION" "SOURCES;LIBRARIES" ${ARGN})
  set(target wallslam_plugin_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE wallslam::core ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "wallslam_plugin_${name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED WALLSLAM_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES
      LIBRARY_OUTPUT_DIRECTORY "${WALLSLAM_PLUGIN_OUTPUT_DIR}")
  endif()
  if(ARG_DESTINATION)
    install(TARGETS ${target} LIBRARY DESTINATION "${ARG_DESTINATION}")
  elseif(DEFINED WALLSLAM_PLUGIN_INSTALL_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION "${WALLSLAM_PLUGIN_INSTALL_DIR}")
  endif()
endfunction()
