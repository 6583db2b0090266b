#include "wallslam/console.hpp"

#include <unistd.h>

#include <iostream>

namespace wallslam::core {

namespace {
// Carriage return, then erase to the end of the line (ANSI; every terminal
// emulator in use understands it).
constexpr const char* kClearLine = "\r\033[K";
}  // namespace

Console::Console(std::ostream& out, bool terminal) : out_(out), terminal_(terminal) {}

Console& Console::standard_error() {
  static Console console(std::cerr, isatty(STDERR_FILENO) == 1);
  return console;
}

void Console::clear_status_line() {
  if (terminal_ && !shown_.empty()) out_ << kClearLine;
}

void Console::message(const std::string& line) {
  if (quiet_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  clear_status_line();
  out_ << line << "\n";
  if (terminal_ && !shown_.empty()) out_ << shown_;
  out_.flush();
}

void Console::status(const std::string& line) {
  if (quiet_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!terminal_) {
    out_ << line << "\n" << std::flush;
    return;
  }
  clear_status_line();
  shown_ = line;
  out_ << line << std::flush;
}

void Console::end_status() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (terminal_ && !shown_.empty()) out_ << "\n" << std::flush;
  shown_.clear();
}

}  // namespace wallslam::core
