// rawlog_player: plays an MRPT rawlog onto the bus (see README.md).

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "wallslam/clock.hpp"
#include "wallslam/mrpt/rawlog.hpp"
#include "wallslam/registry.hpp"
#include "stamp_regulariser.hpp"

namespace wallslam::sources {

using namespace core;

class RawlogPlayer : public SourceNode {
 public:
  static PluginSpec spec() {
    PluginSpec s("rawlog_player", PluginKind::Source,
                 "Plays an MRPT rawlog (either format) as scan, odometry, IMU, sonar and landmark messages");
    s.path("file", "", "MRPT rawlog to play (.rawlog, gzip or not)");
    s.param("scan_label", "", "", "Only 2-D scans with this sensor label (empty: any)");
    s.param("odometry_label", "", "", "Only odometry with this label (empty: any)");
    s.param("imu_label", "", "", "Only IMU readings with this label (empty: any)");
    s.param("sonar_label", "", "", "Only sonar readings with this label (empty: any)");
    s.param("retime_period", 0.0, "s",
            "If > 0, ignore the file's clock: record k is stamped k * period after the first "
            "(for rawlogs with broken or compressed timestamps)")
        .range(0, 3600);
    s.param("max_records", 0, "", "Stop after this many rawlog records (0: all)").range(0, 1e15);
    StampRegulariser::declare(s);
    s.publishes_port<msgs::laser_scan_t>("scan", "2-D laser scans");
    s.publishes_port<msgs::odometry_t>("odometry", "Wheel odometry (integrated from actions in the actions/sensory-frames format)");
    s.publishes_port<msgs::imu_t>("imu", "Inertial readings");
    s.publishes_port<msgs::sonar_ring_t>("sonar", "Sonar rings");
    s.publishes_port<msgs::landmark_observations_t>("landmarks", "Range-bearing landmark observations");
    return s;
  }

  explicit RawlogPlayer(NodeContext& ctx)
      : ctx_(ctx),
        reader_(require_file(ctx.params().get_string("file"))),
        scan_(ctx.publisher<msgs::laser_scan_t>("scan")),
        odometry_(ctx.publisher<msgs::odometry_t>("odometry")),
        imu_(ctx.publisher<msgs::imu_t>("imu")),
        sonar_(ctx.publisher<msgs::sonar_ring_t>("sonar")),
        landmarks_(ctx.publisher<msgs::landmark_observations_t>("landmarks")),
        retime_(ctx.params().get_double("retime_period")),
        max_records_(static_cast<std::size_t>(ctx.params().get_int("max_records"))),
        stamps_(StampRegulariser::options_from(ctx.params())) {
    advance();
  }

  std::optional<int64_t> next_utime() override {
    if (!has_next_) return std::nullopt;
    return next_.utime;
  }

  void step() override {
    publish(next_);
    advance();
  }

  std::optional<double> fraction_done() const override {
    double f = reader_.fraction_read();
    if (max_records_) f = std::max(f, static_cast<double>(reader_.records_read()) / static_cast<double>(max_records_));
    return std::min(1.0, f);
  }

  void finish() override {
    ctx_.metrics().count("records", static_cast<int64_t>(reader_.records_read()));
    ctx_.metrics().count("unsupported_objects", static_cast<int64_t>(reader_.unsupported()));
    stamps_.report(ctx_.metrics());
  }

 private:
  static const std::string& require_file(const std::string& file) {
    if (file.empty()) throw InputError(SourceLocation("rawlog_player"), "parameter 'file' is required");
    return file;
  }

  bool wanted(const mrpt_io::RawlogObservation& o) const {
    auto match = [&](const char* param) {
      const std::string& want = ctx_.params().get_string(param);
      return want.empty() || want == o.label;
    };
    return std::visit(
        [&](const auto& m) -> bool {
          using T = std::decay_t<decltype(m)>;
          if constexpr (std::is_same_v<T, msgs::laser_scan_t>) return match("scan_label");
          else if constexpr (std::is_same_v<T, msgs::odometry_t>) return match("odometry_label");
          else if constexpr (std::is_same_v<T, msgs::imu_t>) return match("imu_label");
          else if constexpr (std::is_same_v<T, msgs::sonar_ring_t>) return match("sonar_label");
          else return true;
        },
        o.data);
  }

  void advance() {
    has_next_ = false;
    while (reader_.next(next_)) {
      if (max_records_ && next_.record >= max_records_) return;
      if (!wanted(next_)) continue;
      if (retime_ > 0) {
        next_.utime = kSimulationEpochUtime + seconds_to_utime(retime_ * static_cast<double>(next_.frame));
        std::visit([&](auto& m) { m.utime = next_.utime; }, next_.data);
      }
      restamp(next_);
      has_next_ = true;
      return;
    }
  }

  // Each sensor's stream has its own clock: time going backwards within one
  // is a fault, and stamps that jitter out of order are re-derived from its
  // rate. Across streams order means nothing: a scan is stamped when its
  // sweep began and written after it ended, behind the IMU readings of the
  // sweep.
  void restamp(mrpt_io::RawlogObservation& o) {
    static const char* const kPorts[] = {"scan", "odometry", "imu", "sonar", "landmarks"};
    const std::size_t kind = std::min(o.data.index(), std::size(kPorts) - 1);
    const std::string stream = o.label.empty() ? kPorts[kind] : std::string(kPorts[kind]) + " '" + o.label + "'";
    o.utime = stamps_.regularise(stream, o.utime, ctx_.metrics());
    std::visit([&](auto& m) { m.utime = o.utime; }, o.data);
  }

  void publish(mrpt_io::RawlogObservation& o) {
    std::visit(
        [&](auto& m) {
          using T = std::decay_t<decltype(m)>;
          if constexpr (std::is_same_v<T, msgs::laser_scan_t>) {
            m.seq = scans_++;
            scan_.publish(m);
          } else if constexpr (std::is_same_v<T, msgs::odometry_t>) {
            m.seq = odometry_count_++;
            odometry_.publish(m);
          } else if constexpr (std::is_same_v<T, msgs::imu_t>) {
            imu_.publish(m);
          } else if constexpr (std::is_same_v<T, msgs::sonar_ring_t>) {
            sonar_.publish(m);
          } else {
            landmarks_.publish(m);
          }
        },
        o.data);
    ctx_.metrics().count("published");
  }

  NodeContext& ctx_;
  mrpt_io::RawlogReader reader_;
  Publisher<msgs::laser_scan_t> scan_;
  Publisher<msgs::odometry_t> odometry_;
  Publisher<msgs::imu_t> imu_;
  Publisher<msgs::sonar_ring_t> sonar_;
  Publisher<msgs::landmark_observations_t> landmarks_;
  double retime_;
  std::size_t max_records_;
  mrpt_io::RawlogObservation next_;
  bool has_next_ = false;
  StampRegulariser stamps_;
  int32_t scans_ = 0, odometry_count_ = 0;
};

}  // namespace wallslam::sources

WALLSLAM_PLUGIN(wallslam::sources::RawlogPlayer)
