// The page of one run folder.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>

#include <nlohmann/json.hpp>

#include "report.hpp"
#include "report_charts.hpp"
#include "report_html.hpp"
#include "wallslam/canvas/figure.hpp"
#include "wallslam/error.hpp"
#include "wallslam/eval/consistency.hpp"
#include "wallslam/eval/trajectory.hpp"
#include "wallslam/io/atomic_file.hpp"

namespace wallslam::app {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

std::string fixed(double v, int digits = 3) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string value_text(const ordered_json& v) {
  if (v.is_number_float()) return fixed(v.get<double>(), 4);
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

ordered_json read_json(const fs::path& file) {
  std::ifstream in(file);
  try {
    return ordered_json::parse(in);
  } catch (const std::exception& e) {
    throw core::InputError(core::SourceLocation(file.string()), std::string("not valid JSON: ") + e.what());
  }
}

std::string verdict(const ordered_json& m) {
  const ordered_json failures = m.value("failures", ordered_json::array());
  const bool interrupted = m.value("interrupted", false);
  std::string html = "<p class=\"verdict " + std::string(failures.empty() && !interrupted ? "ok" : "bad") + "\">";
  if (failures.empty() && !interrupted) html += "The run finished and nothing marks its outputs as untrustworthy.";
  if (interrupted) html += "The run was interrupted; its outputs cover the part before. ";
  for (const auto& f : failures) html += html_escaped(f.get<std::string>()) + "<br>";
  html += "</p>\n";
  std::vector<std::vector<std::string>> rows = {
      {"pipeline", m.value("pipeline", "")},
      {"seed", m.contains("seed") ? m["seed"].dump() : ""},
      {"input covered (s)", fixed(m.value("sim_duration_s", 0.0), 1)},
      {"source steps", m.contains("source_steps") ? m["source_steps"].dump() : ""},
      {"faults", m.contains("faults_total") ? m["faults_total"].dump() : "0"}};
  if (m.contains("real_time_factor")) rows.push_back({"real-time factor", fixed(m["real_time_factor"].get<double>(), 1)});
  if (m.contains("error")) rows.push_back({"error", m["error"].get<std::string>()});
  return html + HtmlPage::table({}, rows);
}

// The pose NEES of an estimate against the truth, as a moving mean of 50
// samples (3, the pose's degrees of freedom, when its covariance is honest).
std::string consistency_chart(const std::string& name, const std::vector<double>& nees) {
  if (nees.size() < 50) return "";
  std::vector<double> k, mean;
  double sum = 0;
  for (std::size_t i = 0; i < nees.size(); ++i) {
    sum += nees[i];
    if (i >= 50) sum -= nees[i - 50];
    if (i >= 49) {
      k.push_back(double(i));
      mean.push_back(sum / 50);
    }
  }
  return HtmlPage::svg_figure(line_chart_svg(k, mean, name + ": pose NEES, mean of 50 samples", "pose sample", "NEES"),
                              name + ": consistency of its covariance (3 when honest)");
}

// Every estimate (*.tum but the truth) against ground_truth.tum: the
// errors, the path over the truth (rigidly aligned), the error over time.
std::string accuracy(const fs::path& dir) {
  const fs::path truth_file = dir / "ground_truth.tum";
  if (!fs::exists(truth_file)) return "";
  std::vector<fs::path> estimates;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".tum" && e.path().filename() != "ground_truth.tum") estimates.push_back(e.path());
  std::sort(estimates.begin(), estimates.end());
  const auto truth = core::io::read_tum(truth_file);
  std::vector<std::vector<std::string>> rows;
  std::string plots;
  for (const auto& file : estimates) {
    auto pairs = eval::associate(core::io::read_tum(file), truth);
    if (pairs.size() < 2) continue;
    eval::apply_alignment(pairs, eval::alignment(pairs, eval::Alignment::SE2));
    const auto ate = eval::absolute_error(pairs);
    const auto rpe = eval::relative_error(pairs);
    const std::string name = file.stem().string();
    const fs::path cov = dir / (name + "_cov.csv");
    const std::vector<double> nees =
        fs::exists(cov) ? eval::pose_nees(eval::read_pose_covariances(cov), truth, 0.05) : std::vector<double>{};
    const double anees = nees.empty() ? NAN : std::accumulate(nees.begin(), nees.end(), 0.0) / double(nees.size());
    rows.push_back({name, std::to_string(ate.poses), fixed(ate.rmse), fixed(ate.mean), fixed(ate.max),
                    fixed(ate.final_position_error), fixed(rpe.trans_per_m, 4), fixed(rpe.rot_deg_per_m, 4),
                    nees.empty() ? "" : fixed(anees, 2)});
    std::vector<Eigen::Vector2d> est, gt;
    std::vector<double> t, error;
    for (const auto& p : pairs) {
      est.push_back(p.est.position());
      gt.push_back(p.gt.position());
      t.push_back(p.t - pairs.front().t);
      error.push_back((p.est.position() - p.gt.position()).norm());
    }
    canvas::Figure f(name + " against the ground truth", "aligned rigidly (SE(2), least squares)");
    f.polyline(gt, canvas::style::truth(), "ground truth");
    f.polyline(est, canvas::style::estimate(), name);
    plots += "<div class=\"plots\">" + HtmlPage::svg_figure(f.svg(), name + ": path against the truth") +
             HtmlPage::svg_figure(line_chart_svg(t, error, name + ": position error", "time (s)", "error (m)"),
                                  name + ": error over time") +
             consistency_chart(name, nees) + "</div>\n";
  }
  if (rows.empty()) return "";
  return HtmlPage::table({"estimate", "poses", "ATE RMSE (m)", "mean (m)", "max (m)", "final (m)", "RPE (m/m)",
                          "RPE (deg/m)", "pose ANEES (3 if honest)"},
                         rows, "accuracy") +
         plots;
}

// The evaluations the sinks wrote (map_eval.json, explore_metrics.json).
std::string evaluations(const fs::path& dir) {
  std::string html;
  for (const char* name : {"map_eval.json", "explore_metrics.json"}) {
    if (!fs::exists(dir / name)) continue;
    std::vector<std::vector<std::string>> rows;
    const ordered_json j = read_json(dir / name);
    for (const auto& [k, v] : j.items())
      if (!v.is_structured()) rows.push_back({k, value_text(v)});
    html += "<h3>" + std::string(name) + "</h3>" + HtmlPage::table({"figure", "value"}, rows);
  }
  return html;
}

std::string pictures(const fs::path& dir) {
  std::vector<fs::path> pngs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") pngs.push_back(e.path());
  std::sort(pngs.begin(), pngs.end());
  std::string html;
  for (const auto& p : pngs) html += HtmlPage::png_figure(p, p.filename().string());
  return html;
}

std::string timing(const ordered_json& m) {
  if (!m.contains("timing") || !m["timing"].contains("stages")) return "<p>Timing was left out of this run's metrics (--no-timing).</p>";
  const auto& stages = m["timing"]["stages"];
  double most = 1e-12;
  for (const auto& [name, s] : stages.items()) most = std::max(most, s.value("total_s", 0.0));
  std::vector<std::vector<std::string>> rows;
  for (const auto& [name, s] : stages.items()) {
    const double total = s.value("total_s", 0.0);
    rows.push_back({html_escaped(name), s.contains("calls") ? s["calls"].dump() : "", fixed(total),
                    fixed(s.value("median_us", 0.0), 1), fixed(s.value("p99_us", 0.0), 1), fixed(s.value("max_us", 0.0), 1),
                    "<span class=\"bar\" style=\"width:" + fixed(200 * total / most, 0) + "px\"></span>"});
  }
  return HtmlPage::table({"node", "calls", "total (s)", "median (us)", "p99 (us)", "max (us)", "share"}, rows, "timing",
                         true, true);
}

std::string faults(const ordered_json& m) {
  std::vector<std::vector<std::string>> rows;
  const ordered_json all = m.value("faults", ordered_json::object());
  for (const auto& [k, v] : all.items()) rows.push_back({k, v.dump()});
  if (rows.empty()) return "<p>No faults.</p>";
  return HtmlPage::table({"fault", "count"}, rows, "faults", true);
}

std::string node_metrics(const ordered_json& m) {
  std::string html;
  const ordered_json nodes = m.value("nodes", ordered_json::object());
  for (const auto& [name, n] : nodes.items()) {
    std::vector<std::vector<std::string>> rows;
    for (const char* group : {"counters", "values", "received"}) {
      const ordered_json metrics = n.value(group, ordered_json::object());
      for (const auto& [k, v] : metrics.items()) rows.push_back({std::string(group) + "." + k, value_text(v)});
    }
    html += "<details><summary>" + html_escaped(name) + " (" + html_escaped(n.value("plugin", "")) + ")</summary>" +
            HtmlPage::table({"metric", "value"}, rows) + "</details>\n";
  }
  return html;
}

}  // namespace

fs::path write_run_report(const fs::path& dir) {
  const fs::path metrics_file = dir / "metrics.json";
  if (!fs::exists(metrics_file))
    throw core::InputError(core::SourceLocation(dir.string()), "not a run folder: it has no metrics.json");
  const ordered_json m = read_json(metrics_file);
  HtmlPage page("wallslam run: " + dir.filename().string(), m.value("run", m.value("pipeline", "")));
  page.section("Verdict", verdict(m), "verdict");
  const std::string acc = accuracy(dir);
  if (!acc.empty()) page.section("Accuracy", acc, "accuracy-section");
  const std::string ev = evaluations(dir);
  if (!ev.empty()) page.section("Evaluations", ev, "evaluations");
  const std::string pics = pictures(dir);
  if (!pics.empty()) page.section("Pictures", pics, "pictures");
  page.section("Time per stage", timing(m), "timing-section");
  page.section("Faults", faults(m), "faults-section");
  page.section("Every node's metrics", node_metrics(m), "nodes");
  const fs::path out = dir / "report.html";
  core::io::write_file_atomic(out, page.html());
  return out;
}

}  // namespace wallslam::app
