#pragma once
// The front laser's mount as a user gives it (`--laser-mount X,Y,YAW_DEG`,
// `carmen_player`'s `laser_mount`), for logs that do not say where the
// laser sits: DP-SLAM logs never do, and a CARMEN log without mount PARAMs
// puts it at the robot's centre. A laser ahead of the wheel axis moves
// sideways while the robot turns in place; at the centre that motion is
// missing, and walls seen after a turn in place fail their gates.

#include <string_view>

#include "carmen_read_options.hpp"

namespace wallslam::carmen {

// Sets read.laser_x, laser_y and laser_yaw (rad) from "X,Y,YAW_DEG" (metres
// forward and to the left of the robot's centre, degrees counter-clockwise);
// an empty spec leaves the log's mount. Throws core::InputError naming
// `flag` and what was expected.
void apply_laser_mount(std::string_view spec, CarmenReadOptions& read, std::string_view flag);

}  // namespace wallslam::carmen
