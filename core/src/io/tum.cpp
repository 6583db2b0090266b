#include "wallslam/io/tum.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "wallslam/error.hpp"

namespace wallslam::core::io {

double StampedPose::yaw() const {
  return std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
}
double StampedPose::pitch() const {
  const double s = 2.0 * (qw * qy - qz * qx);
  return std::asin(std::max(-1.0, std::min(1.0, s)));
}
double StampedPose::roll() const {
  return std::atan2(2.0 * (qw * qx + qy * qz), 1.0 - 2.0 * (qx * qx + qy * qy));
}

StampedPose StampedPose::from_euler(double t, double x, double y, double z, double yaw,
                                    double pitch, double roll) {
  // q = Rz(yaw) Ry(pitch) Rx(roll)
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  StampedPose p;
  p.t = t;
  p.x = x;
  p.y = y;
  p.z = z;
  p.qw = cr * cp * cy + sr * sp * sy;
  p.qx = sr * cp * cy - cr * sp * sy;
  p.qy = cr * sp * cy + sr * cp * sy;
  p.qz = cr * cp * sy - sr * sp * cy;
  return p;
}

std::string format_tum_line(const StampedPose& p) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", p.t, p.x, p.y, p.z,
                p.qx, p.qy, p.qz, p.qw);
  return buf;
}

std::vector<StampedPose> read_tum(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(SourceLocation(file.string()), "cannot read trajectory file");
  std::vector<StampedPose> poses;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ss(line);
    StampedPose p;
    if (!(ss >> p.t >> p.x >> p.y >> p.z >> p.qx >> p.qy >> p.qz >> p.qw))
      throw InputError(SourceLocation(file.string(), number),
                       "expected 8 numbers 't x y z qx qy qz qw'");
    std::string extra;
    if (ss >> extra) throw InputError(SourceLocation(file.string(), number), "more than 8 values on the line");
    const double norm = std::sqrt(p.qx * p.qx + p.qy * p.qy + p.qz * p.qz + p.qw * p.qw);
    if (!(norm > 0.5 && norm < 1.5) || !std::isfinite(p.t + p.x + p.y + p.z))
      throw InputError(SourceLocation(file.string(), number), "not a valid pose (quaternion norm or NaN)");
    p.qx /= norm; p.qy /= norm; p.qz /= norm; p.qw /= norm;
    if (!poses.empty() && p.t < poses.back().t)
      throw InputError(SourceLocation(file.string(), number), "timestamps go backwards");
    poses.push_back(p);
  }
  return poses;
}

}  // namespace wallslam::core::io
