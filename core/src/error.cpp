#include "wallslam/error.hpp"

namespace wallslam::core {

std::string SourceLocation::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s.append(":").append(std::to_string(line));
    if (column > 0) s.append(":").append(std::to_string(column));
  }
  if (!where.empty()) s.append(line > 0 ? " " : ": ").append(where);
  return s;
}

InputError::InputError(SourceLocation location, const std::string& problem)
    : std::runtime_error(location.str() + ": " + problem),
      location_(std::move(location)),
      problem_(problem) {}

}  // namespace wallslam::core
