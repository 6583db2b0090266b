#include "line_fields.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace wallslam::carmen {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

// Built by appending: GCC 12 warns (falsely, -Wrestrict) on "'" + string.
std::string quoted(std::string_view text) {
  std::string q(1, '\'');
  q.append(text);
  q.push_back('\'');
  return q;
}

// The exponent written after 'e'/'E', 0 when there is none.
int printed_exponent(std::string_view text) {
  const auto e = text.find_first_of("eE");
  if (e == std::string_view::npos) return 0;
  int exponent = 0;
  std::string_view digits = text.substr(e + 1);
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  std::from_chars(digits.data(), digits.data() + digits.size(), exponent);
  return exponent;
}

// Digits printed after the decimal point (before any exponent).
int printed_decimals(std::string_view text) {
  const auto mantissa = text.substr(0, text.find_first_of("eE"));
  const auto dot = mantissa.find('.');
  return dot == std::string_view::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
}

}  // namespace

std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::optional<double> parse_number(std::string_view text) {
  // from_chars takes no leading '+', which printf-style writers may emit.
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range) {
    // Denormal garbage such as "5.45506e-312" is still a number (the
    // timeline judges it); only overflow becomes infinity.
    value = std::strtod(std::string(text).c_str(), nullptr);
  } else if (error != std::errc()) {
    return std::nullopt;
  }
  if (end != text.data() + text.size()) return std::nullopt;
  return value;
}

double printed_resolution(std::string_view text) {
  const auto value = parse_number(text);
  if (!value || !std::isfinite(*value)) return std::numeric_limits<double>::infinity();
  return std::pow(10.0, printed_exponent(text) - printed_decimals(text));
}

LineFields::LineFields(std::string line, core::SourceLocation where)
    : line_(std::move(line)), where_(std::move(where)) {
  std::size_t i = 0;
  while (i < line_.size()) {
    while (i < line_.size() && is_space(line_[i])) ++i;
    const std::size_t start = i;
    while (i < line_.size() && !is_space(line_[i])) ++i;
    if (i > start) spans_.emplace_back(start, i - start);
  }
}

std::string_view LineFields::operator[](std::size_t i) const {
  if (i >= spans_.size()) return {};
  return std::string_view(line_).substr(spans_[i].first, spans_[i].second);
}

double LineFields::number(std::size_t i, std::string_view what) const {
  if (i >= size()) fail(std::string(what) + " is missing");
  const auto value = parse_number((*this)[i]);
  if (!value) fail(std::string(what) + " " + quoted((*this)[i]) + " is not a number");
  return *value;
}

int LineFields::count(std::size_t i, std::string_view what) const {
  if (i >= size()) fail(std::string(what) + " is missing");
  const std::string_view text = (*this)[i];
  int value = -1;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < 0)
    fail(std::string(what) + " " + quoted(text) + " is not a count (a whole number >= 0)");
  return value;
}

void LineFields::fail(const std::string& problem) const {
  throw core::InputError(where_, std::string(type()) + ": " + problem);
}

}  // namespace wallslam::carmen
