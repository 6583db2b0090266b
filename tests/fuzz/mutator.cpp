#include "mutator.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <vector>

namespace wallslam::fuzz {

namespace {

using Rng = std::mt19937_64;

std::size_t pick(Rng& rng, std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); }

// Values that break length fields, counts and indices.
constexpr std::array<uint64_t, 10> kBoundaries = {0,          1,          0x7f,       0xff,       0x7fff,
                                                  0xffff,     0x7fffffff, 0x80000000, 0xffffffff, 0x7fffffffffffffff};

std::string mutate_bytes_once(std::string s, Rng& rng, std::string& what) {
  if (s.empty()) return std::string(1, static_cast<char>(rng()));
  const std::size_t at = pick(rng, s.size());
  switch (pick(rng, 6)) {
    case 0: {
      const int bits = 1 + static_cast<int>(pick(rng, 8));
      for (int i = 0; i < bits; ++i) s[pick(rng, s.size())] ^= static_cast<char>(1u << pick(rng, 8));
      what += "flip " + std::to_string(bits) + " bits; ";
      break;
    }
    case 1: {
      const std::size_t n = std::min<std::size_t>(1 + pick(rng, 8), s.size() - at);
      for (std::size_t i = 0; i < n; ++i) s[at + i] = static_cast<char>(rng());
      what += "set " + std::to_string(n) + " bytes at " + std::to_string(at) + "; ";
      break;
    }
    case 2: {
      const uint64_t v = kBoundaries[pick(rng, kBoundaries.size())];
      const std::size_t width = pick(rng, 2) ? 4 : 8;
      const std::size_t n = std::min(width, s.size() - at);
      std::memcpy(s.data() + at, &v, n);
      what += "field at " + std::to_string(at) + " = " + std::to_string(v) + "; ";
      break;
    }
    case 3: {
      const std::size_t n = std::min<std::size_t>(1 + pick(rng, 64), s.size() - at);
      s.erase(at, n);
      what += "delete " + std::to_string(n) + " at " + std::to_string(at) + "; ";
      break;
    }
    case 4: {
      const std::size_t n = std::min<std::size_t>(1 + pick(rng, 64), s.size() - at);
      s.insert(at, s.substr(at, n));
      what += "repeat " + std::to_string(n) + " at " + std::to_string(at) + "; ";
      break;
    }
    default:
      s.resize(at);
      what += "cut at " + std::to_string(at) + "; ";
  }
  return s;
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < s.size()) {
    const std::size_t nl = s.find('\n', start);
    if (nl == std::string::npos) {
      lines.push_back(s.substr(start));
      break;
    }
    lines.push_back(s.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

const std::vector<std::string>& hostile_values() {
  static const std::vector<std::string> v = {
      "-1", "0", "1e308", "-1e308", "1e-320", "nan", ".nan", ".inf", "-.inf", "\"\"", "99999999999999999999",
      "2147483648", "-2147483649", "[]", "{}", "[1, 2", "{a: 1", "~", "null", "true", "\"\\u0000\"", "!!binary AAAA",
      std::string(5000, 'x'), "${WALLSLAM_SURELY_UNSET}", "${A|${B|${C|1}}}", "$include{no_such_file.yaml}",
      "$include{../../../../../../dev/zero}", "*undefined_anchor", "&a [*a]", "\"\xff\xfe\"", "0x7fffffff", "1e7",
      "100000000", "-0", "'single'", "|\n  block", ">-\n folded", "? complex\n: key"};
  return v;
}

const std::string kAliasBomb =
    "bomb_a: &a [x, x, x, x, x, x, x, x, x, x]\n"
    "bomb_b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
    "bomb_c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\n"
    "bomb_d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]\n"
    "bomb_e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\n"
    "bomb_f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e]\n"
    "bomb_g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f]\n"
    "bomb_h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g]\n";

std::string mutate_text_once(const std::string& s, Rng& rng, std::string& what) {
  std::vector<std::string> lines = split_lines(s);
  if (lines.empty()) lines.push_back("");
  const std::size_t i = pick(rng, lines.size());
  switch (pick(rng, 8)) {
    case 0:
      lines.erase(lines.begin() + static_cast<long>(i));
      what += "delete line " + std::to_string(i + 1) + "; ";
      break;
    case 1:
      lines.insert(lines.begin() + static_cast<long>(i), lines[i]);
      what += "repeat line " + std::to_string(i + 1) + "; ";
      break;
    case 2: {
      const std::size_t j = pick(rng, lines.size());
      std::swap(lines[i], lines[j]);
      what += "swap lines " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + "; ";
      break;
    }
    case 3:
    case 4: {
      // A value: after the last ':' (or the whole line), else a list item.
      std::string& line = lines[i];
      const std::size_t colon = line.find(": ");
      const std::size_t dash = line.find("- ");
      std::size_t at = colon != std::string::npos ? colon + 2 : dash != std::string::npos ? dash + 2 : line.size();
      const std::size_t hash = line.find(" #", at);
      const std::string& v = hostile_values()[pick(rng, hostile_values().size())];
      line = line.substr(0, at) + v + (hash == std::string::npos ? "" : line.substr(hash));
      what += "line " + std::to_string(i + 1) + " value = " + v.substr(0, 40) + "; ";
      break;
    }
    case 5:
      if (pick(rng, 2) && lines[i].rfind("  ", 0) == 0) lines[i].erase(0, 2);
      else lines[i].insert(0, pick(rng, 2) ? "  " : "\t");
      what += "indent line " + std::to_string(i + 1) + "; ";
      break;
    case 6: {
      std::string& line = lines[i];
      const std::size_t at = pick(rng, line.size() + 1);
      static const std::string chars = ":-[]{}&*!|>'\"%@`#,?\\\x01\xff";
      if (!line.empty() && pick(rng, 2)) line.erase(std::min(at, line.size() - 1), 1);
      else line.insert(at, 1, chars[pick(rng, chars.size())]);
      what += "edit a character of line " + std::to_string(i + 1) + "; ";
      break;
    }
    default:
      lines.insert(lines.begin() + static_cast<long>(i), kAliasBomb);
      what += "alias bomb before line " + std::to_string(i + 1) + "; ";
  }
  return join_lines(lines);
}

// One to three rounds of `once`.
template <class Once>
Mutant mutate_rounds(const std::string& input, uint64_t seed, Once once) {
  Rng rng(seed);
  Mutant m{input, ""};
  const int rounds = 1 + static_cast<int>(pick(rng, 3));
  for (int r = 0; r < rounds; ++r) m.bytes = once(m.bytes, rng, m.description);
  return m;
}

}  // namespace

Mutant mutate_bytes(const std::string& input, uint64_t seed) { return mutate_rounds(input, seed, mutate_bytes_once); }

Mutant mutate_text(const std::string& input, uint64_t seed) { return mutate_rounds(input, seed, mutate_text_once); }

}  // namespace wallslam::fuzz
