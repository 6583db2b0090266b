#include "carmen_timeline.hpp"

#include "wallslam/clock.hpp"

namespace wallslam::carmen {

namespace {

namespace msgs = core::msgs;

// An odometry record right before a scan of the same raw time, which the
// scan's own odometry pose replaces.
bool is_superseded(const std::vector<Record>& records, std::size_t i) {
  if (i + 1 >= records.size()) return false;
  const auto* odometry = std::get_if<Odometry>(&records[i]);
  const auto* scan = std::get_if<LaserScan>(&records[i + 1]);
  return odometry && scan && scan->odometry_pose && odometry->raw_time == scan->raw_time;
}

std::vector<Record> drop_superseded(std::vector<Record> records, int& superseded) {
  std::vector<Record> kept;
  kept.reserve(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (is_superseded(records, i)) ++superseded;
    else kept.push_back(std::move(records[i]));
  }
  return kept;
}

std::vector<RawStamp> stamps_of(const std::vector<Record>& records) {
  std::vector<RawStamp> stamps;
  stamps.reserve(records.size());
  for (const Record& r : records)
    stamps.push_back({raw_time_of(r), raw_time_resolution_of(r), std::holds_alternative<LaserScan>(r)});
  return stamps;
}

// Event times in microseconds, strictly increasing even where spread times
// lie closer than a microsecond.
std::vector<int64_t> utimes_of(const std::vector<double>& seconds) {
  std::vector<int64_t> utimes;
  utimes.reserve(seconds.size());
  for (const double s : seconds) {
    int64_t u = core::kSimulationEpochUtime + core::seconds_to_utime(s);
    if (!utimes.empty() && u <= utimes.back()) u = utimes.back() + 1;
    utimes.push_back(u);
  }
  return utimes;
}

msgs::odometry_t odometry_message(int64_t utime, int32_t seq, double x, double y, double theta, double v, double w) {
  msgs::odometry_t m{};
  m.utime = utime;
  m.seq = seq;
  m.x = x;
  m.y = y;
  m.theta = theta;
  m.v = v;
  m.w = w;
  return m;
}

msgs::laser_scan_t scan_message(const LaserScan& s, int64_t utime, int32_t seq) {
  msgs::laser_scan_t m{};
  m.utime = utime;
  m.receive_utime = utime;
  m.seq = seq;
  m.angle_min = static_cast<float>(s.angle_min);
  m.angle_increment = static_cast<float>(s.angle_increment);
  m.range_min = 0.0f;
  m.range_max = static_cast<float>(s.max_range);
  m.sensor_pose[0] = s.sensor_offset.x;
  m.sensor_pose[1] = s.sensor_offset.y;
  m.sensor_pose[2] = s.sensor_offset.z;
  m.sensor_pose[3] = s.sensor_offset.yaw;
  m.nranges = static_cast<int32_t>(s.ranges.size());
  m.ranges = s.ranges;
  return m;
}

bool same_pose(const PlanarPose& a, const PlanarPose& b) { return a.x == b.x && a.y == b.y && a.theta == b.theta; }

class EventWriter {
 public:
  explicit EventWriter(RepairReport& report) : report_(report) {}

  void add(const Odometry& o, int64_t utime) {
    events_.push_back({utime, odometry_message(utime, odometry_seq_++, o.x, o.y, o.theta, o.tv, o.rv), {}, "ODOM", o.line});
    ++report_.odometry_events;
  }

  void add(const LaserScan& s, int64_t utime) {
    if (s.odometry_pose) {
      const PlanarPose& p = *s.odometry_pose;
      events_.push_back({utime, odometry_message(utime, odometry_seq_++, p.x, p.y, p.theta, s.tv, s.rv), {},
                         s.type + " odometry", s.line});
      ++report_.odometry_events;
    }
    events_.push_back(
        {utime, scan_message(s, utime, scan_seq_++), s.reference_pose, s.type, s.line, s.sensor_offset.stated});
    if (s.reference_pose) {
      ++report_.scans_with_reference;
      if (s.odometry_pose && same_pose(*s.reference_pose, *s.odometry_pose)) ++report_.reference_equals_odometry;
    }
  }

  std::vector<Event> take() { return std::move(events_); }

 private:
  RepairReport& report_;
  std::vector<Event> events_;
  int32_t odometry_seq_ = 0;
  int32_t scan_seq_ = 0;
};

void count_defects(const RepairedTimes& times, RepairReport& report) {
  for (const TimeDefect d : times.defects) {
    switch (d) {
      case TimeDefect::missing: ++report.missing_times; break;
      case TimeDefect::zero: ++report.zero_times; break;
      case TimeDefect::rounded: ++report.rounded_times; break;
      case TimeDefect::duplicated: ++report.duplicated_times; break;
      case TimeDefect::backwards: ++report.backwards_times; break;
      case TimeDefect::outlier: ++report.outlier_times; break;
      case TimeDefect::none: break;
    }
  }
  report.rounded_runs = times.rounded_runs;
  report.spread_times = times.spread;
  report.stepped_times = times.stepped;
  report.usable_scan_times = times.usable_scans;
  report.record_order = times.record_order;
  report.rate_hz = times.rate_hz;
  report.nominal_period = times.nominal_period;
  report.duration = times.seconds.empty() ? 0.0 : times.seconds.back();
}

void copy_read_stats(const ReadStats& stats, RepairReport& report) {
  report.records = stats.odometry + stats.scans;
  report.scans = stats.scans;
  report.scans_by_type = stats.scans_by_type;
  report.odometry = stats.odometry;
  report.params = stats.params;
  report.unknown_records = stats.unknown;
  report.reset_odometry_dropped = stats.reset_odometry_dropped;
  report.no_return_ranges = stats.no_return_ranges;
  report.bad_ranges = stats.bad_ranges;
}

}  // namespace

Timeline build_timeline(std::vector<Record> records, const ReadStats& stats, const TimelineOptions& options) {
  Timeline timeline;
  RepairReport& report = timeline.report;
  copy_read_stats(stats, report);
  const std::vector<Record> kept = drop_superseded(std::move(records), report.superseded_odometry);
  const RepairedTimes times = repair_times(stamps_of(kept), options);
  count_defects(times, report);
  const std::vector<int64_t> utimes = utimes_of(times.seconds);
  EventWriter writer(report);
  for (std::size_t i = 0; i < kept.size(); ++i)
    std::visit([&](const auto& r) { writer.add(r, utimes[i]); }, kept[i]);
  timeline.events = writer.take();
  return timeline;
}

Timeline build_timeline(CarmenLogReader& reader, const TimelineOptions& options) {
  std::vector<Record> records;
  Record record;
  while (reader.next(record)) records.push_back(std::move(record));
  Timeline timeline = build_timeline(std::move(records), reader.stats(), options);
  timeline.report.file = reader.file();
  timeline.report.format = to_string(reader.format());
  timeline.report.truncated = reader.truncated();
  timeline.report.truncation = reader.truncation();
  return timeline;
}

std::vector<ReferencePose> reference_trajectory(const std::vector<Event>& events) {
  std::vector<ReferencePose> trajectory;
  for (const Event& e : events)
    if (e.reference_pose && std::holds_alternative<core::msgs::laser_scan_t>(e.message))
      trajectory.push_back({e.utime, *e.reference_pose});
  return trajectory;
}

}  // namespace wallslam::carmen
