#include "choices.hpp"

#include <algorithm>
#include <cmath>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::explore {

const char* to_string(Turn t) {
  switch (t) {
    case Turn::Forward: return "forward";
    case Turn::Right: return "right";
    case Turn::Back: return "back";
    case Turn::Left: return "left";
  }
  return "?";
}

double Region::clip(const Vec2& from, double bearing, double length, double margin) const {
  const Vec2 d(std::cos(bearing), std::sin(bearing));
  double t = length;
  auto limit = [&](double p, double dp, double lo, double hi) {
    if (dp > 1e-12) t = std::min(t, (hi - margin - p) / dp);
    if (dp < -1e-12) t = std::min(t, (lo + margin - p) / dp);
  };
  limit(from.x(), d.x(), xmin, xmax);
  limit(from.y(), d.y(), ymin, ymax);
  return std::max(0.0, t);
}

std::vector<Choice> make_choices(const std::vector<double>& fat, double step, const Vec2& position,
                                 double robot_heading, double reference, const Region& region,
                                 const ChoiceOptions& o) {
  // Best of each 60-degree sector, sector s centred on reference + s * 60 deg
  // (0 forward, 1 and 2 to the left, 3 back, 4 and 5 to the right).
  struct Best {
    double bearing = 0, length = -1;
  } sector[6];
  for (std::size_t k = 0; k < fat.size(); ++k) {
    const double world = geometry::wrap_angle(robot_heading - M_PI + static_cast<double>(k) * step);
    const double rel = geometry::wrap_angle(world - reference);
    int s = static_cast<int>(std::floor((rel + M_PI / 6) / (M_PI / 3)));
    s = ((s % 6) + 6) % 6;
    double length = std::max(0.0, fat[k] - o.keep_short_of);
    length = region.clip(position, world, length, o.region_margin);
    if (length > sector[s].length) sector[s] = {world, length};
  }
  // Six sectors into four choices: each sector's best counts as the turn its
  // bearing actually is (forward, right, back or left, 90 degrees each), so
  // that a long diagonal down a corridor is "forward", not "left"; the
  // longest per turn is kept.
  Best four[4];
  for (const Best& b : sector) {
    if (b.length < o.min_length) continue;
    const double rel = geometry::wrap_angle(b.bearing - reference);
    const int turn = std::abs(rel) <= M_PI / 4 ? 0 : std::abs(rel) >= 3 * M_PI / 4 ? 2 : rel < 0 ? 1 : 3;
    if (b.length > four[turn].length) four[turn] = b;
  }
  std::vector<Choice> out;
  for (int t = 0; t < 4; ++t) {
    if (four[t].length < o.min_length) continue;
    Choice c;
    c.turn = static_cast<Turn>(t);
    c.bearing = four[t].bearing;
    c.length = four[t].length;
    c.end = position + c.length * Vec2(std::cos(c.bearing), std::sin(c.bearing));
    out.push_back(c);
  }
  return out;
}

}  // namespace wallslam::explore
