// `wallslam report`: the page of a run and of a batch, opened in a real
// browser (headless Chromium): no console message or script error, the
// script ran (sorting on load), the tables, plots, pictures and links there.

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

#include "test_support.hpp"
#include "wallslam/strings.hpp"

using namespace wallslam::test;

namespace {

struct Browser {
  std::string dom;     // the page after its script ran
  std::string console; // every console line Chromium logged
  int exit_code = -1;
};

// Chromium headless on `page` (a file; `fragment` appended to its address),
// its own profile in `dir` so that runs do not share state.
Browser open_in_chromium(const TempDir& dir, const std::filesystem::path& page, const std::string& fragment = "") {
  const std::string dom = (dir / "dom.html").string(), log = (dir / "chromium.log").string();
  const auto r = run_shell("HOME='" + dir.path().string() + "' timeout 120 chromium --headless --no-sandbox --disable-gpu "
                           "--no-first-run --user-data-dir='" + (dir / "profile").string() +
                           "' --enable-logging=stderr --v=0 --dump-dom 'file://" + page.string() + fragment + "' > '" +
                           dom + "' 2> '" + log + "'");
  Browser b;
  b.exit_code = r.exit_code;
  b.dom = read_file(dom);
  for (const auto& line : wallslam::core::split(read_file(log), '\n'))
    if (line.find(":CONSOLE") != std::string::npos) b.console += line + "\n";
  return b;
}


void expect_script_ran_cleanly(const Browser& b) {
  ASSERT_EQ(b.exit_code, 0);
  EXPECT_EQ(b.console, "") << "console messages";
  EXPECT_NE(b.dom.find("data-ready=\"1\""), std::string::npos) << "the page's script did not finish";
  EXPECT_EQ(b.dom.find("data-errors"), std::string::npos) << b.dom.substr(0, 2000);
}

std::vector<std::string> yard_args() {
  return {"--var", "WORLD=../worlds/test_yard.yaml", "--var", "ROUTE=../worlds/test_yard_route.yaml"};
}

}  // namespace

TEST(Report, ARunsPageRendersInABrowserWithItsTablesPlotsAndPictures) {
  TempDir dir("report_run");
  std::vector<std::string> args = {"run", (share_dir() / "pipelines/slam_sim.yaml").string(), "-o", (dir / "run").string(),
                                   "-q"};
  for (const auto& a : yard_args()) args.push_back(a);
  ASSERT_EQ(run_cli(args).exit_code, 0);
  const auto r = run_cli({"report", (dir / "run").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto page = dir / "run" / "report.html";
  const std::string html = read_file(page);
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org"));  // nothing fetched (SVG namespaces aside)
  EXPECT_EQ(html.find("https://"), std::string::npos);

  const Browser b = open_in_chromium(dir, page);
  expect_script_ran_cleanly(b);
  // Accuracy: a row per estimate against the truth, with its path and its
  // error over time drawn.
  EXPECT_NE(b.dom.find("<table id=\"accuracy\""), std::string::npos);
  EXPECT_TRUE(std::regex_search(b.dom, std::regex("<td>slam</td><td class=\"num\">\\d+</td><td class=\"num\">0\\.\\d+")));
  EXPECT_GE(count_of(b.dom, "class=\"plot\""), 2);  // error over time, per estimate
  EXPECT_NE(b.dom.find("slam against the ground truth"), std::string::npos);
  // The filter's covariance against its error (slam_cov.csv): its ANEES
  // in the table and its NEES over the run.
  EXPECT_NE(b.dom.find("pose ANEES"), std::string::npos);
  EXPECT_NE(b.dom.find("slam: pose NEES, mean of 50 samples"), std::string::npos);
  // Every picture of the run, embedded.
  int pngs = 0;
  for (const auto& f : list_files(dir / "run")) pngs += f.size() > 4 && f.substr(f.size() - 4) == ".png";
  EXPECT_GE(pngs, 3);
  EXPECT_EQ(count_of(b.dom, "src=\"data:image/png;base64,"), pngs);
  EXPECT_NE(b.dom.find("<table id=\"timing\" class=\"sortable\""), std::string::npos);
  EXPECT_NE(b.dom.find("id=\"faults-section\""), std::string::npos);
}

TEST(Report, ABatchsPageSortsItsTableAndLinksEveryRunsPage) {
  TempDir dir("report_batch");
  std::vector<std::string> args = {"batch", (share_dir() / "pipelines/slam_sim.yaml").string(), "--seeds", "1-3", "-o",
                                   (dir / "batch").string(), "--eval-est", "slam.tum", "--align", "se2", "-q"};
  for (const auto& a : yard_args()) args.push_back(a);
  ASSERT_EQ(run_cli(args).exit_code, 0);
  ASSERT_EQ(run_cli({"report", (dir / "batch").string()}).exit_code, 0);

  // Sorted by seed, descending, on load.
  const Browser b = open_in_chromium(dir, dir / "batch" / "report.html", "#sort=-seed");
  expect_script_ran_cleanly(b);
  EXPECT_NE(b.dom.find("data-sorted-by=\"seed:down\""), std::string::npos);
  const std::regex seed_cell("<td class=\"num\">([123])</td><td>ok</td>");
  std::vector<std::string> order;
  for (std::sregex_iterator it(b.dom.begin(), b.dom.end(), seed_cell), end; it != end; ++it) order.push_back((*it)[1]);
  EXPECT_EQ(order, (std::vector<std::string>{"3", "2", "1"}));
  // Every run's link leads to its page, which was written too.
  const std::regex link("<a href=\"([^\"]+/report\\.html)\">");
  int links = 0;
  for (std::sregex_iterator it(b.dom.begin(), b.dom.end(), link), end; it != end; ++it, ++links)
    EXPECT_TRUE(std::filesystem::exists(dir / "batch" / (*it)[1].str())) << (*it)[1];
  EXPECT_EQ(links, 3);
  // Distributions of the main figures.
  EXPECT_NE(b.dom.find("id=\"distributions\""), std::string::npos);
  EXPECT_NE(b.dom.find("ate_rmse_m over 3 runs"), std::string::npos) << b.dom.substr(0, 3000);
  EXPECT_NE(b.dom.find("pose_anees over 3 runs"), std::string::npos);
}

TEST(Report, AFolderThatIsNeitherARunNorABatchIsAOneLineError) {
  TempDir dir("report_bad");
  std::filesystem::create_directories(dir / "empty");
  const auto r = run_cli({"report", (dir / "empty").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not a run folder: it has no metrics.json"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const auto missing = run_cli({"report", (dir / "nope").string()});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("nope: no such folder"), std::string::npos) << missing.err;
}
