#pragma once
// A streaming reader of CARMEN logs and of the DP-SLAM text format, plain or
// gzip-compressed. The format is told from the first data line ("Odometry"
// or "Laser" first: DP-SLAM; anything else: CARMEN). next() hands over the
// odometry readings and laser scans in file order with their raw times as
// written; carmen_timeline.hpp turns them into a clean, timed event stream.
//
// Skipped: empty lines, lines starting with '#', PARAM records (kept for
// the laser geometry, see laser_params.hpp), record types this reader does
// not use (NEFF, SYNC, TRUEPOS, GPS..., counted per type in stats()), and
// reset odometry records (reset_odometry_rule.hpp).
//
// A DP-SLAM "Laser" line takes the "Odometry" line just before it as its
// odometry pose (that is how DP-SLAM pairs them); such an Odometry line is
// not returned on its own.
//
// A malformed line throws core::InputError "file:line: TYPE: problem". A
// gzip file cut short or corrupt is not an error: the records before the
// damage are returned, then next() returns false and truncated() is true.
// (Corrupt deflate data may first decode into a garbled line; a line that
// does not parse in a stream found damaged further on counts as the damage.)

#include <deque>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "carmen_read_options.hpp"
#include "carmen_records.hpp"
#include "gz_line_reader.hpp"
#include "laser_params.hpp"
#include "reset_odometry_rule.hpp"

namespace wallslam::carmen {

class LineFields;

enum class LogFormat { unknown, carmen, dpslam };
const char* to_string(LogFormat format);

struct ReadStats {
  int lines = 0;                         // lines read
  int odometry = 0;                      // odometry records returned
  int scans = 0;                         // laser records returned
  std::map<std::string, int> scans_by_type;
  int params = 0;                        // PARAM records
  int reset_odometry_dropped = 0;        // reset_odometry_rule.hpp
  std::map<std::string, int> unknown;    // skipped record types -> count
  long no_return_ranges = 0;             // at or beyond max range, now +inf
  long bad_ranges = 0;                   // negative, zero or NaN, now NaN
};

class CarmenLogReader {
 public:
  // Throws core::InputError when the file cannot be opened.
  explicit CarmenLogReader(const std::filesystem::path& path, CarmenReadOptions options = {});

  // The next record in file order; false at the end (or at damage).
  bool next(Record& record);

  LogFormat format() const { return format_; }
  const ReadStats& stats() const { return stats_; }
  bool truncated() const { return lines_.damaged(); }
  const std::string& truncation() const { return lines_.damage(); }  // where and why
  const std::string& file() const { return file_; }

 private:
  void read_line_or_stop(std::string line);
  void read_line(std::string line);
  void read_carmen(const LineFields& fields);
  void read_dpslam(const LineFields& fields);
  void emit(Record record);
  void flush_pending_odometry();

  std::string file_;
  CarmenReadOptions options_;
  GzLineReader lines_;
  LogFormat format_ = LogFormat::unknown;
  LaserParams params_;
  ResetOdometryRule resets_;
  std::optional<Odometry> pending_odometry_;  // DP-SLAM: waits for its Laser line
  std::deque<Record> ready_;
  bool at_end_ = false;
  ReadStats stats_;
};

}  // namespace wallslam::carmen
