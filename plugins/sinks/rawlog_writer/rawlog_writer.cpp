// rawlog_writer: sensor messages into an MRPT rawlog (see README.md).

#include <memory>

#include "wallslam/io/atomic_file.hpp"
#include "wallslam/mrpt/rawlog.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::sinks {

using namespace core;

class RawlogWriterNode : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s("rawlog_writer", PluginKind::Sink,
                 "Writes sensor messages, in arrival order, to an MRPT rawlog (observations-only format)");
    s.param("file", "sensors.rawlog", "", "Rawlog to write (relative to the output folder unless absolute)");
    s.param("scan_label", "LASER", "", "Sensor label of the scans");
    s.param("odometry_label", "ODOMETRY", "", "Sensor label of the odometry");
    s.param("imu_label", "IMU", "", "Sensor label of the IMU readings");
    s.param("sonar_label", "SONAR", "", "Sensor label of the sonar rings");
    s.param("landmarks_label", "LANDMARKS", "", "Sensor label of the landmark observations");
    s.subscribes_port<msgs::laser_scan_t>("scan", "Laser scans", false);
    s.subscribes_port<msgs::odometry_t>("odometry", "Odometry", false);
    s.subscribes_port<msgs::imu_t>("imu", "Inertial readings", false);
    s.subscribes_port<msgs::sonar_ring_t>("sonar", "Sonar rings", false);
    s.subscribes_port<msgs::landmark_observations_t>("landmarks", "Landmark observations", false);
    return s;
  }

  explicit RawlogWriterNode(NodeContext& ctx) : ctx_(ctx) {
    const Params& p = ctx.params();
    std::filesystem::path file = p.get_string("file");
    if (file.is_relative()) file = ctx.output_dir() / file;
    output_ = std::make_unique<io::AtomicOutput>(file);
    writer_ = std::make_unique<mrpt_io::RawlogWriter>(output_->temp_path());
    wire<msgs::laser_scan_t>("scan", p.get_string("scan_label"));
    wire<msgs::odometry_t>("odometry", p.get_string("odometry_label"));
    wire<msgs::imu_t>("imu", p.get_string("imu_label"));
    wire<msgs::sonar_ring_t>("sonar", p.get_string("sonar_label"));
    wire<msgs::landmark_observations_t>("landmarks", p.get_string("landmarks_label"));
  }

  void finish() override {
    writer_->close();
    output_->commit();
    ctx_.metrics().count("observations", static_cast<int64_t>(writer_->written()));
  }

 private:
  template <class Msg>
  void wire(const std::string& port, const std::string& label) {
    ctx_.subscribe<Msg>(port, [this, label](const Msg& m) { writer_->write(m, label); });
  }

  NodeContext& ctx_;
  std::unique_ptr<io::AtomicOutput> output_;
  std::unique_ptr<mrpt_io::RawlogWriter> writer_;
};

}  // namespace wallslam::sinks

WALLSLAM_PLUGIN(wallslam::sinks::RawlogWriterNode)
