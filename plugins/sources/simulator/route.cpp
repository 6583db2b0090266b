#include "route.hpp"

#include <algorithm>
#include <cmath>

#include "wallslam/config.hpp"
#include "wallslam/geometry/angles.hpp"

namespace wallslam::sim {

using core::ConfigNode;
using core::InputError;

double Route::length() const {
  double l = 0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) l += (waypoints[i] - waypoints[i - 1]).norm();
  return l;
}

Route load_route(const std::filesystem::path& file, const World& world) {
  const ConfigNode root = core::load_config_file(file, core::Variables());
  root.require_only({"world", "speed", "lookahead", "turn_in_place_deg", "waypoints"}, "route");
  Route r;
  r.file = file;
  if (const ConfigNode* s = root.find("speed")) {
    r.speed = s->as_double("speed");
    if (!(r.speed > 0)) throw InputError(s->location(), "speed: must be > 0");
  }
  if (const ConfigNode* l = root.find("lookahead")) {
    r.lookahead = l->as_double("lookahead");
    if (!(r.lookahead > 0)) throw InputError(l->location(), "lookahead: must be > 0");
  }
  if (const ConfigNode* t = root.find("turn_in_place_deg"))
    r.turn_in_place = geometry::deg2rad(t->as_double("turn_in_place_deg"));
  const ConfigNode& wps = root.at("waypoints");
  if (!wps.is_sequence() || wps.items().size() < 2)
    throw InputError(wps.location(), "waypoints: expected at least two points [[x, y], ...]");
  for (std::size_t i = 0; i < wps.items().size(); ++i) {
    const auto& item = wps.items()[i];
    const auto v = item.as_double_list("waypoints[" + std::to_string(i) + "]");
    if (v.size() != 2) throw InputError(item.location(), "waypoints[" + std::to_string(i) + "]: expected [x, y]");
    const Vec2 p(v[0], v[1]);
    if (!world.bounds.contains(p))
      throw InputError(item.location(), "waypoints[" + std::to_string(i) + "]: outside the bounds of world '" +
                                            world.name + "'");
    if (!r.waypoints.empty() && (p - r.waypoints.back()).norm() < 1e-6)
      throw InputError(item.location(), "waypoints[" + std::to_string(i) + "]: repeats the previous point");
    r.waypoints.push_back(p);
  }
  return r;
}

RouteFollower::RouteFollower(Route route, const core::BaseModel& base) : route_(std::move(route)), base_(base) {
  cumulative_.push_back(0);
  for (std::size_t i = 1; i < route_.waypoints.size(); ++i)
    cumulative_.push_back(cumulative_.back() + (route_.waypoints[i] - route_.waypoints[i - 1]).norm());
}

Vec2 RouteFollower::point_at(double s) const {
  s = std::clamp(s, 0.0, cumulative_.back());
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t i = std::min<std::size_t>(std::max<std::ptrdiff_t>(1, it - cumulative_.begin()), cumulative_.size() - 1);
  const double seg = cumulative_[i] - cumulative_[i - 1];
  const double u = seg > 0 ? (s - cumulative_[i - 1]) / seg : 0;
  return route_.waypoints[i - 1] + u * (route_.waypoints[i] - route_.waypoints[i - 1]);
}

double RouteFollower::project(const Vec2& p) const {
  // Search forward from the progress so far (never backwards, so a route
  // crossing itself is followed in order).
  double best_s = progress_, best_d = 1e300;
  for (std::size_t i = 1; i < route_.waypoints.size(); ++i) {
    if (cumulative_[i] < progress_) continue;
    const Vec2 a = route_.waypoints[i - 1], b = route_.waypoints[i];
    const Vec2 e = b - a;
    const double u = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const double s = std::max(progress_, cumulative_[i - 1] + u * e.norm());
    const double d = (point_at(s) - p).norm();
    if (d < best_d - 1e-9) {
      best_d = d;
      best_s = s;
    }
    if (cumulative_[i - 1] > progress_ + 3 * route_.lookahead + 5) break;
  }
  return best_s;
}

Command RouteFollower::command(const geometry::Pose2& pose, double t) {
  const Vec2 p = pose.position();
  progress_ = project(p);
  if (progress_ > best_progress_ + 0.5) {
    best_progress_ = progress_;
    best_progress_time_ = t;
  } else if (t - best_progress_time_ > kStallTimeout) {
    stalled_ = true;
    return {};
  }
  const double total = cumulative_.back();
  if (total - progress_ < 0.3 || (total - progress_ < route_.lookahead && (p - route_.waypoints.back()).norm() < 0.5)) {
    done_ = true;
    return {};
  }
  const Vec2 target = point_at(progress_ + route_.lookahead);
  const Vec2 local = pose.inverse_transform(target);
  const double heading_error = std::atan2(local.y(), local.x());
  // Turn on the spot at sharp corners; resume once roughly aligned.
  if (std::abs(heading_error) > route_.turn_in_place) turning_ = true;
  if (turning_ && std::abs(heading_error) < 0.15) turning_ = false;
  Command c;
  if (turning_) {
    c.w = std::copysign(std::min(base_.max_turn_rate, 0.6), heading_error);
    return c;
  }
  const double l2 = local.squaredNorm();
  const double curvature = 2 * local.y() / std::max(l2, 1e-6);
  c.v = std::min(route_.speed, base_.max_speed) / (1 + 2.0 * std::abs(curvature));
  const double remaining = total - progress_;
  c.v = std::min(c.v, std::max(0.2, remaining));  // ease into the last waypoint
  c.w = std::clamp(c.v * curvature, -base_.max_turn_rate, base_.max_turn_rate);
  return c;
}

}  // namespace wallslam::sim
