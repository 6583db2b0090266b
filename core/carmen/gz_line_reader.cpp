#include "gz_line_reader.hpp"

#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "wallslam/error.hpp"

namespace wallslam::carmen {

namespace {

constexpr int kChunk = 1 << 16;

void strip_line_break(std::string& line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
}

}  // namespace

void GzLineReader::Closer::operator()(gzFile_s* file) const { gzclose(file); }

GzLineReader::GzLineReader(const std::filesystem::path& path) : path_(path.string()) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw core::InputError(core::SourceLocation(path.string()), "no such file");
  errno = 0;
  file_.reset(gzopen(path.c_str(), "rb"));
  if (!file_)
    throw core::InputError(core::SourceLocation(path.string()),
                           std::string("cannot open: ") + (errno ? std::strerror(errno) : "out of memory"));
  gzbuffer(file_.get(), kChunk);
}

GzLineReader::~GzLineReader() = default;

bool GzLineReader::next(std::string& line) {
  line.clear();
  if (damaged()) return false;
  char chunk[kChunk];
  while (gzgets(file_.get(), chunk, kChunk) != nullptr) {
    line.append(chunk);
    if (line.back() == '\n') {
      ++line_number_;
      strip_line_break(line);
      return true;
    }
  }
  // End of data, maybe early: a line without a break is only the file's
  // last line when the stream ended cleanly.
  if (check_damage()) {
    line.clear();
    return false;
  }
  if (line.empty()) return false;
  ++line_number_;
  strip_line_break(line);
  return true;
}

std::string GzLineReader::problem() const {
  int error = Z_OK;
  const char* message = gzerror(file_.get(), &error);
  if (error == Z_OK) return "";
  // zlib words it "<path>: <problem>"; the caller names the file already.
  std::string text = message && *message ? message : "zlib error " + std::to_string(error);
  if (text.rfind(path_ + ": ", 0) == 0) text.erase(0, path_.size() + 2);
  return text;
}

bool GzLineReader::check_damage() {
  const std::string text = problem();
  if (text.empty()) return false;
  damage_ = "compressed data ends or breaks at line " + std::to_string(line_number_ + 1) + " (" + text +
            "); read " + std::to_string(line_number_) + " whole lines";
  return true;
}

bool GzLineReader::garbled_by_damage() {
  if (damaged()) return true;
  char chunk[kChunk];
  while (gzread(file_.get(), chunk, kChunk) > 0) {
  }
  const std::string text = problem();
  if (text.empty()) return false;
  damage_ = "compressed data is corrupt (" + text + "); line " + std::to_string(line_number_) +
            " is garbled, kept the " + std::to_string(line_number_ - 1) + " lines before it";
  return true;
}

}  // namespace wallslam::carmen
