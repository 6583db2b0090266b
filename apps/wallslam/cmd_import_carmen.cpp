// wallslam import-carmen LOG[.gz] -o OUT.rawlog: a CARMEN log (or the
// DP-SLAM text format) as an MRPT rawlog of scans and odometry, with times
// repaired by one rule, optionally its reference trajectory (--gt) and
// seeded odometry noise (--odometry-noise). What was repaired is printed and
// written beside the rawlog (OUT.import.json).

#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "carmen_import.hpp"
#include "carmen_laser_mount.hpp"
#include "commands.hpp"
#include "laser_mount.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/io/json_text.hpp"
#include "wallslam/io/tum.hpp"
#include "wallslam/mrpt/rawlog.hpp"

namespace wallslam::app {

namespace {

namespace carmen = wallslam::carmen;
namespace msgs = core::msgs;

struct ImportOptions {
  std::string log, out, gt, noise = "none";
  uint64_t seed = 1;
  double laser_height = 0.4;
  std::string laser_mount;  // "X,Y,YAW_DEG", or empty: the log's
  std::optional<double> rate;
  std::optional<double> max_range;
};

void write_rawlog(const std::filesystem::path& file, const std::vector<carmen::Event>& events) {
  core::io::write_atomic(file, [&](const std::string& temp) {
    mrpt_io::RawlogWriter w(temp);
    int scans = 0, odometry = 0;
    for (const auto& e : events) {
      if (const auto* odo = std::get_if<msgs::odometry_t>(&e.message)) {
        msgs::odometry_t o = *odo;
        o.seq = odometry++;
        w.write(o);
      } else {
        msgs::laser_scan_t s = std::get<msgs::laser_scan_t>(e.message);
        s.seq = scans++;
        w.write(s);
      }
    }
    w.close();
  });
}

void write_reference(const std::filesystem::path& file, const std::vector<carmen::Event>& events) {
  std::ostringstream out;
  for (const auto& r : carmen::reference_trajectory(events))
    out << core::io::format_tum_line(
               core::io::StampedPose::from_euler(r.utime * 1e-6, r.pose.x, r.pose.y, 0, r.pose.theta, 0, 0));
  core::io::write_file_atomic(file, out.str());
}

nlohmann::ordered_json mount_json(const filters::UnstatedMount& m) {
  nlohmann::ordered_json j;
  j["scans"] = m.scans;
  j["turns_in_place"] = m.turns;
  j["turns_matched"] = m.estimate.pairs;
  j["turns_used"] = m.estimate.used;
  j["offset_m"] = {m.estimate.offset.x(), m.estimate.offset.y()};
  j["sigma_m"] = {m.estimate.sigma.x(), m.estimate.sigma.y()};
  j["rms_residual_m"] = m.estimate.rms_residual;
  j["applied"] = m.applied;
  return j;
}

int run_import(const ImportOptions& o) {
  carmen::ImportSettings settings;
  settings.read.laser_height = o.laser_height;
  carmen::apply_laser_mount(o.laser_mount, settings.read, "--laser-mount");
  settings.read.max_range = o.max_range;
  settings.timing.rate_hz = o.rate;
  settings.noise = carmen::parse_odometry_noise(o.noise);
  settings.seed = o.seed;
  carmen::Timeline timeline = carmen::import_log(o.log, settings);
  const carmen::RepairReport& report = timeline.report;
  // Where the laser sits, if the log does not say and the user did not.
  const filters::UnstatedMount mount =
      o.laser_mount.empty() ? filters::place_unstated_laser(timeline) : filters::UnstatedMount{};

  const std::filesystem::path out(o.out);
  write_rawlog(out, timeline.events);
  if (!o.gt.empty()) write_reference(o.gt, timeline.events);
  nlohmann::ordered_json j;
  j["log"] = o.log;
  j["rawlog"] = o.out;
  j["laser_height_m"] = o.laser_height;
  if (!o.laser_mount.empty()) j["laser_mount"] = o.laser_mount;
  if (mount.scans > 0) j["laser_mount_estimate"] = mount_json(mount);
  j["odometry_noise"] = carmen::to_string(settings.noise);
  j["seed"] = o.seed;
  j["repairs"] = report.to_json();
  std::filesystem::path sidecar = out;
  sidecar.replace_extension(".import.json");
  core::io::write_file_atomic(sidecar, core::io::json_text(j) + "\n");
  std::cerr << report.summary() << "\n";
  if (mount.scans > 0) std::cerr << "import-carmen: " << filters::describe(mount) << "\n";
  std::cerr << "import-carmen: wrote " << out.string() << (o.gt.empty() ? "" : " and " + o.gt) << "; repairs in "
            << sidecar.string() << "\n";
  if (report.truncated) {
    print_error(o.log + ": " + report.truncation + " (the records before it were imported)");
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

CommandFn add_import_carmen_command(CLI::App& app) {
  auto o = std::make_shared<ImportOptions>();
  auto rate = std::make_shared<double>(0), max_range = std::make_shared<double>(0);
  CLI::App* cmd = app.add_subcommand("import-carmen",
                                     "A CARMEN log (ODOM, FLASER, RLASER, RAWLASER1-4, ROBOTLASER1, PARAM) or a "
                                     "DP-SLAM log as an MRPT rawlog, times repaired");
  cmd->add_option("log", o->log, "CARMEN or DP-SLAM log (.log or .log.gz)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->out, "Rawlog to write")->required();
  cmd->add_option("--gt", o->gt, "Also write the scans' reference poses (corrected logs) as a TUM trajectory");
  cmd->add_option("--odometry-noise", o->noise,
                  "none, standard (d=0.05,l=0.02,theta=0.03,theta_per_m=0.01), or any of those keys=values");
  cmd->add_option("--seed", o->seed, "Seed of the odometry noise");
  cmd->add_option("--laser-height", o->laser_height, "Height of the laser above the ground (m; logs never say)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--laser-mount", o->laser_mount,
                  "X,Y,YAW_DEG: the front laser's place on the robot (m forward, m left, degrees), over what the "
                  "log says (where it says nothing, as DP-SLAM logs, it is estimated from the turns in place)");
  cmd->add_option("--rate", *rate, "Scans per second: times from record order at this rate (for broken times)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-range", *max_range, "Max range of every laser (m), over what the log says")
      ->check(CLI::PositiveNumber);
  return [=] {
    if (*rate > 0) o->rate = *rate;
    if (*max_range > 0) o->max_range = *max_range;
    return run_import(*o);
  };
}

}  // namespace wallslam::app
