#pragma once
// Output files appear whole or not at all: written to a temporary file in the
// same folder, then renamed over the target.

#include <filesystem>
#include <string>

namespace wallslam::core::io {

void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// A temporary file to write (with any API that takes a path), then commit()
// renames it into place. Without commit() the temporary is removed.
class AtomicOutput {
 public:
  explicit AtomicOutput(std::filesystem::path target);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  const std::filesystem::path& temp_path() const { return temp_; }
  void commit();

 private:
  std::filesystem::path target_, temp_;
  bool committed_ = false;
};

// `write(temporary_path)` with any API that writes a file by name, then the
// file renamed into place; if `write` throws, nothing is left behind.
template <class Writer>
void write_atomic(const std::filesystem::path& target, Writer&& write) {
  AtomicOutput out(target);
  write(out.temp_path().string());
  out.commit();
}

}  // namespace wallslam::core::io
