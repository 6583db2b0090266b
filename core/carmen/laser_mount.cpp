#include "laser_mount.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "line_fields.hpp"
#include "wallslam/error.hpp"
#include "wallslam/geometry/angles.hpp"

namespace wallslam::carmen {

namespace {

constexpr double kMaxOffset = 10;  // m: a laser further from the centre is a typo
constexpr const char* kExpected =
    "expected X,Y,YAW_DEG: metres forward and to the left of the robot's centre (each within 10 m), degrees "
    "counter-clockwise (within 180), e.g. '0.4,0,0'";

std::vector<std::string_view> fields(std::string_view spec) {
  std::vector<std::string_view> out;
  while (true) {
    const auto comma = spec.find(',');
    out.push_back(trim_blanks(spec.substr(0, comma)));
    if (comma == std::string_view::npos) return out;
    spec.remove_prefix(comma + 1);
  }
}

}  // namespace

void apply_laser_mount(std::string_view spec, CarmenReadOptions& read, std::string_view flag) {
  if (trim_blanks(spec).empty()) return;
  const auto fail = [&](const std::string& problem) {
    throw core::InputError(core::SourceLocation(std::string(flag)), problem + "; " + kExpected);
  };
  const std::vector<std::string_view> parts = fields(spec);
  if (parts.size() != 3) fail("'" + std::string(spec) + "' has " + std::to_string(parts.size()) + " fields, not 3");
  double value[3];
  const double limit[3] = {kMaxOffset, kMaxOffset, 180};
  for (int i = 0; i < 3; ++i) {
    const auto v = parse_number(parts[static_cast<std::size_t>(i)]);
    if (!v || !std::isfinite(*v)) fail("'" + std::string(parts[static_cast<std::size_t>(i)]) + "' is not a number");
    if (std::abs(*v) > limit[i]) fail("'" + std::string(parts[static_cast<std::size_t>(i)]) + "' is out of range");
    value[i] = *v;
  }
  read.laser_x = value[0];
  read.laser_y = value[1];
  read.laser_yaw = geometry::deg2rad(value[2]);
}

}  // namespace wallslam::carmen
