// The page of a batch folder: its summary table and the distributions of
// the main figures, each run linked to its own page.
#include <cmath>
#include <cstdlib>

#include "report.hpp"
#include "report_charts.hpp"
#include "report_html.hpp"
#include "summary_table.hpp"
#include "wallslam/error.hpp"
#include "wallslam/io/atomic_file.hpp"

namespace wallslam::app {

namespace fs = std::filesystem;

namespace {

// The figures whose spread over the runs a reader wants first: the
// trajectory error, the consistency of its covariance, the map's coverage and corner error as written, the
// explored share, the faults and the time.
bool is_main_figure(const std::string& column) {
  const auto ends_with = [&](const std::string& tail) {
    return column.size() >= tail.size() && column.compare(column.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (column.rfind("nodes.", 0) == 0) return false;
  return ends_with("ate_rmse_m") || ends_with("pose_anees") || column == "map_coverage_frac" || column == "map_corner_error_m" ||
         column == "coverage_frac" || column == "faults_total" || column == "wall_s";
}

std::vector<double> numbers_of(const SummaryTable& t, const std::string& column) {
  std::vector<double> v;
  for (const auto& row : t.rows) {
    auto it = row.find(column);
    if (it == row.end() || it->second.empty()) continue;
    char* end = nullptr;
    const double x = std::strtod(it->second.c_str(), &end);
    if (end && *end == '\0' && std::isfinite(x)) v.push_back(x);
  }
  return v;
}

}  // namespace

fs::path write_batch_report(const fs::path& dir) {
  const fs::path csv = dir / "summary.csv";
  if (!fs::exists(csv)) throw core::InputError(core::SourceLocation(dir.string()), "not a batch folder: it has no summary.csv");
  const SummaryTable t = read_summary_csv(csv);
  std::size_t ok = 0, linked = 0;
  std::vector<std::vector<std::string>> rows;
  for (const auto& row : t.rows) {
    std::vector<std::string> cells;
    const auto get = [&](const std::string& c) {
      auto it = row.find(c);
      return it == row.end() ? std::string() : it->second;
    };
    if (get("status") == "ok") ++ok;
    for (const auto& c : t.columns) {
      std::string cell = html_escaped(get(c));
      const fs::path run_dir = dir / get("run");
      if (c == "run" && !get("run").empty() && fs::exists(run_dir / "metrics.json")) {
        write_run_report(run_dir);
        cell = "<a href=\"" + html_escaped(get("run")) + "/report.html\">" + cell + "</a>";
        ++linked;
      }
      cells.push_back(cell);
    }
    rows.push_back(std::move(cells));
  }
  HtmlPage page("wallslam batch: " + dir.filename().string(),
                std::to_string(t.rows.size()) + " runs, " + std::to_string(ok) + " ok, " + std::to_string(linked) +
                    " with a page of their own");
  std::string plots;
  for (const auto& c : t.columns)
    if (is_main_figure(c)) {
      const auto v = numbers_of(t, c);
      if (v.size() >= 2) plots += HtmlPage::svg_figure(histogram_svg(v, c, c), c + " over " + std::to_string(v.size()) + " runs");
    }
  page.section("Runs (click a column to sort)", HtmlPage::table(t.columns, rows, "summary", true, true), "runs");
  if (!plots.empty()) page.section("Distributions", "<div class=\"plots\">" + plots + "</div>", "distributions");
  const fs::path out = dir / "report.html";
  core::io::write_file_atomic(out, page.html());
  return out;
}

}  // namespace wallslam::app
