cmake_minimum_required(VERSION 3.25)
project(wallslam VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "Wall-feature SLAM with a compressed EKF and autonomous exploration, on MRPT")

option(WALLSLAM_BUILD_TESTS "Build the unit, integration and benchmark tests" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# One Eigen allocator on both sides of the MRPT boundary. Eigen objects
# cross it (MRPT deserialises them, wallslam frees them, and libmrpt-math
# exports Eigen's inline aligned_malloc, which the loader then binds for
# every library). MRPT is built with glibc's malloc as Eigen's aligned
# allocator (16-byte alignment on 64-bit glibc); Eigen picks its own
# offset-storing allocator instead under AddressSanitizer or wider SIMD, and
# a block allocated by one and freed by the other corrupts the heap.
# core/src/eigen_allocator_check.cpp refuses a configuration where malloc's
# alignment would not do.
add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)

option(WALLSLAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (make test-sanitize)" OFF)
if(WALLSLAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
option(WALLSLAM_FUZZ "Build the fuzz targets as libFuzzer binaries, everything instrumented (clang; make fuzz)" OFF)
if(WALLSLAM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Build-tree layout mirrors the install tree, so the plugin loader finds
# plugins relative to the executable in both: bin/ and lib/wallslam/plugins/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(WALLSLAM_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/lib/wallslam/plugins")
set(WALLSLAM_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/wallslam/plugins")
set(WALLSLAM_PLUGIN_INSTALL_DIR_REL "${WALLSLAM_PLUGIN_INSTALL_DIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../..")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(LCM REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(octomap REQUIRED)
find_package(mrpt-obs REQUIRED)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-slam REQUIRED)
find_package(mrpt-opengl REQUIRED)
find_package(Threads REQUIRED)

include(LcmGen)
include(WallslamPlugin)

# The build tree looks like an install: share/wallslam holds the data.
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/share")
file(CREATE_LINK "${CMAKE_SOURCE_DIR}/share" "${CMAKE_BINARY_DIR}/share/wallslam" SYMBOLIC)

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(apps/wallslam)

install(DIRECTORY share/ DESTINATION "${CMAKE_INSTALL_DATADIR}/wallslam")
install(FILES cmake/FindLCM.cmake cmake/WallslamPlugin.cmake
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/wallslam")
install(EXPORT wallslamTargets NAMESPACE wallslam::
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/wallslam")
configure_package_config_file(cmake/wallslamConfig.cmake.in
  "${CMAKE_BINARY_DIR}/wallslamConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/wallslam")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/wallslamConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/wallslamConfig.cmake"
  "${CMAKE_BINARY_DIR}/wallslamConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/wallslam")

if(WALLSLAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
