# Finds LCM (Lightweight Communications and Marshalling).
#
# Debian's LCM 1.3.1 ships neither a CMake config nor a usable pkg-config file
# (it requires glib headers the library does not need), so look for the pieces
# directly. Defines the imported target LCM::lcm and LCM_GEN_EXECUTABLE.
find_path(LCM_INCLUDE_DIR NAMES lcm/lcm.h)
find_library(LCM_LIBRARY NAMES lcm)
find_program(LCM_GEN_EXECUTABLE NAMES lcm-gen)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LCM
  REQUIRED_VARS LCM_LIBRARY LCM_INCLUDE_DIR LCM_GEN_EXECUTABLE)

if(LCM_FOUND AND NOT TARGET LCM::lcm)
  add_library(LCM::lcm UNKNOWN IMPORTED)
  set_target_properties(LCM::lcm PROPERTIES
    IMPORTED_LOCATION "${LCM_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LCM_INCLUDE_DIR}")
endif()
mark_as_advanced(LCM_INCLUDE_DIR LCM_LIBRARY LCM_GEN_EXECUTABLE)
