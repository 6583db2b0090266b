// trajectory_writer: poses, odometry and ground truth to TUM files (see README.md).

#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>
#include <variant>
#include <vector>

#include "wallslam/clock.hpp"
#include "wallslam/geometry/pose2.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/io/tum.hpp"
#include "pose_consistency.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::sinks {

using namespace core;

// One TUM file, streamed to a temporary and renamed into place at the end.
class TumStream {
 public:
  explicit TumStream(const std::filesystem::path& file)
      : output_(std::make_unique<io::AtomicOutput>(file)), out_(output_->temp_path()) {}
  void write(const io::StampedPose& p) {
    out_ << io::format_tum_line(p);
    ++count_;
  }
  int64_t count() const { return count_; }
  void commit() { output_->commit(out_); }

 private:
  std::unique_ptr<io::AtomicOutput> output_;
  std::ofstream out_;
  int64_t count_ = 0;
};

class TrajectoryWriter : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s("trajectory_writer", PluginKind::Sink,
                 "Writes estimated poses, raw odometry and ground truth as TUM trajectory files");
    s.param("pose_file", "trajectory.tum", "", "File for the estimated poses (in the output folder)");
    s.param("odometry_file", "odometry.tum", "", "File for the odometry poses");
    s.param("ground_truth_file", "ground_truth.tum", "", "File for the ground truth");
    s.param("covariance_file", "", "",
            "If set, also the estimated poses with their 3x3 covariance (CSV: t,x,y,theta,cxx,cxy,cxt,cyy,cyt,ctt)");
    s.param("dense", false, "",
            "Also a pose at every odometry message: the latest estimated pose composed with the odometry since "
            "(relation metrics on logs with sparse scans then measure the estimate, not interpolation)");
    s.subscribes_port<msgs::pose_t>("pose", "Estimated poses", false);
    s.subscribes_port<msgs::pose_corrections_t>("corrections",
                                    "Poses re-estimated after a filter went back in time (a repair) or smoothed at "
                                    "the end of its run: they replace "
                                    "the poses of the same times; the files are then written at the end",
                                    false);
    s.subscribes_port<msgs::odometry_t>("odometry", "Wheel odometry", false);
    s.subscribes_port<msgs::ground_truth_t>("ground_truth", "True poses (simulation)", false);
    return s;
  }

  explicit TrajectoryWriter(NodeContext& ctx) : ctx_(ctx) {
    const auto& dir = ctx.output_dir();
    const auto& p = ctx.params();
    if (ctx.subscribes("pose")) {
      pose_ = std::make_unique<TumStream>(dir / p.get_string("pose_file"));
      if (!p.get_string("covariance_file").empty()) {
        cov_output_ = std::make_unique<io::AtomicOutput>(dir / p.get_string("covariance_file"));
        cov_.open(cov_output_->temp_path());
        cov_ << "t,x,y,theta,cxx,cxy,cxt,cyy,cyt,ctt\n";
      }
      dense_ = p.get_bool("dense") && ctx.subscribes("odometry");
      corrected_ = ctx.subscribes("corrections");
      ctx.subscribe<msgs::pose_t>("pose", [this](const msgs::pose_t& m) {
        // The filter's estimate as it was then, before any later smoothing.
        Eigen::Matrix3d cov;
        cov << m.cov[0], m.cov[1], m.cov[2], m.cov[3], m.cov[4], m.cov[5], m.cov[6], m.cov[7], m.cov[8];
        consistency_.add_estimate(m.utime, {m.x, m.y, m.theta}, cov);
        if (corrected_) held_.emplace_back(m);
        else on_pose(m);
      });
      ctx.subscribe<msgs::pose_corrections_t>("corrections", [this](const msgs::pose_corrections_t& c) {
        for (const msgs::pose_t& m : c.poses) corrections_[m.utime] = m;
        ctx_.metrics().count("corrections", static_cast<int64_t>(c.poses.size()));
      });
    }
    if (ctx.subscribes("odometry")) {
      odometry_ = std::make_unique<TumStream>(dir / p.get_string("odometry_file"));
      ctx.subscribe<msgs::odometry_t>("odometry", [this](const msgs::odometry_t& m) {
        if (corrected_) held_.emplace_back(m);
        else on_odometry(m);
      });
    }
    if (ctx.subscribes("ground_truth")) {
      truth_ = std::make_unique<TumStream>(dir / p.get_string("ground_truth_file"));
      ctx.subscribe<msgs::ground_truth_t>("ground_truth", [this](const msgs::ground_truth_t& m) {
        truth_->write(io::StampedPose::from_euler(utime_to_seconds(m.utime), m.x, m.y, m.z, m.yaw,
                                                  m.pitch, m.roll));
        consistency_.add_truth(m.utime, {m.x, m.y, m.yaw});
      });
    }
  }

  void finish() override {
    // The poses and odometry held for corrections go out now, in the order
    // they came, each pose as last corrected.
    for (const auto& h : held_) {
      if (const auto* pose = std::get_if<msgs::pose_t>(&h)) {
        auto fix = corrections_.find(pose->utime);
        on_pose(fix == corrections_.end() ? *pose : fix->second);
      } else {
        on_odometry(std::get<msgs::odometry_t>(h));
      }
    }
    held_.clear();
    if (dense_) flush_dense_before(std::numeric_limits<int64_t>::max());
    for (auto* stream : {pose_.get(), odometry_.get(), truth_.get()}) {
      if (!stream) continue;
      stream->commit();
    }
    if (cov_output_) {
      cov_output_->commit(cov_);
    }
    if (pose_) ctx_.metrics().count("poses", pose_->count());
    if (odometry_) ctx_.metrics().count("odometry_poses", odometry_->count());
    if (truth_) ctx_.metrics().count("ground_truth_poses", truth_->count());
    report_consistency();
  }

 private:
  void report_consistency() {
    const ConsistencyReport r = consistency_.report();
    auto& m = ctx_.metrics();
    if (r.frames_differ) m.count("nees_frames_differ", 1);
    if (r.poses == 0) return;
    m.count("nees_poses", r.poses);
    m.set("pose_nees_mean", r.nees);
    m.set("pose_nees_position_mean", r.position_nees);
    m.set("pose_nees_heading_mean", r.heading_nees);
    m.set("pose_nees_within_95", r.within_95);
  }

  void on_pose(const msgs::pose_t& m) {
    if (dense_) flush_dense_before(m.utime);
    pose_->write(io::StampedPose::from_euler(utime_to_seconds(m.utime), m.x, m.y, 0.0, m.theta, m.pitch, m.roll));
    if (cov_output_) write_covariance(m);
    if (dense_) anchor_ = Anchor{{m.x, m.y, m.theta}, odometry_at_or_before(m.utime)};
  }

  void on_odometry(const msgs::odometry_t& m) {
    odometry_->write(io::StampedPose::from_euler(utime_to_seconds(m.utime), m.x, m.y, 0.0, m.theta, 0.0, 0.0));
    if (dense_) waiting_.push_back(m);
  }

  void write_covariance(const msgs::pose_t& m) {
    char line[400];
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.9f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", utime_to_seconds(m.utime),
                  m.x, m.y, m.theta, m.cov[0], m.cov[1], m.cov[2], m.cov[4], m.cov[5], m.cov[8]);
    cov_ << line;
  }

  // Dense poses: the odometry messages since the last estimated pose wait
  // until the next one (or the end), then go out composed onto the last,
  // so the file stays in time order; one at an estimate's own time is the
  // estimate.
  struct Anchor {
    geometry::Pose2 estimate;
    std::optional<geometry::Pose2> odometry;  // the odometry pose at the estimate's time
  };

  void flush_dense_before(int64_t utime) {
    std::size_t k = 0;
    for (; k < waiting_.size() && waiting_[k].utime < utime; ++k) {
      const msgs::odometry_t& o = waiting_[k];
      const geometry::Pose2 odo{o.x, o.y, o.theta};
      if (anchor_ && anchor_->odometry) {
        const geometry::Pose2 p = anchor_->estimate.compose(odo.relative_to(*anchor_->odometry));
        pose_->write(io::StampedPose::from_euler(utime_to_seconds(o.utime), p.x, p.y, 0.0, p.theta, 0.0, 0.0));
      }
      last_odometry_ = {o.utime, odo};
    }
    waiting_.erase(waiting_.begin(), waiting_.begin() + static_cast<std::ptrdiff_t>(k));
    while (!waiting_.empty() && waiting_.front().utime == utime) {
      last_odometry_ = {utime, {waiting_.front().x, waiting_.front().y, waiting_.front().theta}};
      waiting_.erase(waiting_.begin());
    }
  }

  std::optional<geometry::Pose2> odometry_at_or_before(int64_t utime) const {
    if (last_odometry_ && last_odometry_->first <= utime) return last_odometry_->second;
    return std::nullopt;
  }

  NodeContext& ctx_;
  PoseConsistency consistency_;
  bool dense_ = false, corrected_ = false;
  std::vector<std::variant<msgs::pose_t, msgs::odometry_t>> held_;
  std::unordered_map<int64_t, msgs::pose_t> corrections_;  // by time: the last correction of each
  std::vector<msgs::odometry_t> waiting_;
  std::optional<Anchor> anchor_;
  std::optional<std::pair<int64_t, geometry::Pose2>> last_odometry_;
  std::unique_ptr<TumStream> pose_, odometry_, truth_;
  std::unique_ptr<io::AtomicOutput> cov_output_;
  std::ofstream cov_;
};

}  // namespace wallslam::sinks

WALLSLAM_PLUGIN(wallslam::sinks::TrajectoryWriter)
