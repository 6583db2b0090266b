#pragma once
// Progress of a long command (a run, a batch): percentage, rate and ETA
// where the length is known, elapsed time otherwise, shown on a Console.
//
// How often: on a terminal the line is redrawn at most every `redraw_s` of
// wall time; elsewhere a plain line is printed each time the work crosses
// another `milestone` of its length (every 10% by default), or, when the
// length is unknown, every `plain_period_s` of wall time.

#include <cstdint>
#include <optional>
#include <string>

#include "wallslam/console.hpp"

namespace wallslam::core {

struct ProgressSample {
  double elapsed_s = 0;            // wall time since the work started
  std::optional<double> fraction;  // of the whole, in [0, 1], when the length is known
  std::optional<double> input_s;   // input covered (log or simulated time), if the work has a clock
  uint64_t count = 0;              // units of work done (source steps, runs)
  std::string unit = "steps";
  std::string extra;               // appended as is, e.g. "2 failed"
};

// "42%, 512.0 s of input, 96x real time, 23000 steps, 5s elapsed, ETA 7s"
std::string describe_progress(const ProgressSample& s);
// "7s", "3m05s", "1h02m"
std::string format_duration(double seconds);

struct ProgressOptions {
  double redraw_s = 0.2;
  double milestone = 0.1;
  double plain_period_s = 10;
};

class ProgressMeter {
 public:
  ProgressMeter(Console& console, std::string prefix, ProgressOptions options = {});

  // Whether update() may show anything at this elapsed time; lets a caller
  // skip gathering a sample. Always true off a terminal (the milestone or
  // the period decides there).
  bool due(double elapsed_s) const;
  void update(const ProgressSample& s);
  // The last state: redrawn and ended on a terminal; elsewhere the line of the
  // final milestone has been printed already, so nothing more.
  void finish(const ProgressSample& s);

 private:
  void show(const ProgressSample& s);

  Console& console_;
  std::string prefix_;
  ProgressOptions options_;
  bool shown_any_ = false;
  double last_shown_s_ = 0;
  int64_t last_milestone_ = 0;
};

}  // namespace wallslam::core
