// mrpt_icp_slam: MRPT's ICP metric-map builder (the engine of its icp-slam
// app) as a filter, the baseline for wallslam's own filters (see README.md).

#include <deque>
#include <filesystem>
#include <sstream>
#include <optional>

#include <Eigen/Geometry>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/slam/CMetricMapBuilderICP.h>

#include "wallslam/error.hpp"
#include "wallslam/geometry/pose2.hpp"
#include "ground_truth_anchor.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/mrpt/convert.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::filters {

using namespace core;
using geometry::Pose2;

namespace {

// MRPT's classic icp-slam demo configuration (a planar point map, classic
// ICP), with every scan point used for the registration: MRPT's demo
// decimates by 5 and notes that 1 is the most accurate; at 40 m range the
// far returns are already 0.7 m apart.
const char* kDefaultConfig = R"ini(
[ICP]
maxIterations = 80
minAbsStep_trans = 1e-6
minAbsStep_rot = 1e-6
thresholdDist = 0.3
thresholdAng_DEG = 5
ALFA = 0.8
smallestThresholdDist = 0.05
onlyClosestCorrespondences = true
onlyUniqueRobust = true
ICP_algorithm = icpClassic
corresponding_points_decimation = 1
[MappingApplication]
localizationLinDistance = 0.2
localizationAngDistance = 5
insertionLinDistance = 1.2
insertionAngDistance = 45.0
minICPgoodnessToAccept = 0.40
matchAgainstTheGrid = 0
occupancyGrid_count = 0
gasGrid_count = 0
landmarksMap_count = 0
beaconMap_count = 0
pointsMap_count = 1
likelihoodMapSelection = -1
[MappingApplication_pointsMap_00_insertOpts]
minDistBetweenLaserPoints = 0.05
fuseWithExisting = false
isPlanarMap = 1
)ini";

}  // namespace

class MrptIcpSlam : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s("mrpt_icp_slam", PluginKind::Filter,
                 "Baseline: MRPT's ICP metric-map builder (the engine of MRPT's icp-slam app) on the laser scans and "
                 "wheel odometry, publishing its pose per scan");
    s.path("config_file", "",
           "An icp-slam .ini ([ICP] and [MappingApplication] sections, as MRPT's app reads them); empty: MRPT's "
           "classic demo settings with every scan point registered");
    s.param("points_file", "icp_map.txt", "", "The built point map, x y per line (output folder; empty: none)");
    GroundTruthAnchor::declare(s, "the origin");
    s.subscribes_port<msgs::odometry_t>("odometry", "Wheel odometry", false);
    s.subscribes_port<msgs::laser_scan_t>("scan", "Laser scans");
    s.publishes_port<msgs::pose_t>("pose", "The ICP-SLAM pose at each scan's time (covariance: MRPT's)");
    return s;
  }

  explicit MrptIcpSlam(NodeContext& ctx)
      : ctx_(ctx),
        pose_pub_(ctx.publisher<msgs::pose_t>("pose")),
        anchor_(ctx) {
    configure(ctx.params().get_string("config_file"));
    builder_.initialize();
    ctx.subscribe<msgs::odometry_t>("odometry", [this](const msgs::odometry_t& m) { odometry_.push_back(m); });
    ctx.subscribe<msgs::laser_scan_t>("scan", [this](const msgs::laser_scan_t& m) { on_scan(m); });
  }

  void finish() override {
    ctx_.metrics().count("scans", scans_);
    const std::string file = ctx_.params().get_string("points_file");
    if (file.empty()) return;
    std::vector<float> xs, ys;
    builder_.getCurrentMapPoints(xs, ys);
    const Pose2 frame = anchor_.pose().value_or(Pose2{});
    std::ostringstream points;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const Eigen::Vector2d q = frame.transform({xs[i], ys[i]});
      points << q.x() << ' ' << q.y() << '\n';
    }
    io::write_file_atomic(ctx_.output_dir() / file, points.str());
    ctx_.metrics().count("map_points", static_cast<int64_t>(xs.size()));
  }

 private:
  void configure(const std::string& file) {
    builder_.setVerbosityLevel(mrpt::system::LVL_ERROR);
    auto load = [this](const mrpt::config::CConfigFileBase& cfg) {
      builder_.ICP_params.loadFromConfigFile(cfg, "ICP");
      builder_.ICP_options.loadFromConfigFile(cfg, "MappingApplication");
    };
    if (file.empty()) {
      load(mrpt::config::CConfigFileMemory(std::string(kDefaultConfig)));
      return;
    }
    if (!std::filesystem::is_regular_file(file)) throw InputError(SourceLocation(file), "no such icp-slam .ini file");
    load(mrpt::config::CConfigFile(file));
  }

  // The odometry up to the scan's time goes in first, so that the builder
  // registers the scan from the pose it was taken at (scans arrive after
  // their latency, later odometry already queued); fed in arrival order
  // it would register them from where the robot is at delivery.
  void on_scan(const msgs::laser_scan_t& m) {
    while (!odometry_.empty() && odometry_.front().utime <= m.utime) {
      builder_.processObservation(mrpt_io::to_mrpt(odometry_.front()));
      odometry_.pop_front();
    }
    if (anchor_.wanted() && !anchor_.pose() && scans_ == 0)
      ctx_.metrics().fault("no_anchor", "no ground truth before the first scan; frame at the origin");
    builder_.processObservation(mrpt_io::to_mrpt(m));
    ++scans_;
    publish_pose(m.utime);
  }

  void publish_pose(int64_t utime) {
    const auto pdf = builder_.getCurrentPoseEstimation();
    mrpt::poses::CPose3D mean;
    mrpt::math::CMatrixDouble66 cov;
    pdf->getCovarianceAndMean(cov, mean);
    const Pose2 frame = anchor_.pose().value_or(Pose2{});
    const Pose2 p = frame.compose(Pose2{mean.x(), mean.y(), mean.yaw()});
    msgs::pose_t out{};
    out.utime = utime;
    out.x = p.x;
    out.y = p.y;
    out.theta = p.theta;
    // MRPT orders (x, y, z, yaw, pitch, roll); rotated into the anchored frame.
    const int idx[3] = {0, 1, 3};
    Eigen::Matrix3d c;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c(i, j) = cov(idx[i], idx[j]);
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    r.topLeftCorner<2, 2>() = Eigen::Rotation2Dd(frame.theta).toRotationMatrix();
    c = r * c * r.transpose();
    for (int i = 0; i < 9; ++i) out.cov[i] = c(i / 3, i % 3);
    out.pitch = mean.pitch();
    out.roll = mean.roll();
    out.status = msgs::pose_t::STATUS_OK;
    pose_pub_.publish(out);
  }

  NodeContext& ctx_;
  Publisher<msgs::pose_t> pose_pub_;
  mrpt::slam::CMetricMapBuilderICP builder_;
  std::deque<msgs::odometry_t> odometry_;
  GroundTruthAnchor anchor_;
  int64_t scans_ = 0;
};

}  // namespace wallslam::filters

WALLSLAM_PLUGIN(wallslam::filters::MrptIcpSlam)
