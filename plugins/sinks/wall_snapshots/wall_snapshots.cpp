// wall_snapshots: a few scans drawn with the walls found in them
// (see README.md).

#include <algorithm>
#include <cmath>
#include <deque>

#include "wallslam/io/atomic_file.hpp"
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "wallslam/canvas/figure.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::sinks {

using namespace core;

class WallSnapshots : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s("wall_snapshots", PluginKind::Sink,
                 "Draws chosen scans (raw points) with the walls and endpoints found in them, panels in one PNG");
    s.param("file", "wall_snapshots.png", "", "Picture to write (output folder)");
    s.param("every", 40, "scans", "Draw every n-th scan that has walls").range(1, 1e6);
    s.param("first", 0, "", "Skip scans before this sequence number").range(0, 1e9);
    s.param("panels", 6, "", "How many scans to draw").range(1, 24);
    s.param("columns", 3, "", "Panels per row").range(1, 8);
    s.param("range", 20.0, "m", "Extent drawn around the laser").range(1, 1000);
    s.param("panel_px", 420, "px", "Size of one panel").range(100, 2000);
    s.subscribes_port<msgs::laser_scan_t>("scan", "Laser scans");
    s.subscribes_port<msgs::wall_observations_t>("walls", "Walls found in each scan");
    return s;
  }

  explicit WallSnapshots(NodeContext& ctx) : ctx_(ctx) {
    const Params& p = ctx.params();
    every_ = p.get_int("every");
    first_ = p.get_int("first");
    panels_ = p.get_int("panels");
    ctx.subscribe<msgs::laser_scan_t>("scan", [this](const msgs::laser_scan_t& s) {
      scans_.push_back(s);
      while (scans_.size() > 32) scans_.pop_front();
    });
    ctx.subscribe<msgs::wall_observations_t>("walls", [this](const msgs::wall_observations_t& w) { on_walls(w); });
  }

  void finish() override {
    if (drawn_.empty()) return;
    const Params& p = ctx_.params();
    const int columns = static_cast<int>(std::min<long long>(p.get_int("columns"), static_cast<long long>(drawn_.size())));
    const int rows = static_cast<int>((drawn_.size() + columns - 1) / columns);
    int pw = 0, ph = 0;  // panels differ in height when their legends do
    for (const auto& d : drawn_) pw = std::max(pw, d.cols), ph = std::max(ph, d.rows);
    const int head = 34;
    cv::Mat sheet(head + rows * ph, columns * pw, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(sheet, "Walls found in chosen scans: " + ctx_.run_label(), {12, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6,
                {0, 0, 0}, 2, cv::LINE_AA);
    for (std::size_t i = 0; i < drawn_.size(); ++i)
      drawn_[i].copyTo(sheet(cv::Rect(int(i % columns) * pw, head + int(i / columns) * ph, drawn_[i].cols, drawn_[i].rows)));
    io::write_atomic(ctx_.output_dir() / p.get_string("file"), [&](const std::string& f) { return cv::imwrite(f, sheet); });
    ctx_.metrics().count("panels", static_cast<int64_t>(drawn_.size()));
  }

 private:
  void on_walls(const msgs::wall_observations_t& w) {
    if (static_cast<long long>(drawn_.size()) >= panels_ || w.nwalls == 0 || w.scan_seq < first_) return;
    if (eligible_++ % every_ != 0) return;
    for (const auto& s : scans_)
      if (s.utime == w.utime) {
        drawn_.push_back(draw(s, w));
        return;
      }
  }

  // One panel: the scan in the laser's frame (forward up), its walls by
  // origin (tracked, map, new; thick when the filter uses it), their real
  // ends (ring: an end; bigger ring: a corner).
  cv::Mat draw(const msgs::laser_scan_t& scan, const msgs::wall_observations_t& w) const {
    namespace st = canvas::style;
    const Params& p = ctx_.params();
    const double r = p.get_double("range");
    auto at = [](double u, double v) { return Eigen::Vector2d(-v, u); };
    canvas::Figure f("Scan " + std::to_string(scan.seq) + ": " + std::to_string(w.nwalls) + " walls");
    f.set_extent(-r, -r / 4, r, r * 7 / 4);
    f.set_scale(static_cast<double>(p.get_int("panel_px")) / (2 * r));
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < scan.nranges; ++i) {
      const float range = scan.ranges[static_cast<std::size_t>(i)];
      if (!std::isfinite(range) || range <= scan.range_min || range >= scan.range_max) continue;
      const double b = scan.angle_min + i * double(scan.angle_increment);
      points.push_back(at(range * std::cos(b), range * std::sin(b)));
    }
    f.points(points, st::kGrey, "laser points");
    f.marks({at(0, 0)}, {st::kBlack, 0.2, 4, false}, "laser");
    const canvas::Colour colours[3] = {st::kGreen, st::kBlue, st::kVermillion};
    const char* origins[3] = {"tracked", "map", "new"};
    std::vector<Eigen::Vector2d> ends, corners;
    for (const auto& wall : w.walls) {
      const int o = std::clamp<int>(wall.origin, 0, 2);
      const bool used = wall.is_new_wall || wall.map_id >= 0;
      f.segments({{at(wall.x0, wall.y0), at(wall.x1, wall.y1)}}, {colours[o], used ? 3.0 : 1.0, canvas::Dash::Solid},
                 std::string(origins[o]) + (used ? " wall, used" : " wall"));
      for (int e = 0; e < 2; ++e)
        if (wall.end_real[e])
          (wall.end_kind[e] == msgs::wall_observation_t::END_CORNER ? corners : ends)
              .push_back(e == 0 ? at(wall.x0, wall.y0) : at(wall.x1, wall.y1));
    }
    f.marks(ends, {st::kBlack, 0, 4, true}, "real end");
    f.marks(corners, {st::kBlack, 0, 7, true}, "corner");
    return f.render();
  }

  NodeContext& ctx_;
  long long every_ = 1, first_ = 0, panels_ = 6, eligible_ = 0;
  std::deque<msgs::laser_scan_t> scans_;
  std::vector<cv::Mat> drawn_;
};

}  // namespace wallslam::sinks

WALLSLAM_PLUGIN(wallslam::sinks::WallSnapshots)
