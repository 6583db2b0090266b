# A third-party plugin, built against an installed wallslam.
cmake_minimum_required(VERSION 3.25)
project(scan_stats_plugin LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(wallslam REQUIRED)
set(WALLSLAM_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/plugins")
add_wallslam_plugin(scan_stats SOURCES scan_stats.cpp)
