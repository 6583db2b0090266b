// octomap_builder: every tilted scan into a 3-D occupancy OcTree, written as
// octomap.bt, with a 2.5-D height picture (see README.md).

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include <octomap/OcTree.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "leaf_walk.hpp"
#include "scan_cells.hpp"
#include "wallslam/canvas/figure.hpp"
#include "wallslam/geometry/tilt.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::sinks {

using namespace core;

class OctomapBuilder : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s("octomap_builder", PluginKind::Sink,
                 "Inserts every tilted laser scan, at its estimated pose with the measured pitch and roll, into a "
                 "3-D OctoMap occupancy tree (octomap.bt) and draws its 2.5-D height map (octomap_height.png)");
    s.param("bt_file", "octomap.bt", "", "OcTree file, OctoMap's binary format (empty: none)");
    s.param("png_file", "octomap_height.png", "", "Height picture: the top of the occupied cells per column (empty: none)");
    s.param("resolution", 0.2, "m", "Leaf size of the tree").range(0.02, 5);
    s.param("max_range", 30.0, "m", "Beams are inserted up to this range (longer ones clear space only that far)").range(1, 1000);
    s.param("scan_every", 1, "scans", "Insert every n-th scan").range(1, 1e6);
    s.param("px_per_m", 4.0, "px/m", "Scale of the height picture").range(0.1, 100);
    s.subscribes_port<msgs::laser_scan_t>("scan", "Laser scans");
    s.subscribes_port<msgs::pose_t>("pose", "Estimated poses (x, y, heading; pitch and roll from the inertial unit)");
    s.subscribes_port<msgs::ground_truth_t>("ground_truth", "True poses: their height is used for z (else z = 0)", false);
    return s;
  }

  explicit OctomapBuilder(NodeContext& ctx) : ctx_(ctx), tree_(ctx.params().get_double("resolution")) {
    const auto& p = ctx.params();
    max_range_ = p.get_double("max_range");
    every_ = p.get_int("scan_every");
    ctx.subscribe<msgs::laser_scan_t>("scan", [this](const msgs::laser_scan_t& m) {
      if (seen_++ % every_ == 0) scans_[m.utime] = m;
      while (scans_.size() > 50) scans_.erase(scans_.begin());
    });
    ctx.subscribe<msgs::ground_truth_t>("ground_truth", [this](const msgs::ground_truth_t& m) { height_ = m.z; });
    ctx.subscribe<msgs::pose_t>("pose", [this](const msgs::pose_t& m) { on_pose(m); });
  }

  void finish() override {
    auto& m = ctx_.metrics();
    m.count("scans_inserted", inserted_);
    if (inserted_ == 0) {
      m.fault("no_scans", "no scan met its pose; nothing written");
      return;
    }
    tree_.updateInnerOccupancy();  // scans went in lazily
    m.count("leaves", static_cast<int64_t>(tree_.getNumLeafNodes()));
    const std::string bt = ctx_.params().get_string("bt_file");
    if (!bt.empty()) {
      io::write_atomic(ctx_.output_dir() / bt, [&](const std::string& f) {
        if (!write_quietly(f)) throw std::runtime_error("cannot write " + bt);
      });
    }
    const std::string png = ctx_.params().get_string("png_file");
    if (!png.empty()) {
      io::write_atomic(ctx_.output_dir() / png, [&](const std::string& f) { return write_height_png(f); });
    }
  }

 private:
  void on_pose(const msgs::pose_t& m) {
    auto it = scans_.find(m.utime);
    if (it == scans_.end()) return;
    insert(m, it->second);
    scans_.erase(scans_.begin(), std::next(it));
  }

  // The scan's points in 3-D: sensor frame -> robot (mount) -> world (the
  // pose's heading, the inertial pitch and roll, the height if known).
  void insert(const msgs::pose_t& pose, const msgs::laser_scan_t& s) {
    const Eigen::Matrix3d mount = geometry::rotation_zyx(s.sensor_pose[3], s.sensor_pose[4], s.sensor_pose[5]);
    const Eigen::Vector3d mount_at(s.sensor_pose[0], s.sensor_pose[1], s.sensor_pose[2]);
    const Eigen::Matrix3d body = geometry::rotation_zyx(pose.theta, pose.pitch, pose.roll);
    const Eigen::Vector3d body_at(pose.x, pose.y, height_);
    const Eigen::Vector3d origin = body * mount_at + body_at;
    octomap::Pointcloud cloud;
    for (int i = 0; i < s.nranges; ++i) {
      const double r = s.ranges[static_cast<std::size_t>(i)];
      if (!std::isfinite(r) || r <= s.range_min || r >= s.range_max) continue;
      const double a = s.angle_min + i * static_cast<double>(s.angle_increment);
      const Eigen::Vector3d p = body * (mount * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0) + mount_at) + body_at;
      cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
    }
    // As tree_.insertPointCloud(cloud, origin, max_range_, lazy_eval = true)
    // would, the same tree, without its hash sets (scan_cells.hpp).
    cells_.compute(tree_, cloud,
                   octomap::point3d(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                                    static_cast<float>(origin.z())),
                   max_range_);
    for (const octomap::OcTreeKey& key : cells_.free_cells()) tree_.updateNode(key, false, /*lazy_eval=*/true);
    for (const octomap::OcTreeKey& key : cells_.occupied_cells()) tree_.updateNode(key, true, /*lazy_eval=*/true);
    ++inserted_;
  }

  // OctoMap's library reports every write on stderr (its debug messages are
  // compiled in); the run's stderr is for warnings and errors.
  bool write_quietly(const std::string& file) {
    std::fflush(stderr);
    const int saved = ::dup(STDERR_FILENO), null = ::open("/dev/null", O_WRONLY);
    if (saved >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    const bool ok = tree_.writeBinary(file);
    std::fflush(stderr);
    if (saved >= 0) {
      ::dup2(saved, STDERR_FILENO);
      ::close(saved);
    }
    if (null >= 0) ::close(null);
    return ok;
  }

  // Top of the occupied cells in each column, coloured from low to high
  // (viridis: dark blue to yellow, readable without colour vision), with
  // the colour bar of the heights in the bottom band.
  bool write_height_png(const std::string& file) const {
    // One walk over the leaves: the box of all of them, the occupied ones.
    LeafBounds box;
    std::vector<OcTreeLeaf> occupied;
    for_each_leaf(tree_, [&](const OcTreeLeaf& leaf) {
      add_leaf(box, leaf);
      if (tree_.isNodeOccupied(leaf.node)) occupied.push_back(leaf);
    });
    const double x0 = box.min[0], y0 = box.min[1], z0 = box.min[2];
    const double x1 = box.max[0], y1 = box.max[1], z1 = box.max[2];
    canvas::Figure f("OctoMap: top of the occupied cells", ctx_.run_label());
    f.set_scale(ctx_.params().get_double("px_per_m"));
    f.set_extent(x0 - 1, y0 - 1, x1 + 1, y1 + 1);
    // Drawn at the figure's own scale, so that no cell is lost to resampling.
    const double k = f.layout().scale;
    const int w = std::clamp(static_cast<int>(std::ceil((x1 - x0) * k)), 1, 6000);
    const int h = std::clamp(static_cast<int>(std::ceil((y1 - y0) * k)), 1, 6000);
    cv::Mat top(h, w, CV_32F, cv::Scalar(-1e9));
    for (const OcTreeLeaf& leaf : occupied) {
      const int c = std::clamp(static_cast<int>((leaf.x - x0) / (x1 - x0) * w), 0, w - 1);
      const int r = std::clamp(static_cast<int>((y1 - leaf.y) / (y1 - y0) * h), 0, h - 1);
      top.at<float>(r, c) = std::max(top.at<float>(r, c), static_cast<float>(leaf.z));
    }
    cv::Mat scaled(h, w, CV_8U, cv::Scalar(0)), mask = top > -1e8;
    const double span = std::max(1e-6, z1 - z0);
    top.convertTo(scaled, CV_8U, 255.0 / span, -255.0 * z0 / span);
    cv::Mat color;
    cv::applyColorMap(scaled, color, cv::COLORMAP_VIRIDIS);
    cv::Mat raster(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
    color.copyTo(raster, mask);
    f.raster(raster, x0, y0, x1, y1);
    f.colour_bar(z0, z1, "m high", [](double t) {
      cv::Mat one(1, 1, CV_8U, cv::Scalar(std::clamp(t, 0.0, 1.0) * 255)), c;
      cv::applyColorMap(one, c, cv::COLORMAP_VIRIDIS);
      const cv::Vec3b v = c.at<cv::Vec3b>(0, 0);
      return canvas::Colour{v[2], v[1], v[0]};
    });
    return f.write_png(file);
  }

  NodeContext& ctx_;
  octomap::OcTree tree_;
  ScanCells cells_;
  std::map<int64_t, msgs::laser_scan_t> scans_;
  double max_range_ = 30, height_ = 0;
  int64_t every_ = 1, seen_ = 0, inserted_ = 0;
};

}  // namespace wallslam::sinks

WALLSLAM_PLUGIN(wallslam::sinks::OctomapBuilder)
