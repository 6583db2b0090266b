#include "carmen_log.hpp"

#include <cmath>

#include "carmen_parse.hpp"
#include "line_fields.hpp"

namespace wallslam::carmen {

namespace {

bool is_skipped_line(std::string_view line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string_view::npos || line[first] == '#';
}

LogFormat detect_format(std::string_view first_type) {
  return first_type == "Odometry" || first_type == "Laser" ? LogFormat::dpslam : LogFormat::carmen;
}

}  // namespace

const char* to_string(LogFormat format) {
  switch (format) {
    case LogFormat::carmen: return "CARMEN";
    case LogFormat::dpslam: return "DP-SLAM";
    case LogFormat::unknown: break;
  }
  return "unknown";
}

CarmenLogReader::CarmenLogReader(const std::filesystem::path& path, CarmenReadOptions options)
    : file_(path.string()), options_(std::move(options)), lines_(path) {}

bool CarmenLogReader::next(Record& record) {
  std::string line;
  while (ready_.empty() && !at_end_) {
    if (lines_.next(line)) {
      ++stats_.lines;
      read_line_or_stop(std::move(line));
    } else {
      at_end_ = true;
      flush_pending_odometry();
    }
  }
  if (ready_.empty()) return false;
  record = std::move(ready_.front());
  ready_.pop_front();
  return true;
}

void CarmenLogReader::read_line_or_stop(std::string line) {
  try {
    read_line(std::move(line));
  } catch (const core::InputError&) {
    // A line garbled by corrupt compressed data ends the reading like a
    // cut does; a malformed line in a sound file is the user's to fix.
    if (!lines_.garbled_by_damage()) throw;
    at_end_ = true;
    flush_pending_odometry();
  }
}

void CarmenLogReader::read_line(std::string line) {
  if (is_skipped_line(line)) return;
  const LineFields fields(std::move(line), core::SourceLocation(file_, lines_.line_number()));
  if (format_ == LogFormat::unknown) format_ = detect_format(fields.type());
  if (format_ == LogFormat::dpslam) read_dpslam(fields);
  else read_carmen(fields);
}

void CarmenLogReader::read_carmen(const LineFields& f) {
  const std::string_view type = f.type();
  if (type == "PARAM") {
    parse_param(f, params_);
    ++stats_.params;
  } else if (is_carmen_odometry(type)) {
    Odometry o = parse_odom(f);
    if (resets_.is_reset(o)) ++stats_.reset_odometry_dropped;
    else emit(std::move(o));
  } else if (type == "FLASER" || type == "RLASER") {
    emit(parse_flaser(f, params_, options_));
  } else if (type.substr(0, 8) == "RAWLASER" && is_carmen_laser(type)) {
    emit(parse_rawlaser(f, params_, options_));
  } else if (is_carmen_laser(type)) {
    emit(parse_robotlaser(f, options_));
  } else {
    ++stats_.unknown[std::string(type)];
  }
}

void CarmenLogReader::read_dpslam(const LineFields& f) {
  const std::string_view type = f.type();
  if (type == "Odometry") {
    flush_pending_odometry();
    pending_odometry_ = parse_dpslam_odometry(f);
  } else if (type == "Laser") {
    LaserScan s = parse_dpslam_laser(f, params_, options_);
    if (pending_odometry_) s.odometry_pose = PlanarPose{pending_odometry_->x, pending_odometry_->y, pending_odometry_->theta};
    pending_odometry_.reset();
    emit(std::move(s));
  } else {
    ++stats_.unknown[std::string(type)];
  }
}

void CarmenLogReader::flush_pending_odometry() {
  if (!pending_odometry_) return;
  Odometry o = *pending_odometry_;
  pending_odometry_.reset();
  emit(std::move(o));
}

void CarmenLogReader::emit(Record record) {
  if (auto* scan = std::get_if<LaserScan>(&record)) {
    if (format_ == LogFormat::carmen) resets_.saw_scan(*scan);
    ++stats_.scans;
    ++stats_.scans_by_type[scan->type];
    for (const float r : scan->ranges) {
      if (std::isnan(r)) ++stats_.bad_ranges;
      else if (std::isinf(r)) ++stats_.no_return_ranges;
    }
  } else {
    ++stats_.odometry;
  }
  ready_.push_back(std::move(record));
}

}  // namespace wallslam::carmen
