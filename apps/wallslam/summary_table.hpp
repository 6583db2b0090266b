#pragma once
// A batch's summary.csv: its columns in order and a row per run, written,
// read back and merged from the slices of a sharded batch.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wallslam::app {

struct SummaryTable {
  std::vector<std::string> columns;
  std::vector<std::map<std::string, std::string>> rows;

  // Adds a column at the end unless it is there already.
  void add_column(const std::string& name);
  std::string to_csv() const;
};

// Throws core::InputError naming the file and line of a malformed row.
SummaryTable read_summary_csv(const std::filesystem::path& file);

// The slices' rows in the order of the whole batch (their `job` column,
// the run's place in it), their columns united; a run in two slices is an
// error.
SummaryTable merge_summaries(const std::vector<std::filesystem::path>& files);

}  // namespace wallslam::app
