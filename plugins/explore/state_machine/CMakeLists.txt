# The 9-state decision machine is this explorer's alone (a static library
# so that the unit tests reach it too).
add_library(wallslam_decision_machine STATIC decision_machine.cpp)
target_include_directories(wallslam_decision_machine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_decision_machine PUBLIC wallslam::explore)

add_wallslam_plugin(state_machine SOURCES state_machine_plugin.cpp LIBRARIES wallslam_decision_machine)
