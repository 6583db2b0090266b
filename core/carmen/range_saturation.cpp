#include "range_saturation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wallslam::carmen {

namespace msgs = core::msgs;

namespace {

constexpr double kBand = 0.005;       // fraction of the largest range
constexpr long kMinReadings = 10;
constexpr double kMinShare = 0.001;   // of all valid readings
constexpr double kSpike = 5.0;        // top band against the band below

bool valid(float r, float range_max) { return std::isfinite(r) && r > 0 && r < range_max; }

template <class Fn>
void for_each_scan(std::vector<Event>& events, Fn&& fn) {
  for (auto& e : events)
    if (auto* s = std::get_if<msgs::laser_scan_t>(&e.message)) fn(*s);
}

}  // namespace

std::optional<SaturationFinding> remove_range_saturation(std::vector<Event>& events) {
  double top = 0;
  long total = 0;
  for_each_scan(events, [&](msgs::laser_scan_t& s) {
    for (float r : s.ranges)
      if (valid(r, s.range_max)) {
        top = std::max(top, static_cast<double>(r));
        ++total;
      }
  });
  if (total == 0) return std::nullopt;
  const double limit = top * (1 - kBand), below = top * (1 - 2 * kBand);
  long in_top = 0, in_below = 0;
  for_each_scan(events, [&](msgs::laser_scan_t& s) {
    for (float r : s.ranges) {
      if (!valid(r, s.range_max)) continue;
      if (r >= limit) ++in_top;
      else if (r >= below) ++in_below;
    }
  });
  const bool pile_up = in_top >= kMinReadings && in_top >= kMinShare * static_cast<double>(total) &&
                       in_top >= kSpike * static_cast<double>(in_below);
  if (!pile_up) return std::nullopt;
  SaturationFinding found{limit, 0};
  for_each_scan(events, [&](msgs::laser_scan_t& s) {
    for (float& r : s.ranges)
      if (valid(r, s.range_max) && r >= limit) {
        r = std::numeric_limits<float>::infinity();
        ++found.readings;
      }
    s.range_max = std::min(s.range_max, static_cast<float>(limit));
  });
  return found;
}

}  // namespace wallslam::carmen
