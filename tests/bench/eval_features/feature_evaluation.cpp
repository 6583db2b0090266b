#include "feature_evaluation.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "endpoint_detector.hpp"
#include "route.hpp"
#include "simulation.hpp"
#include "wall_extractor.hpp"
#include "wall_messages.hpp"
#include "wallslam/config.hpp"
#include "wallslam/geometry/angles.hpp"
#include "wallslam/geometry/tilt.hpp"
#include "wallslam/metrics.hpp"

namespace wallslam::bench {

namespace {

using features::Line;
using features::Vec2;
namespace msgs = core::msgs;

// A true vertical face seen in the scan plane of one scan.
struct TrueFace {
  int obstacle;
  bool survey;     // a building wall
  Vec2 a, b;       // ends in the scan plane
  Line line;
};

struct ScanTruth {
  geometry::Pose2 pose;
  double pitch = 0, roll = 0;
  sim::BaseState state;
};

Line line_through(const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const Vec2 n(-d.y(), d.x());
  return Line::normalized(n.normalized().dot(a), std::atan2(n.y(), n.x()));
}

// World point -> scan plane of the laser at the true state.
struct ScanPlane {
  Eigen::Matrix2d m;
  Vec2 laser;
  ScanPlane(const sim::BaseState& s, const core::LaserModel& l) {
    const Vec2 offset = geometry::mount_horizontal_offset({l.mount.x, l.mount.y, l.mount.z}, s.attitude.pitch,
                                                          s.attitude.roll);
    laser = Vec2(s.x, s.y) + geometry::rot2(s.yaw) * offset;
    m = geometry::rot2(-l.mount.yaw) * geometry::tilt_map(s.attitude.pitch, s.attitude.roll) * geometry::rot2(-s.yaw);
  }
  Vec2 operator()(const Vec2& world) const { return m * (world - laser); }
};

double bearing(const Vec2& p) { return std::atan2(p.y(), p.x()); }

bool overlaps(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1, const Line& l) {
  const double s0 = std::min(l.along(a0), l.along(a1)), s1 = std::max(l.along(a0), l.along(a1));
  const double t0 = std::min(l.along(b0), l.along(b1)), t1 = std::max(l.along(b0), l.along(b1));
  return std::min(s1, t1) - std::max(s0, t0) > 0.1;
}

// The true face a reported wall is, if any.
const TrueFace* match(const msgs::wall_observation_t& w, const std::vector<TrueFace>& faces) {
  const Line l{w.rho, w.alpha};
  const TrueFace* best = nullptr;
  double best_d = 0.25;
  for (const auto& f : faces) {
    if (std::abs(geometry::angle_diff(f.line.alpha, l.alpha)) > geometry::deg2rad(3)) continue;
    const double d = std::abs(f.line.rho - l.rho);
    if (d < best_d && overlaps({w.x0, w.y0}, {w.x1, w.y1}, f.a, f.b, f.line)) {
      best_d = d;
      best = &f;
    }
  }
  return best;
}

struct Tally {
  int offered = 0, offered_correct = 0, reported = 0, reported_correct = 0;
  int visible = 0, found = 0;
  double rho2 = 0, alpha2 = 0;
  int matched = 0;
  int ends = 0, ends_correct = 0, true_ends = 0, true_ends_found = 0;
  double bearing2 = 0;
  int fences_reported = 0, fences_offered = 0;
  std::vector<float> seconds;
};

}  // namespace

nlohmann::ordered_json evaluate_features(const FeatureEvalOptions& o) {
  const world::World world = world::load_world(o.world);
  core::RobotModel robot;
  if (!o.robot.empty()) robot = core::RobotModel::from_config(core::load_config_file(o.robot, core::Variables()));
  sim::RouteFollower follower(sim::load_route(o.route, world), robot.base);
  sim::Simulation sim(world, robot, {}, o.seed);
  const sim::Scene& scene = sim.scene();

  std::map<int64_t, ScanTruth> taken;
  std::vector<msgs::imu_t> imu;
  std::vector<msgs::laser_scan_t> delivered;
  sim::SensorSink sink;
  sink.scan_taken = [&](int64_t utime, const sim::BaseState& s) {
    taken[utime] = {{s.x, s.y, s.yaw}, s.attitude.pitch, s.attitude.roll, s};
  };
  sink.imu = [&](const msgs::imu_t& m) { imu.push_back(m); };
  sink.scan = [&](const msgs::laser_scan_t& s) { delivered.push_back(s); };

  features::WallExtractor extractor;
  std::vector<features::PriorWall> survey;
  {
    int id = 0;
    for (const auto& w : world.survey_walls()) survey.push_back({id++, w.a, w.b});
  }
  Tally t;
  int processed = 0;
  std::optional<geometry::Pose2> last_pose;
  while (!follower.done() && !follower.stalled() && (o.scans <= 0 || processed < o.scans)) {
    const sim::Command c = follower.command(sim.pose(), sim.now_us() * 1e-6);
    sim.set_command(c.v, c.w);
    sim.step(sink);
    for (const auto& scan : delivered) {
      const ScanTruth& truth = taken.at(scan.utime);
      // The tilt the robot would use: the IMU's, interpolated to the scan.
      double pitch = truth.pitch, roll = truth.roll;
      for (std::size_t i = 1; i < imu.size(); ++i)
        if (imu[i].utime >= scan.utime && imu[i - 1].utime <= scan.utime) {
          const double u = double(scan.utime - imu[i - 1].utime) / double(imu[i].utime - imu[i - 1].utime);
          pitch = imu[i - 1].pitch + u * (imu[i].pitch - imu[i - 1].pitch);
          roll = imu[i - 1].roll + u * (imu[i].roll - imu[i - 1].roll);
        }
      const geometry::Pose2 motion = last_pose ? truth.pose.relative_to(*last_pose) : geometry::Pose2{};
      last_pose = truth.pose;
      features::Prior prior;
      prior.pose = truth.pose;
      prior.cov = Eigen::Vector3d(1e-4, 1e-4, 1e-6).asDiagonal();
      for (const auto& w : survey)
        if ((w.p0 - truth.pose.position()).norm() < 60 || (w.p1 - truth.pose.position()).norm() < 60)
          prior.walls.push_back(w);
      const auto t0 = std::chrono::steady_clock::now();
      const features::ScanPoints points = features::ScanPoints::from_scan(scan, pitch, roll);
      const Vec2 offset = geometry::mount_horizontal_offset(
          {scan.sensor_pose[0], scan.sensor_pose[1], scan.sensor_pose[2]}, pitch, roll);
      std::vector<msgs::wall_observation_t> walls;
      for (const auto& f : extractor.extract(points, motion, offset, o.truth_prior ? &prior : nullptr))
        walls.push_back(features::to_message(f));
      features::detect_endpoints(points, walls);
      t.seconds.push_back(std::chrono::duration<float>(std::chrono::steady_clock::now() - t0).count());
      ++processed;

      // The truth in this scan plane: every vertical face the ideal scan hits.
      const ScanPlane plane(truth.state, robot.laser);
      const auto hits = sim.ideal_hits(truth.state);
      std::map<int, std::vector<Vec2>> seen;  // obstacle -> world points hit within max_range
      std::vector<int> in_view;               // every face hit, at any range
      for (std::size_t b = 0; b < hits.size(); ++b) {
        const auto& h = hits[b];
        if (h.obstacle < 0) continue;
        if (std::find(in_view.begin(), in_view.end(), h.obstacle) == in_view.end()) in_view.push_back(h.obstacle);
        if (h.range > o.max_range) continue;
        const auto kind = scene.obstacle_kind(h.obstacle);
        if (kind == sim::HitKind::Plant) continue;
        const geometry::Segment& s = scene.obstacle_segment(h.obstacle);
        // The hit's position on the face (world frame).
        const double bearing_b = -robot.laser.fov / 2 + b * robot.laser.fov / (robot.laser.beams - 1);
        const Vec2 q(h.range * std::cos(bearing_b), h.range * std::sin(bearing_b));
        const Vec2 world_pt = plane.laser + (plane.m.inverse() * q);
        (void)s;
        seen[h.obstacle].push_back(world_pt);
      }
      std::vector<TrueFace> faces;
      for (int id : in_view) {
        if (scene.obstacle_kind(id) == sim::HitKind::Plant) continue;
        const geometry::Segment& s = scene.obstacle_segment(id);
        TrueFace f{id, scene.obstacle_kind(id) == sim::HitKind::Wall, plane(s.a), plane(s.b), {}};
        f.line = line_through(f.a, f.b);
        faces.push_back(f);
      }
      for (const auto& w : walls) {
        const bool offered = w.map_id >= 0 || w.is_new_wall;
        const TrueFace* f = match(w, faces);
        ++t.reported;
        t.reported_correct += f != nullptr;
        if (offered) {
          ++t.offered;
          t.offered_correct += f != nullptr;
        }
        if (f && scene.obstacle_kind(f->obstacle) == sim::HitKind::Fence) {
          ++t.fences_reported;
          t.fences_offered += offered;
        }
      }
      // Recall: survey walls showing >= min_wall of themselves within range.
      for (const auto& f : faces) {
        if (!f.survey || !seen.count(f.obstacle)) continue;
        const auto& pts = seen[f.obstacle];
        const geometry::Segment& s = scene.obstacle_segment(f.obstacle);
        const Vec2 dir = (s.b - s.a).normalized();
        double lo = 1e300, hi = -1e300;
        for (const auto& p : pts) {
          lo = std::min(lo, (p - s.a).dot(dir));
          hi = std::max(hi, (p - s.a).dot(dir));
        }
        if (hi - lo < o.min_wall || s.length() < o.min_wall) continue;
        ++t.visible;
        const msgs::wall_observation_t* found = nullptr;
        for (const auto& w : walls)
          if (match(w, faces) == &f) found = &w;
        if (!found) continue;
        ++t.found;
        ++t.matched;
        t.rho2 += std::pow(found->rho - f.line.rho, 2);
        t.alpha2 += std::pow(geometry::angle_diff(found->alpha, f.line.alpha), 2);
        // Its true ends in view: hit points reach within 0.5 m of them.
        for (const auto& end_world : {s.a, s.b}) {
          const bool in_view = std::abs((end_world - s.a).dot(dir) - lo) < 0.5 || std::abs((end_world - s.a).dot(dir) - hi) < 0.5;
          if (!in_view) continue;
          ++t.true_ends;
          const Vec2 end = plane(end_world);
          for (int e = 0; e < 2; ++e)
            if (found->end_real[e] && std::abs(geometry::angle_diff(found->end_bearing[e], bearing(end))) < geometry::deg2rad(2)) {
              ++t.true_ends_found;
              break;
            }
        }
      }
      // Endpoint precision: every real end of the walls offered to the
      // filter, against every true face end (within a beam's spacing).
      for (const auto& w : walls)
        for (int e = 0; e < 2; ++e) {
          if (!w.end_real[e] || !(w.map_id >= 0 || w.is_new_wall)) continue;
          ++t.ends;
          const Vec2 reported = e == 0 ? Vec2(w.x0, w.y0) : Vec2(w.x1, w.y1);
          double best = 1e300, best_bearing = 0;
          for (const auto& f : faces)
            for (const Vec2& end : {f.a, f.b}) {
              const double d = (end - reported).norm();
              if (d < best) {
                best = d;
                best_bearing = geometry::angle_diff(w.end_bearing[e], bearing(end));
              }
            }
          const double tolerance = std::max(0.5, reported.norm() * robot.laser.fov / (robot.laser.beams - 1));
          if (best < tolerance && std::abs(best_bearing) < geometry::deg2rad(2)) {
            ++t.ends_correct;
            t.bearing2 += best_bearing * best_bearing;
          }
        }
    }
    delivered.clear();
    if (imu.size() > 64) imu.erase(imu.begin(), imu.end() - 32);
  }

  nlohmann::ordered_json j;
  const auto timing = core::summarize_times(t.seconds);
  auto ratio = [](int a, int b) { return b ? double(a) / b : 0.0; };
  j["world"] = world.name;
  j["prior"] = o.truth_prior ? "truth" : "none";
  j["scans"] = processed;
  j["walls_reported"] = t.reported;
  j["walls_offered"] = t.offered;
  j["precision"] = ratio(t.offered_correct, t.offered);
  j["precision_all"] = ratio(t.reported_correct, t.reported);
  j["recall"] = ratio(t.found, t.visible);
  j["visible_walls"] = t.visible;
  j["rho_rmse_m"] = t.matched ? std::sqrt(t.rho2 / t.matched) : 0.0;
  j["alpha_rmse_deg"] = t.matched ? geometry::rad2deg(std::sqrt(t.alpha2 / t.matched)) : 0.0;
  j["endpoint_precision"] = ratio(t.ends_correct, t.ends);
  j["endpoint_recall"] = ratio(t.true_ends_found, t.true_ends);
  j["endpoint_bearing_rmse_deg"] = t.ends_correct ? geometry::rad2deg(std::sqrt(t.bearing2 / t.ends_correct)) : 0.0;
  j["endpoints_reported"] = t.ends;
  j["fence_walls_reported"] = t.fences_reported;
  j["fence_walls_offered"] = t.fences_offered;
  j["us_per_scan_median"] = timing.median * 1e6;
  j["us_per_scan_p99"] = timing.p99 * 1e6;
  return j;
}

}  // namespace wallslam::bench
