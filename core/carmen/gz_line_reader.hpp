#pragma once
// Lines of a text file, plain or gzip-compressed (zlib reads both), that
// tells a clean end from a compressed stream that is cut short or corrupt:
// then the lines before the damage are returned and damaged() says where.

#include <filesystem>
#include <memory>
#include <string>

struct gzFile_s;

namespace wallslam::carmen {

class GzLineReader {
 public:
  // Throws core::InputError when the file cannot be opened.
  explicit GzLineReader(const std::filesystem::path& path);
  ~GzLineReader();
  GzLineReader(const GzLineReader&) = delete;
  GzLineReader& operator=(const GzLineReader&) = delete;

  // The next line without its line break; false at the end or at damage
  // (a line cut by the damage is dropped, never returned half).
  bool next(std::string& line);
  int line_number() const { return line_number_; }  // of the last line returned
  bool damaged() const { return !damage_.empty(); }
  // Reads on to the end to see whether the stream is damaged after all:
  // deflate decodes corrupt data into garbled lines before its checks fail.
  // True (and damaged()) when it is; the last line returned is then garbled.
  bool garbled_by_damage();
  const std::string& damage() const { return damage_; }

 private:
  struct Closer {
    void operator()(gzFile_s* file) const;
  };
  bool check_damage();
  std::string problem() const;

  std::string path_;
  std::unique_ptr<gzFile_s, Closer> file_;
  int line_number_ = 0;
  std::string damage_;
};

}  // namespace wallslam::carmen
