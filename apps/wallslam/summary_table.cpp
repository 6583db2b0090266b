#include "summary_table.hpp"

#include <algorithm>
#include <fstream>

#include "wallslam/error.hpp"

namespace wallslam::app {

namespace fs = std::filesystem;

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// One CSV line into its fields (quoted fields may hold commas and "").
bool split_csv_line(const std::string& line, std::vector<std::string>& fields) {
  fields.assign(1, "");
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') fields.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else fields.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return !quoted;
}

}  // namespace

void SummaryTable::add_column(const std::string& name) {
  if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
}

std::string SummaryTable::to_csv() const {
  std::string csv;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) csv += ',';
    csv += csv_field(columns[i]);
  }
  csv += "\n";
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const auto it = row.find(columns[i]);
      if (i) csv += ',';
      csv += csv_field(it == row.end() ? "" : it->second);
    }
    csv += "\n";
  }
  return csv;
}

SummaryTable read_summary_csv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw core::InputError(core::SourceLocation(file.string()), "cannot read the batch summary");
  SummaryTable t;
  std::string line;
  std::vector<std::string> fields;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    if (!split_csv_line(line, fields))
      throw core::InputError(core::SourceLocation(file.string(), number), "a quoted field does not end");
    if (t.columns.empty()) {
      t.columns = fields;
      continue;
    }
    if (fields.size() != t.columns.size())
      throw core::InputError(core::SourceLocation(file.string(), number),
                             "expected " + std::to_string(t.columns.size()) + " fields, as in the header; found " +
                                 std::to_string(fields.size()));
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < fields.size(); ++i) row[t.columns[i]] = fields[i];
    t.rows.push_back(std::move(row));
  }
  if (t.columns.empty() || std::find(t.columns.begin(), t.columns.end(), "job") == t.columns.end())
    throw core::InputError(core::SourceLocation(file.string(), 1),
                           "expected a batch summary with a `job` column (written by `wallslam batch`)");
  return t;
}

SummaryTable merge_summaries(const std::vector<fs::path>& files) {
  SummaryTable merged;
  std::map<long long, std::string> owner;  // job -> the file that has it
  for (const fs::path& f : files) {
    SummaryTable t = read_summary_csv(f);
    for (const auto& c : t.columns) merged.add_column(c);
    for (auto& row : t.rows) {
      long long job = -1;
      try {
        job = std::stoll(row["job"]);
      } catch (const std::exception&) {
        throw core::InputError(core::SourceLocation(f.string()), "a row's `job` is not a number: '" + row["job"] + "'");
      }
      if (const auto it = owner.find(job); it != owner.end())
        throw core::InputError(core::SourceLocation(f.string()),
                               "run " + std::to_string(job) + " is in " + it->second + " too: slices overlap");
      owner[job] = f.string();
      merged.rows.push_back(std::move(row));
    }
  }
  std::stable_sort(merged.rows.begin(), merged.rows.end(),
                   [](const auto& a, const auto& b) { return std::stoll(a.at("job")) < std::stoll(b.at("job")); });
  return merged;
}

}  // namespace wallslam::app
