#pragma once
// One log line split into whitespace-separated fields, with typed access
// whose errors name the line, the record type and the field, e.g.
// "aces.log:17: FLASER: range 12 'abc' is not a number".

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "wallslam/error.hpp"

namespace wallslam::carmen {

// The text without the blanks (spaces, tabs) at either end.
std::string_view trim_blanks(std::string_view s);

// The number a whole field spells (strtod syntax, "inf"/"nan" included), or
// nullopt when any of it is not part of a number.
std::optional<double> parse_number(std::string_view text);

// Place value of the last digit printed: "21.0199" -> 1e-4, "158" -> 1,
// "1.13486e+09" -> 1e4. Infinity for text that is not a finite number.
double printed_resolution(std::string_view text);

class LineFields {
 public:
  LineFields(std::string line, core::SourceLocation where);

  std::size_t size() const { return spans_.size(); }
  std::string_view operator[](std::size_t i) const;
  std::string_view type() const { return (*this)[0]; }
  const core::SourceLocation& where() const { return where_; }

  // Field i as a number; throws "TYPE: <what> '<text>' is not a number".
  double number(std::size_t i, std::string_view what) const;
  // Field i as a count >= 0; throws when it is not a whole number >= 0.
  int count(std::size_t i, std::string_view what) const;
  // Throws "TYPE: <problem>" at this line.
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  std::string line_;
  std::vector<std::pair<std::size_t, std::size_t>> spans_;  // offset, length
  core::SourceLocation where_;
};

}  // namespace wallslam::carmen
