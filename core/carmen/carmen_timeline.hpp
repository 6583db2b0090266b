#pragma once
// The records of a log as the time-ordered events an importer writes.
//
// Order is file order: the logger wrote records as they came, and that is
// the truth. Every scan that carries an odometry pose is preceded by an
// odometry event with that pose at the scan's own time, so a dead reckoning
// has odometry at every scan. An odometry record written right before such
// a scan with the same raw time is the odometry of that same instant: the
// scan's pose supersedes it (in the corrected logs the two differ by the
// SLAM's correction, and two poses at one instant would be a jump in no
// time). Times follow the rule of time_repair.hpp; event times are
// core::kSimulationEpochUtime plus the time since the log's first record,
// strictly increasing. A scan's reference pose gets exactly its scan's time.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "carmen_log.hpp"
#include "repair_report.hpp"
#include "time_repair.hpp"
#include "wallslam/messages.hpp"

namespace wallslam::carmen {

using TimelineOptions = TimeRepairOptions;

struct Event {
  int64_t utime = 0;
  std::variant<core::msgs::odometry_t, core::msgs::laser_scan_t> message;
  std::optional<PlanarPose> reference_pose;  // scans only, when the log gives one
  std::string source;                        // record type: "ODOM", "FLASER", "FLASER odometry", ...
  int line = 0;                              // of the record in the log
  bool mount_stated = true;                  // scans: the log (or the user) placed the laser (SensorOffset::stated)
};

struct Timeline {
  std::vector<Event> events;
  RepairReport report;
};

// Reads the whole log and times it.
Timeline build_timeline(CarmenLogReader& reader, const TimelineOptions& options = {});
// The same for records already read; `stats` feeds the report.
Timeline build_timeline(std::vector<Record> records, const ReadStats& stats, const TimelineOptions& options = {});

struct ReferencePose {
  int64_t utime = 0;
  PlanarPose pose;
};
// The reference poses of the scans, at the scans' times.
std::vector<ReferencePose> reference_trajectory(const std::vector<Event>& events);

}  // namespace wallslam::carmen
