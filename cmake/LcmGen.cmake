# wallslam_lcm_gen(<target> OUTPUT_DIR <dir> MESSAGES <file.lcm>...)
#
# Generates C++ headers from LCM message definitions with `lcm-gen --cpp` into
# <dir>/<package>/ and defines an INTERFACE target <target> that puts <dir> on
# the include path. The package is read from each file's `package` line.
function(wallslam_lcm_gen target)
  cmake_parse_arguments(ARG "" "OUTPUT_DIR" "MESSAGES" ${ARGN})
  set(headers "")
  foreach(msg IN LISTS ARG_MESSAGES)
    get_filename_component(msg_abs "${msg}" ABSOLUTE)
    get_filename_component(stem "${msg}" NAME_WE)
    file(STRINGS "${msg_abs}" package_line REGEX "^package +[A-Za-z0-9_]+;")
    string(REGEX REPLACE "^package +([A-Za-z0-9_]+).*" "\\1" package "${package_line}")
    set(header "${ARG_OUTPUT_DIR}/${package}/${stem}.hpp")
    add_custom_command(
      OUTPUT "${header}"
      COMMAND ${LCM_GEN_EXECUTABLE} --cpp --cpp-std c++11 --cpp-hpath "${ARG_OUTPUT_DIR}" "${msg_abs}"
      DEPENDS "${msg_abs}"
      COMMENT "lcm-gen ${stem}"
      VERBATIM)
    list(APPEND headers "${header}")
  endforeach()
  add_custom_target(${target}_generate DEPENDS ${headers})
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_generate)
  target_include_directories(${target} INTERFACE
    $<BUILD_INTERFACE:${ARG_OUTPUT_DIR}>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(${target} INTERFACE LCM::lcm)
endfunction()
