#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "wallslam/error.hpp"
#include "wallslam/eval/trajectory.hpp"

namespace wallslam::eval {

using geometry::Pose2;

Alignment parse_alignment(const std::string& name) {
  if (name == "none") return Alignment::None;
  if (name == "first") return Alignment::First;
  if (name == "se2") return Alignment::SE2;
  throw std::invalid_argument("unknown alignment '" + name + "' (expected none, first or se2)");
}

Pose2 to_pose2(const StampedPose& p) { return {p.x, p.y, p.yaw()}; }

std::vector<PosePair> associate(const std::vector<StampedPose>& est, const std::vector<StampedPose>& gt,
                                double max_dt) {
  std::vector<PosePair> pairs;
  if (gt.empty()) return pairs;
  std::size_t j = 0;
  for (const auto& e : est) {
    while (j + 1 < gt.size() && std::abs(gt[j + 1].t - e.t) <= std::abs(gt[j].t - e.t)) ++j;
    if (std::abs(gt[j].t - e.t) <= max_dt) pairs.push_back({e.t, to_pose2(e), to_pose2(gt[j])});
  }
  return pairs;
}

Pose2 alignment(const std::vector<PosePair>& pairs, Alignment how) {
  if (pairs.empty() || how == Alignment::None) return {};
  if (how == Alignment::First) return pairs.front().gt.compose(pairs.front().est.inverse());
  // Least squares rotation + translation of est positions onto gt positions.
  Eigen::Vector2d me(0, 0), mg(0, 0);
  for (const auto& p : pairs) {
    me += p.est.position();
    mg += p.gt.position();
  }
  me /= double(pairs.size());
  mg /= double(pairs.size());
  double sxx = 0, sxy = 0;
  for (const auto& p : pairs) {
    const Eigen::Vector2d a = p.est.position() - me, b = p.gt.position() - mg;
    sxx += a.dot(b);
    sxy += a.x() * b.y() - a.y() * b.x();
  }
  const double theta = std::atan2(sxy, sxx);
  const Eigen::Vector2d t = mg - geometry::Pose2{0, 0, theta}.transform(me);
  return {t.x(), t.y(), theta};
}

void apply_alignment(std::vector<PosePair>& pairs, const Pose2& t) {
  for (auto& p : pairs) p.est = t.compose(p.est);
}

AteStats absolute_error(const std::vector<PosePair>& aligned) {
  AteStats s;
  s.poses = aligned.size();
  if (aligned.empty()) return s;
  double sum = 0, sum2 = 0;
  for (const auto& p : aligned) {
    const double e = (p.est.position() - p.gt.position()).norm();
    sum += e;
    sum2 += e * e;
    s.max = std::max(s.max, e);
  }
  s.mean = sum / double(aligned.size());
  s.rmse = std::sqrt(sum2 / double(aligned.size()));
  s.final_position_error = (aligned.back().est.position() - aligned.back().gt.position()).norm();
  s.final_heading_error = geometry::angle_diff(aligned.back().est.theta, aligned.back().gt.theta);
  return s;
}

RpeStats relative_error(const std::vector<PosePair>& pairs, double segment_m) {
  RpeStats s;
  std::vector<double> travelled(pairs.size(), 0.0);
  for (std::size_t i = 1; i < pairs.size(); ++i)
    travelled[i] = travelled[i - 1] + (pairs[i].gt.position() - pairs[i - 1].gt.position()).norm();
  double trans = 0, rot = 0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    while (j < pairs.size() && travelled[j] - travelled[i] < segment_m) ++j;
    if (j >= pairs.size()) break;
    const double length = travelled[j] - travelled[i];
    const Pose2 de = pairs[j].est.relative_to(pairs[i].est);
    const Pose2 dg = pairs[j].gt.relative_to(pairs[i].gt);
    const Pose2 err = de.relative_to(dg);
    trans += std::hypot(err.x, err.y) / length;
    rot += std::abs(err.theta) * 180.0 / geometry::kPi / length;
    ++s.segments;
  }
  if (s.segments) {
    s.trans_per_m = trans / double(s.segments);
    s.rot_deg_per_m = rot / double(s.segments);
  }
  return s;
}

HeadingStepStats heading_step_error(const std::vector<PosePair>& pairs, double threshold_rad) {
  HeadingStepStats s;
  for (std::size_t i = 1; i < pairs.size(); ++i) {
    const double turn_est = geometry::angle_diff(pairs[i].est.theta, pairs[i - 1].est.theta);
    const double turn_gt = geometry::angle_diff(pairs[i].gt.theta, pairs[i - 1].gt.theta);
    const double e = std::abs(geometry::angle_diff(turn_est, turn_gt));
    s.max_error = std::max(s.max_error, e);
    if (e > threshold_rad) ++s.over_threshold;
    ++s.steps;
  }
  return s;
}

std::vector<Relation> read_relations(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw core::InputError(core::SourceLocation(file.string()), "cannot read relations file");
  std::vector<Relation> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ss(line);
    double t1, t2, x, y, z, roll, pitch, yaw;
    if (!(ss >> t1 >> t2 >> x >> y >> z >> roll >> pitch >> yaw))
      throw core::InputError(core::SourceLocation(file.string(), number),
                             "expected 8 numbers 't1 t2 x y z roll pitch yaw'");
    (void)z;
    (void)roll;
    (void)pitch;
    const Pose2 delta{x, y, yaw};
    if (t2 >= t1) out.push_back({t1, t2, delta, false});
    else out.push_back({t2, t1, delta.inverse(), true});
  }
  return out;
}

namespace {

std::optional<Pose2> nearest(const std::vector<StampedPose>& poses, double t, double max_dt) {
  if (poses.empty()) return std::nullopt;
  const auto it = std::lower_bound(poses.begin(), poses.end(), t,
                                   [](const StampedPose& p, double tt) { return p.t < tt; });
  const StampedPose* best = nullptr;
  if (it != poses.end()) best = &*it;
  if (it != poses.begin() && (!best || std::abs((it - 1)->t - t) < std::abs(best->t - t))) best = &*(it - 1);
  if (!best || std::abs(best->t - t) > max_dt) return std::nullopt;
  return to_pose2(*best);
}

void mean_std(const std::vector<double>& v, double* mean, double* stddev) {
  if (v.empty()) return;
  double m = 0;
  for (double x : v) m += x;
  m /= double(v.size());
  double var = 0;
  for (double x : v) var += (x - m) * (x - m);
  *mean = m;
  *stddev = v.size() > 1 ? std::sqrt(var / double(v.size() - 1)) : 0.0;
}

}  // namespace

RelationStats relation_error(const std::vector<StampedPose>& est, const std::vector<Relation>& relations,
                             double max_dt) {
  RelationStats s;
  std::vector<double> trans, rot;
  for (const auto& r : relations) {
    const auto a = nearest(est, r.t1, max_dt), b = nearest(est, r.t2, max_dt);
    if (!a || !b) {
      ++s.skipped;
      ++(a ? s.no_pose_at_t2 : s.no_pose_at_t1);
      continue;
    }
    s.inverted += r.inverted;
    const Pose2 err = b->relative_to(*a).relative_to(r.delta);
    trans.push_back(std::hypot(err.x, err.y));
    rot.push_back(std::abs(err.theta) * 180.0 / geometry::kPi);
  }
  s.used = trans.size();
  mean_std(trans, &s.trans_mean, &s.trans_std);
  mean_std(rot, &s.rot_mean, &s.rot_std);
  return s;
}

}  // namespace wallslam::eval
