// explore_report: what an exploration run achieved, as explore_metrics.json
// and explore.png (see README.md).

#include <array>
#include <cmath>
#include <optional>

#include <nlohmann/json.hpp>

#include "explore_drawing.hpp"
#include "wallslam/eval/map_metrics.hpp"
#include "wallslam/eval/map_report.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/io/json_text.hpp"
#include "wallslam/registry.hpp"
#include "world.hpp"

namespace wallslam::sinks {

using namespace core;
using geometry::Segment;
using Vec2 = Eigen::Vector2d;

namespace {

// The part of `s` inside the rectangle (Liang-Barsky), if any.
std::optional<Segment> clip(const Segment& s, const std::array<double, 4>& r) {
  double t0 = 0, t1 = 1;
  const Vec2 d = s.b - s.a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {s.a.x() - r[0], r[2] - s.a.x(), s.a.y() - r[1], r[3] - s.a.y()};
  for (int i = 0; i < 4; ++i) {
    if (std::abs(p[i]) < 1e-12) {
      if (q[i] < 0) return std::nullopt;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  if (t1 - t0 < 1e-9) return std::nullopt;
  return Segment{s.a + t0 * d, s.a + t1 * d};
}

}  // namespace

class ExploreReport : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s("explore_report", PluginKind::Sink,
                 "What an exploration achieved: survey-wall coverage inside the region, path length, duration, "
                 "collisions, time stuck, distance from home (explore_metrics.json) and explore.png");
    s.path("world", "", "World file: its survey walls measure the coverage (optional: no coverage without)");
    s.param("metrics_file", "explore_metrics.json", "", "Metrics file (output folder; empty: none)");
    s.param("png_file", "explore.png", "", "Picture (empty: none)");
    s.param("coverage_distance", 0.3, "m", "A survey wall is mapped where a map wall lies this close").range(0.01, 100);
    s.param("px_per_m", 4.0, "px/m", "Scale of the picture").range(0.1, 100);
    s.subscribes_port<msgs::explorer_state_t>("state", "The explorer's state (region, decision points, status)");
    s.subscribes_port<msgs::pose_t>("pose", "Estimated poses");
    s.subscribes_port<msgs::map_t>("map", "The filter's map (the last one counts)", false);
    s.subscribes_port<msgs::sim_status_t>("sim_status", "The simulator's bookkeeping (collisions, time stuck)", false);
    s.subscribes_port<msgs::ground_truth_t>("ground_truth", "True poses (home distance, true path)", false);
    return s;
  }

  explicit ExploreReport(NodeContext& ctx) : ctx_(ctx) {
    ctx.subscribe<msgs::explorer_state_t>("state", [this](const msgs::explorer_state_t& m) {
      if (!first_state_) first_state_ = m.utime;
      state_ = m;
    });
    ctx.subscribe<msgs::pose_t>("pose", [this](const msgs::pose_t& m) {
      path_.push_back({m.utime, geometry::Pose2{m.x, m.y, m.theta}});
    });
    ctx.subscribe<msgs::map_t>("map", [this](const msgs::map_t& m) { map_ = m; });
    ctx.subscribe<msgs::sim_status_t>("sim_status", [this](const msgs::sim_status_t& m) { sim_ = m; });
    ctx.subscribe<msgs::ground_truth_t>("ground_truth", [this](const msgs::ground_truth_t& m) {
      truth_.push_back({m.utime, geometry::Pose2{m.x, m.y, m.yaw}});
    });
  }

  void finish() override {
    if (!state_) {
      ctx_.metrics().fault("no_state", "no explorer state arrived; nothing written");
      return;
    }
    ExploreScene scene;
    for (int i = 0; i < 4; ++i) scene.region[static_cast<std::size_t>(i)] = state_->region[i];
    if (map_) scene.map = map::map_from_message(*map_);
    scene.path = geometry::positions(path_);
    scene.truth = geometry::positions(truth_);
    for (const auto& d : state_->points) scene.decisions.push_back({{d.x, d.y}, d.choices_total, d.choices_open});
    const std::string world = ctx_.params().get_string("world");
    if (!world.empty())
      for (const auto& w : world::load_world(world).survey_walls())
        if (auto c = clip(w, scene.region)) scene.survey.push_back(*c);

    nlohmann::ordered_json j = measure(scene, !world.empty());
    scene.title = "Exploration by " + state_->strategy + ": coverage " + format_percent(j["coverage_frac"]) + ", " +
                  std::to_string(static_cast<int>(std::lround(j["path_length_m"].get<double>()))) + " m driven (ended: " +
                  state_->status + ")";
    scene.subtitle = ctx_.run_label();
    scene.px_per_m = ctx_.params().get_double("px_per_m");
    const Params& p = ctx_.params();
    if (!p.get_string("metrics_file").empty())
      io::write_file_atomic(ctx_.output_dir() / p.get_string("metrics_file"), io::json_text(j) + "\n");
    if (!p.get_string("png_file").empty())
      io::write_atomic(ctx_.output_dir() / p.get_string("png_file"),
                       [&](const std::string& f) { return write_explore_png(scene, f); });
  }

 private:
  nlohmann::ordered_json measure(const ExploreScene& scene, bool have_world) const {
    nlohmann::ordered_json j;
    eval::SurveyOptions o;
    o.coverage_distance = ctx_.params().get_double("coverage_distance");
    // The map as it is; and, since a SLAM map's frame is its own (half a
    // degree of heading lost early puts far walls a metre off a map that is
    // right in itself), also moved onto the survey by its best rigid fit.
    // The whole survey in the region counts (no path: every wall seen);
    // sampled once for the three frames.
    const std::vector<eval::SurveySample> samples = eval::sample_survey(scene.survey, {}, {}, o);
    const auto measure = [&](const map::MapFile& map) {
      return eval::sampled_survey_metrics(map, scene.survey, samples, o);
    };
    const eval::SurveyMetrics m = measure(scene.map);
    // And in the frame the ATE is measured in: moved as the estimated path
    // aligns with the true one (no help from the survey).
    const std::optional<geometry::Pose2> path_motion = eval::trajectory_alignment(path_, truth_);
    const geometry::Pose2 fit = eval::align_map_to_survey(scene.map, scene.survey, o, path_motion);
    const eval::SurveyMetrics aligned = measure(eval::moved_map(scene.map, fit));
    j["strategy"] = state_->strategy;
    j["status"] = state_->status;
    if (have_world) j["coverage_frac"] = m.coverage();
    else j["coverage_frac"] = nullptr;
    if (have_world) j["coverage_frac_aligned"] = aligned.coverage();
    else j["coverage_frac_aligned"] = nullptr;
    if (have_world && path_motion)
      j["coverage_frac_trajectory_aligned"] = measure(eval::moved_map(scene.map, *path_motion)).coverage();
    else j["coverage_frac_trajectory_aligned"] = nullptr;
    j["align_rotation_deg"] = fit.theta * 180 / M_PI;
    j["align_shift_m"] = fit.position().norm();
    j["survey_length_m"] = m.seen_length;
    j["mapped_length_m"] = m.mapped_length;
    j["path_length_m"] = sim_ ? sim_->distance : state_->path_length;
    j["duration_s"] = (state_->utime - *first_state_) * 1e-6;
    if (sim_) {
      j["collisions"] = sim_->collisions;
      j["stuck_s"] = sim_->stuck_time;
    } else {
      j["collisions"] = nullptr;
      j["stuck_s"] = nullptr;
    }
    // The truth says how far from home the robot really ended; without it,
    // the estimate.
    const auto& track = truth_.size() > 1 ? truth_ : path_;
    j["home_distance_m"] = track.size() > 1 ? (track.back().pose.position() - track.front().pose.position()).norm() : 0.0;
    j["decision_points"] = scene.decisions.size();
    j["map_walls"] = scene.map.walls.size();
    // The same figures in metrics.json, for batch summaries.
    for (const char* key : {"coverage_frac", "coverage_frac_aligned", "coverage_frac_trajectory_aligned", "path_length_m", "duration_s", "collisions",
                            "stuck_s", "home_distance_m"})
      if (j[key].is_number()) ctx_.metrics().set(key, j[key].get<double>());
    return j;
  }

  static std::string format_percent(const nlohmann::ordered_json& v) {
    if (!v.is_number()) return "n/a";
    return std::to_string(static_cast<int>(std::lround(100 * v.get<double>()))) + "%";
  }

  NodeContext& ctx_;
  std::optional<msgs::explorer_state_t> state_;
  std::optional<int64_t> first_state_;
  std::optional<msgs::map_t> map_;
  std::optional<msgs::sim_status_t> sim_;
  std::vector<geometry::StampedPose2> path_, truth_;
};

}  // namespace wallslam::sinks

WALLSLAM_PLUGIN(wallslam::sinks::ExploreReport)
