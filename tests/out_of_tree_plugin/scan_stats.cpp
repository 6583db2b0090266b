// scan_stats: an example plugin written outside the wallslam tree. It counts
// the scans it sees and writes their mean valid range to a text file.

#include <cmath>
#include <fstream>

#include <wallslam/registry.hpp>

namespace example {

using namespace wallslam::core;

class ScanStats : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s("scan_stats", PluginKind::Sink, "Counts scans and writes their mean range");
    s.param("file", "scan_stats.txt", "", "Output file in the run's output folder");
    s.subscribes_port<msgs::laser_scan_t>("scan", "Laser scans");
    return s;
  }

  explicit ScanStats(NodeContext& ctx) : file_(ctx.output_dir() / ctx.params().get_string("file")) {
    ctx.subscribe<msgs::laser_scan_t>("scan", [this](const msgs::laser_scan_t& scan) {
      ++scans_;
      for (float r : scan.ranges) {
        if (std::isfinite(r) && r > 0) {
          sum_ += r;
          ++beams_;
        }
      }
    });
  }

  void finish() override {
    std::ofstream out(file_);
    out << "scans " << scans_ << "\nmean_range " << (beams_ ? sum_ / beams_ : 0.0) << "\n";
  }

 private:
  std::filesystem::path file_;
  long scans_ = 0, beams_ = 0;
  double sum_ = 0;
};

}  // namespace example

WALLSLAM_PLUGIN(example::ScanStats)
