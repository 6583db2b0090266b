#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "wall_slam.hpp"
#include "wallslam/geometry/angles.hpp"

// The right-angle prior: walls of a building meet at right angles or run
// parallel, so a new wall close to either against the map's axis wall is
// measured as exactly that. Each wall is measured once, when it enters the
// map: its ends are then still fully correlated with the pose they were
// placed from, so the update turns that pose's heading, and with it the
// walls placed since, back onto the building's axes.

namespace wallslam::filters {

namespace {

// Angle of the line p0 -> p1 and its gradient with respect to (p0, p1).
struct LineAngle {
  double angle = 0;
  Eigen::Matrix<double, 1, 4> jacobian;
};

LineAngle line_angle(const Vec2& p0, const Vec2& p1) {
  const Vec2 d = p1 - p0;
  const double l2 = std::max(1e-12, d.squaredNorm());
  LineAngle a;
  a.angle = std::atan2(d.y(), d.x());
  const Eigen::RowVector2d da_dp1(-d.y() / l2, d.x() / l2);
  a.jacobian << -da_dp1, da_dp1;
  return a;
}

constexpr double kQuarter = geometry::kPi / 2;

// The nearest whole number of quarter turns from line angle b to a.
double quarter_turns(double a, double b) { return std::round(geometry::angle_diff(a, b) / kQuarter); }

// How far two line angles are from parallel or perpendicular (rad, signed).
double off_right_angle(double a, double b) { return geometry::angle_diff(a, b) - kQuarter * quarter_turns(a, b); }

}  // namespace

WallSlam::SquareLine WallSlam::square_line(double angle, double axis_angle, const Vec2& point) {
  SquareLine l;
  l.across = std::fmod(std::abs(quarter_turns(angle, axis_angle)), 2.0) == 1.0;
  // Along the normal of the axis direction the line is square to.
  const double normal = axis_angle + (l.across ? 0.0 : kQuarter);
  l.offset = std::cos(normal) * point.x() + std::sin(normal) * point.y();
  return l;
}

double WallSlam::wall_length(const MapWall& w) const {
  return (backend_->point(w.p[1]) - backend_->point(w.p[0])).norm();
}

double WallSlam::off_square(const MapWall& a, const MapWall& b) const {
  const Vec2 da = backend_->point(a.p[1]) - backend_->point(a.p[0]);
  const Vec2 db = backend_->point(b.p[1]) - backend_->point(b.p[0]);
  return off_right_angle(std::atan2(da.y(), da.x()), std::atan2(db.y(), db.x()));
}

void WallSlam::choose_axis() {
  // The building's axes: the longest wall of the largest group of long
  // walls square to each other (at least three), so that one odd wall
  // (a diagonal, a wall placed from a bad heading) cannot set them.
  std::vector<int> longs;
  for (const MapWall& w : walls_)
    if (wall_length(w) >= options_.right_angle_min_length) longs.push_back(w.id);
  const double tolerance = geometry::deg2rad(options_.right_angle_tolerance_deg);
  double best_support = 0;
  for (int i : longs) {
    int agreeing = 0;
    double support = 0;
    for (int j : longs)
      if (std::abs(off_square(walls_[static_cast<std::size_t>(i)], walls_[static_cast<std::size_t>(j)])) <= tolerance) {
        ++agreeing;
        support += wall_length(walls_[static_cast<std::size_t>(j)]);
      }
    if (agreeing >= 3 && support > best_support) {
      best_support = support;
      axis_wall_ = i;
    }
  }
  if (axis_wall_ < 0) return;
  // The group found, squared to the axis now.
  for (int j : longs)
    if (j != axis_wall_) square_up(walls_[static_cast<std::size_t>(j)]);
}

void WallSlam::square_up(const MapWall& w) {
  if (wall_length(w) < options_.right_angle_min_length) return;
  if (axis_wall_ < 0) {
    choose_axis();
    return;
  }
  if (w.id == axis_wall_) return;
  const MapWall& axis = walls_[static_cast<std::size_t>(axis_wall_)];
  std::vector<int> ids = {w.p[0], w.p[1]};
  for (int p : axis.p)
    if (std::find(ids.begin(), ids.end(), p) == ids.end()) ids.push_back(p);
  backend_->activate(ids);
  const LineAngle a = line_angle(backend_->point(w.p[0]), backend_->point(w.p[1]));
  const LineAngle b = line_angle(backend_->point(axis.p[0]), backend_->point(axis.p[1]));
  const double off = off_square(w, axis);
  if (std::abs(off) > geometry::deg2rad(options_.right_angle_tolerance_deg)) return;
  // h = angle(w) - angle(axis) - k * 90 deg, measured as 0.
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(1, 3 + 2 * static_cast<Eigen::Index>(ids.size()));
  auto add = [&](int point, const Eigen::RowVector2d& g) {
    const auto col = 3 + 2 * (std::find(ids.begin(), ids.end(), point) - ids.begin());
    h.block<1, 2>(0, col) += g;
  };
  for (int e = 0; e < 2; ++e) {
    add(w.p[e], a.jacobian.segment<2>(2 * e));
    add(axis.p[e], -b.jacobian.segment<2>(2 * e));
  }
  Eigen::VectorXd nu(1);
  nu(0) = -off;
  Eigen::MatrixXd r(1, 1);
  r(0, 0) = std::pow(geometry::deg2rad(options_.right_angle_sigma_deg), 2);
  const Eigen::MatrixXd s = backend_->innovation_cov(ids, h, r);
  if (nu(0) * nu(0) / s(0, 0) > options_.right_angle_gate_chi2) {
    ++stats_.right_angle_rejections;
    trace('r', w.id, nu, s, false);
    return;
  }
  const bool accepted = backend_->update(ids, nu, h, r);
  if (accepted) ++stats_.right_angle_updates;
  trace('r', w.id, nu, s, accepted);
}

void WallSlam::square_observation(const Observation& o) {
  if (axis_wall_ < 0 || (o.world[1] - o.world[0]).norm() < options_.right_angle_min_length) return;
  if (o.msg->track_id < 0 || squared_tracks_.count(o.msg->track_id)) return;
  const MapWall& axis = walls_[static_cast<std::size_t>(axis_wall_)];
  const std::vector<int> ids = {axis.p[0], axis.p[1]};
  backend_->activate(ids);
  // The observed line in the world turns with the heading and with nothing
  // else: its angle is the heading plus the angle seen.
  const Eigen::Vector3d pose = backend_->pose();
  const Vec2 q0 = place_point(pose, o.q[0], o.geometry).point, q1 = place_point(pose, o.q[1], o.geometry).point;
  const LineAngle seen = line_angle(q0, q1);
  const LineAngle b = line_angle(backend_->point(axis.p[0]), backend_->point(axis.p[1]));
  const double off = off_right_angle(seen.angle, b.angle);
  if (std::abs(off) > geometry::deg2rad(options_.right_angle_tolerance_deg)) return;
  squared_tracks_.insert(o.msg->track_id);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(1, 7);
  h(0, 2) = 1;
  h.block<1, 4>(0, 3) = -b.jacobian;
  Eigen::VectorXd nu(1);
  nu(0) = -off;
  Eigen::MatrixXd r(1, 1);
  r(0, 0) = std::pow(geometry::deg2rad(options_.right_angle_sigma_deg), 2) + o.r(1, 1);
  Eigen::MatrixXd s = backend_->innovation_cov(ids, h, r);
  if (nu(0) * nu(0) / s(0, 0) > options_.right_angle_gate_chi2) {
    ++stats_.right_angle_rejections;
    trace('r', -1, nu, s, false);
    if (!doubt_heading(square_line(seen.angle, b.angle, (q0 + q1) / 2), nu(0))) return;
    s = backend_->innovation_cov(ids, h, r);
    if (nu(0) * nu(0) / s(0, 0) > options_.right_angle_gate_chi2) return;
  }
  const bool accepted = backend_->update(ids, nu, h, r);
  if (accepted) ++stats_.right_angle_headings;
  trace('r', -1, nu, s, accepted);
}

bool WallSlam::doubt_heading(const SquareLine& line, double innovation) {
  const int needed = options_.right_angle_doubt_count;
  // A gyro's heading does not drift by degrees unseen; lines near square
  // that it refuses are lines that are not square (cars, sheds, debris:
  // on the mock town route doubting them took the ATE from 0.15 to 1.3 m).
  if (needed <= 0 || !heading_from_odometry_alone()) return false;
  const int64_t now = stats_.scans;
  // One wall seen again (as another track) is not another witness: a wall
  // that is simply not square is refused every time it is seen.
  std::erase_if(refused_headings_, [&](const RefusedHeading& r) {
    return now - r.scan >= options_.right_angle_doubt_scans ||
           (r.line.across == line.across && std::abs(r.line.offset - line.offset) < kSameLineOffset);
  });
  refused_headings_.push_back({now, line, innovation});
  if (static_cast<int>(refused_headings_.size()) < needed) return false;

  // One side, and close together: one heading error, not lines that are
  // simply not square (those scatter).
  double lo = innovation, hi = innovation, sum = 0;  // the newest is in the list too
  for (const RefusedHeading& r : refused_headings_) {
    lo = std::min(lo, r.innovation);
    hi = std::max(hi, r.innovation);
    sum += r.innovation;
  }
  if (lo * hi <= 0 || hi - lo > geometry::deg2rad(options_.right_angle_tolerance_deg) / 2) return false;
  const double mean = sum / static_cast<double>(refused_headings_.size());
  grow_pose_doubt(0, std::abs(mean));
  ++stats_.right_angle_doubts;
  refused_headings_.clear();
  return true;
}

}  // namespace wallslam::filters
