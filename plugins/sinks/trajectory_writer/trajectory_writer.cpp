// trajectory_writer: poses, odometry and ground truth to TUM files (see README.md).

#include <cstdio>
#include <fstream>
#include <memory>

#include "wallslam/clock.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/io/tum.hpp"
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
  void commit() {
    out_.close();
    output_->commit();
  }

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
    s.subscribes_port<msgs::pose_t>("pose", "Estimated poses", false);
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
      ctx.subscribe<msgs::pose_t>("pose", [this](const msgs::pose_t& m) {
        pose_->write(io::StampedPose::from_euler(utime_to_seconds(m.utime), m.x, m.y, 0.0, m.theta,
                                                 m.pitch, m.roll));
        if (cov_output_) write_covariance(m);
      });
    }
    if (ctx.subscribes("odometry")) {
      odometry_ = std::make_unique<TumStream>(dir / p.get_string("odometry_file"));
      ctx.subscribe<msgs::odometry_t>("odometry", [this](const msgs::odometry_t& m) {
        odometry_->write(io::StampedPose::from_euler(utime_to_seconds(m.utime), m.x, m.y, 0.0,
                                                     m.theta, 0.0, 0.0));
      });
    }
    if (ctx.subscribes("ground_truth")) {
      truth_ = std::make_unique<TumStream>(dir / p.get_string("ground_truth_file"));
      ctx.subscribe<msgs::ground_truth_t>("ground_truth", [this](const msgs::ground_truth_t& m) {
        truth_->write(io::StampedPose::from_euler(utime_to_seconds(m.utime), m.x, m.y, m.z, m.yaw,
                                                  m.pitch, m.roll));
      });
    }
  }

  void finish() override {
    for (auto* stream : {pose_.get(), odometry_.get(), truth_.get()}) {
      if (!stream) continue;
      stream->commit();
    }
    if (cov_output_) {
      cov_.close();
      cov_output_->commit();
    }
    if (pose_) ctx_.metrics().count("poses", pose_->count());
    if (odometry_) ctx_.metrics().count("odometry_poses", odometry_->count());
    if (truth_) ctx_.metrics().count("ground_truth_poses", truth_->count());
  }

 private:
  void write_covariance(const msgs::pose_t& m) {
    char line[400];
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.9f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", utime_to_seconds(m.utime),
                  m.x, m.y, m.theta, m.cov[0], m.cov[1], m.cov[2], m.cov[4], m.cov[5], m.cov[8]);
    cov_ << line;
  }

  NodeContext& ctx_;
  std::unique_ptr<TumStream> pose_, odometry_, truth_;
  std::unique_ptr<io::AtomicOutput> cov_output_;
  std::ofstream cov_;
};

}  // namespace wallslam::sinks

WALLSLAM_PLUGIN(wallslam::sinks::TrajectoryWriter)
