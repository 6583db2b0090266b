#pragma once
// Helpers for tests: paths into the source and build trees, temporary
// folders, running the CLI, reading files.

#include <filesystem>
#include <string>
#include <vector>

namespace wallslam::test {

std::filesystem::path source_dir();
std::filesystem::path share_dir();
// The read-only real datasets next to the project; empty if absent.
std::filesystem::path datasets_dir();
std::filesystem::path mrpt_datasets_dir();
std::filesystem::path sena_rawlog();  // empty if mrpt-common is not installed
std::filesystem::path cli();

// A fresh folder under the build tree, removed at destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& name);
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& p) const { return path_ / p; }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
// Runs the wallslam CLI with `args` (each quoted for the shell).
CommandResult run_cli(const std::vector<std::string>& args, const std::string& env = "");
CommandResult run_shell(const std::string& command);
// Appends `--set S` for each of `sets` (pipeline overrides) to `args`.
void add_sets(std::vector<std::string>& args, const std::vector<std::string>& sets);

std::string read_file(const std::filesystem::path& file);
void write_file(const std::filesystem::path& file, const std::string& content);
// How many times `part` occurs in `text` (overlapping occurrences too).
int count_of(const std::string& text, const std::string& part);
// Every regular file below `dir`, relative paths, sorted.
std::vector<std::string> list_files(const std::filesystem::path& dir);

}  // namespace wallslam::test
