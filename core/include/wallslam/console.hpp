#pragma once
// The user's stderr while a long command works: one status line (progress)
// and the messages (warnings, notes) that must not be lost under it.
//
// On a terminal the status line is redrawn in place and every message is
// printed above it (the line is cleared, the message written, the line drawn
// again). Elsewhere (a log file, a job array's output) there is no redrawing:
// each status is a plain line of its own, and the caller decides how often.
// Safe to call from several threads.

#include <iosfwd>
#include <mutex>
#include <string>

namespace wallslam::core {

class Console {
 public:
  Console(std::ostream& out, bool terminal);

  // The process's stderr; a terminal if isatty says so. There is one stderr
  // per process, so there is one of these.
  static Console& standard_error();

  bool terminal() const { return terminal_; }
  // Quiet: warnings and status lines are dropped (errors do not come here).
  void set_quiet(bool quiet) { quiet_ = quiet; }
  bool quiet() const { return quiet_; }

  // A line of its own, above the status line if one is shown.
  void message(const std::string& line);
  // The status: redrawn in place on a terminal, a plain line elsewhere.
  void status(const std::string& line);
  // Ends the status line (a terminal gets its newline); later messages start
  // on a line of their own.
  void end_status();

 private:
  void clear_status_line();

  std::ostream& out_;
  std::mutex mutex_;  // a watchdog's thread writes too
  bool terminal_;
  bool quiet_ = false;
  std::string shown_;  // the status line on screen (terminal only)
};

}  // namespace wallslam::core
