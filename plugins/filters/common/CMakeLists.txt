# The wall-SLAM front end both filters link: association and gating of the
# walls (and point landmarks) of each scan, new walls with shared corners,
# the heading-bias learning, and the SLAM node's ports and parameters. The
# estimator itself is a FilterBackend, which ekf and cekf implement.
add_library(wallslam_wall_slam SHARED filter_backend.cpp ground_truth_anchor.cpp heading_bias_observer.cpp
  doubled_walls.cpp measurement_models.cpp slam_health.cpp right_angles.cpp scan_doubt.cpp slam_parameters.cpp slam_node.cpp see_through.cpp feature_repair.cpp pose_chain_log.cpp trajectory_smoother.cpp wall_association.cpp wall_grid.cpp wall_slam.cpp)
add_library(wallslam::wall_slam ALIAS wallslam_wall_slam)
target_include_directories(wallslam_wall_slam PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(wallslam_wall_slam PUBLIC wallslam::core)
install(TARGETS wallslam_wall_slam LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
