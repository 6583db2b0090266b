#pragma once
// Errors about input a user handed over (files, flags), carrying where in
// that input the problem is, so the CLI can print one line that names it.

#include <stdexcept>
#include <string>

namespace wallslam::core {

// A place in an input: a file plus a line (text inputs) or a free-form
// position such as "record 17, byte 3456" (binary inputs).
struct SourceLocation {
  SourceLocation() = default;
  SourceLocation(std::string file_, int line_ = 0, int column_ = 0, std::string where_ = "")
      : file(std::move(file_)), line(line_), column(column_), where(std::move(where_)) {}

  std::string file;
  int line = 0;      // 1-based; 0 when unknown or not a text input
  int column = 0;    // 1-based; 0 when unknown
  std::string where; // for binary inputs: "record 17 (byte 3456)"

  // "file:line", "file:line:col", "file: record 17 (byte 3456)", or "file".
  std::string str() const;
};

// Bad user input. what() is the full one-line message "place: problem".
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation location, const std::string& problem);
  const SourceLocation& location() const { return location_; }
  const std::string& problem() const { return problem_; }

 private:
  SourceLocation location_;
  std::string problem_;
};

}  // namespace wallslam::core
