#pragma once
// The fuzzers' inputs are bytes; the readers under test take a file. One
// file per process, rewritten for each input.

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <string>

namespace wallslam::fuzz {

// The process's folder, removed when the fuzzer exits normally (a crash
// leaves it, with the input that crashed in it).
class InputFolder {
 public:
  InputFolder() : path_(std::filesystem::temp_directory_path() / ("wallslam_fuzz_" + std::to_string(getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~InputFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::filesystem::path input_file(const uint8_t* data, std::size_t size, const std::string& name) {
  static const InputFolder dir;
  const auto file = dir.path() / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  return file;
}

}  // namespace wallslam::fuzz
