#pragma once
// Output files appear whole or not at all: written to a temporary file in the
// same folder, checked (every write, the flush to disk), then renamed over the
// target. A target that exists and is not a regular file (a device, a folder,
// a pipe, a link) is never replaced. Temporary files left by a process that was
// killed are removed the next time the same output is written.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <type_traits>

namespace wallslam::core::io {

void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// Throws std::runtime_error unless `target` is missing or a regular file: the
// check outputs make before they write, for a command to make up front.
void check_replaceable_output(const std::filesystem::path& target);

// A temporary file to write (with any API that takes a path), then commit()
// renames it into place. Without commit() the temporary is removed.
// Throws std::runtime_error naming the target when it cannot be written.
class AtomicOutput {
 public:
  explicit AtomicOutput(std::filesystem::path target);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  // Flushes the temporary to disk and renames it into place.
  void commit();
  // The same for a stream writing the temporary: closes it first, and fails
  // if any write to it failed (a full disk, a file size limit).
  void commit(std::ofstream& stream);

 private:
  std::filesystem::path target_, temp_;
  bool committed_ = false;
};

[[noreturn]] void throw_write_failed(const std::filesystem::path& target);

// `write(temporary_path)` with any API that writes a file by name, then the
// file renamed into place; if `write` throws (or returns false, as OpenCV's
// writers do), nothing is left behind.
template <class Writer>
void write_atomic(const std::filesystem::path& target, Writer&& write) {
  AtomicOutput out(target);
  if constexpr (std::is_same_v<decltype(write(out.temp_path().string())), bool>) {
    if (!write(out.temp_path().string())) throw_write_failed(target);
  } else {
    write(out.temp_path().string());
  }
  out.commit();
}

}  // namespace wallslam::core::io
