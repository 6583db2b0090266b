#pragma once
// One line of a log into one record: the CARMEN record types ODOM, FLASER,
// RLASER, RAWLASER1..4, ROBOTLASER1/2 and PARAM, and the DP-SLAM lines
// "Odometry x y theta" and "Laser n r1..rn". Each checks the line's shape
// and throws core::InputError naming the field that is wrong.

#include "carmen_read_options.hpp"
#include "carmen_records.hpp"
#include "laser_params.hpp"
#include "line_fields.hpp"

namespace wallslam::carmen {

bool is_carmen_odometry(std::string_view type);
bool is_carmen_laser(std::string_view type);

// ODOM x y theta tv rv accel timestamp hostname logger_timestamp
Odometry parse_odom(const LineFields& f);
// FLASER/RLASER n r1..rn x y theta odom_x odom_y odom_theta timestamp hostname logger_timestamp
LaserScan parse_flaser(const LineFields& f, const LaserParams& params, const CarmenReadOptions& options);
// RAWLASERk laser_type start_angle fov resolution max_range accuracy remission_mode
//   n r.. nrem rem.. timestamp hostname logger_timestamp
LaserScan parse_rawlaser(const LineFields& f, const LaserParams& params, const CarmenReadOptions& options);
// ROBOTLASERk (as RAWLASER up to the remissions) laser_x laser_y laser_theta
//   robot_x robot_y robot_theta tv rv forward_safety side_safety turn_axis timestamp hostname logger_timestamp
LaserScan parse_robotlaser(const LineFields& f, const CarmenReadOptions& options);
// PARAM name value timestamp hostname logger_timestamp: keeps the values the
// reader uses (which must then be numbers), ignores the others.
void parse_param(const LineFields& f, LaserParams& params);

Odometry parse_dpslam_odometry(const LineFields& f);
LaserScan parse_dpslam_laser(const LineFields& f, const LaserParams& params, const CarmenReadOptions& options);

}  // namespace wallslam::carmen
