#pragma once
// Trajectories in the TUM RGB-D benchmark format: one pose per line,
// "t x y z qx qy qz qw", t in seconds.

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace wallslam::core::io {

struct StampedPose {
  double t = 0;                       // s
  double x = 0, y = 0, z = 0;         // m
  double qx = 0, qy = 0, qz = 0, qw = 1;

  double yaw() const;
  double pitch() const;
  double roll() const;
  static StampedPose from_euler(double t, double x, double y, double z, double yaw, double pitch,
                                double roll);
};

// One line, fixed precision (so equal poses give equal bytes).
std::string format_tum_line(const StampedPose& p);

// Reads a TUM file; '#' comments and blank lines are skipped. Throws
// InputError naming file:line for a malformed line.
std::vector<StampedPose> read_tum(const std::filesystem::path& file);

}  // namespace wallslam::core::io
