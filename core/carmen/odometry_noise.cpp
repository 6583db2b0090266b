#include "odometry_noise.hpp"

#include <cmath>
#include <cstdio>

#include "line_fields.hpp"
#include "wallslam/clock.hpp"
#include "wallslam/error.hpp"
#include "wallslam/geometry/angles.hpp"

namespace wallslam::carmen {

namespace {

constexpr const char* kFlag = "--odometry-noise";
constexpr const char* kExpected =
    "expected 'standard', 'none', or key=value pairs separated by commas with keys d, l, theta, "
    "theta_per_m (e.g. 'd=0.05,l=0.02,theta=0.03,theta_per_m=0.01')";

[[noreturn]] void fail(const std::string& problem) {
  throw core::InputError(core::SourceLocation(kFlag), problem);
}

double* coefficient(OdometryNoise& noise, std::string_view key) {
  if (key == "d") return &noise.d;
  if (key == "l") return &noise.l;
  if (key == "theta") return &noise.theta;
  if (key == "theta_per_m") return &noise.theta_per_m;
  return nullptr;
}

void parse_pair(std::string_view pair, OdometryNoise& noise, std::string& seen) {
  const auto eq = pair.find('=');
  if (eq == std::string_view::npos) fail("'" + std::string(pair) + "' is not key=value; " + kExpected);
  const std::string_view key = trim_blanks(pair.substr(0, eq));
  const std::string_view text = trim_blanks(pair.substr(eq + 1));
  double* target = coefficient(noise, key);
  if (!target) fail("unknown key '" + std::string(key) + "'; " + kExpected);
  std::string marker(1, ',');  // appended: GCC 12 warns (falsely) on "," + string
  marker.append(key);
  marker.push_back(',');
  if (seen.find(marker) != std::string::npos) fail("key '" + std::string(key) + "' given twice");
  seen += marker;
  const auto value = parse_number(text);
  if (!value || !std::isfinite(*value) || *value < 0)
    fail(std::string(key) + "='" + std::string(text) + "' is not a number >= 0");
  *target = *value;
}


}  // namespace

OdometryNoise parse_odometry_noise(std::string_view spec) {
  spec = trim_blanks(spec);
  OdometryNoise noise;
  if (spec == "standard") return noise;
  if (spec == "none") {
    noise.enabled = false;
    return noise;
  }
  if (spec.empty()) fail(std::string("empty; ") + kExpected);
  std::string seen;
  while (!spec.empty()) {
    const auto comma = spec.find(',');
    parse_pair(trim_blanks(spec.substr(0, comma)), noise, seen);
    if (comma == std::string_view::npos) break;
    spec.remove_prefix(comma + 1);
    if (trim_blanks(spec).empty()) fail(std::string("trailing comma; ") + kExpected);
  }
  return noise;
}

std::string to_string(const OdometryNoise& noise) {
  if (!noise.enabled) return "none";
  char text[160];
  std::snprintf(text, sizeof text, "d=%.6g,l=%.6g,theta=%.6g,theta_per_m=%.6g", noise.d, noise.l, noise.theta,
                noise.theta_per_m);
  return text;
}

OdometryPerturber::OdometryPerturber(OdometryNoise noise, uint64_t seed) : noise_(noise), rng_(seed) {}

OdometryPerturber::Step OdometryPerturber::increment(const core::msgs::odometry_t& from,
                                                     const core::msgs::odometry_t& to) {
  const double c = std::cos(from.theta), s = std::sin(from.theta);
  const double dx = to.x - from.x, dy = to.y - from.y;
  return {c * dx + s * dy, -s * dx + c * dy, geometry::wrap_angle(to.theta - from.theta)};
}

OdometryPerturber::Step OdometryPerturber::noisy(const Step& clean) {
  if (clean.forward == 0 && clean.lateral == 0 && clean.turn == 0) return clean;
  const double distance = std::hypot(clean.forward, clean.lateral);
  const double sigma_d = noise_.d * distance;
  const double sigma_l = noise_.l * distance;
  const double sigma_theta = noise_.theta * std::abs(clean.turn) + noise_.theta_per_m * distance;
  // Always three draws in this order, so a seed gives one stream.
  const double nd = rng_.normal(), nl = rng_.normal(), nt = rng_.normal();
  return {clean.forward + sigma_d * nd, clean.lateral + sigma_l * nl, clean.turn + sigma_theta * nt};
}

core::msgs::odometry_t OdometryPerturber::next(const core::msgs::odometry_t& clean) {
  if (!noise_.enabled) return clean;
  if (!last_clean_) {
    last_clean_ = clean;
    last_noisy_ = clean;
    return clean;
  }
  const Step step = noisy(increment(*last_clean_, clean));
  const double c = std::cos(last_noisy_.theta), s = std::sin(last_noisy_.theta);
  core::msgs::odometry_t out = clean;
  out.x = last_noisy_.x + c * step.forward - s * step.lateral;
  out.y = last_noisy_.y + s * step.forward + c * step.lateral;
  out.theta = geometry::wrap_angle(last_noisy_.theta + step.turn);
  const double dt = core::utime_to_seconds(clean.utime - last_clean_->utime);
  out.v = dt > 0 ? step.forward / dt : 0.0;
  out.w = dt > 0 ? step.turn / dt : 0.0;
  last_clean_ = clean;
  last_noisy_ = out;
  return out;
}

std::vector<core::msgs::odometry_t> perturb_odometry(const std::vector<core::msgs::odometry_t>& clean,
                                                     const OdometryNoise& noise, uint64_t seed) {
  OdometryPerturber perturber(noise, seed);
  std::vector<core::msgs::odometry_t> out;
  out.reserve(clean.size());
  for (const auto& m : clean) out.push_back(perturber.next(m));
  return out;
}

}  // namespace wallslam::carmen
