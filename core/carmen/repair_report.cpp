#include "repair_report.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

namespace wallslam::carmen {

namespace {

std::string number(double value, const char* format = "%.3g") {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string listing(const std::map<std::string, int>& counts) {
  std::string s;
  for (const auto& [name, n] : counts) s += (s.empty() ? "" : ", ") + name + " x" + std::to_string(n);
  return s;
}

// "3 zero, 2 duplicated" for the counts that are not zero; "" when all are.
std::string nonzero(const std::vector<std::pair<long, const char*>>& counts) {
  std::string s;
  for (const auto& [n, what] : counts)
    if (n != 0) s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + what;
  return s;
}

}  // namespace

std::string RepairReport::mode() const {
  return record_order ? "record order at " + number(rate_hz, "%g") + " Hz" : "log times";
}

nlohmann::json RepairReport::to_json() const {
  return {
      {"file", file},
      {"format", format},
      {"counts",
       {{"records", records},
        {"scans", scans},
        {"scans_by_type", scans_by_type},
        {"odometry", odometry},
        {"odometry_events", odometry_events},
        {"params", params},
        {"unknown_records", unknown_records}}},
      {"times",
       {{"mode", mode()},
        {"record_order", record_order},
        {"rate_hz", rate_hz},
        {"nominal_period", nominal_period},
        {"duration", duration},
        {"usable_scan_times", usable_scan_times},
        {"missing", missing_times},
        {"zero", zero_times},
        {"rounded", rounded_times},
        {"rounded_runs", rounded_runs},
        {"duplicated", duplicated_times},
        {"backwards", backwards_times},
        {"outliers", outlier_times},
        {"spread", spread_times},
        {"stepped", stepped_times}}},
      {"odometry_repairs",
       {{"reset_odometry_dropped", reset_odometry_dropped}, {"superseded_odometry", superseded_odometry}}},
      {"ranges", {{"no_return", no_return_ranges}, {"bad", bad_ranges}, {"saturation_limit_m", saturation_limit}, {"saturated", saturated_ranges}}},
      {"reference",
       {{"scans_with_reference", scans_with_reference}, {"equal_to_odometry", reference_equals_odometry}}},
      {"truncated", truncated},
      {"truncation", truncation},
  };
}

std::string RepairReport::summary() const {
  std::string s = file + " (" + format + "): " + std::to_string(records) + " records, " + std::to_string(scans) +
                  " scans (" + listing(scans_by_type) + ") and " + std::to_string(odometry) +
                  " odometry readings, " + number(duration, "%.1f") + " s; times: " + mode() +
                  ", nominal period " + number(nominal_period, "%.3f") + " s";
  const std::string defects = nonzero({{missing_times, "missing"}, {zero_times, "zero or garbage"},
                                       {rounded_times, "rounded"}, {duplicated_times, "duplicated"},
                                       {backwards_times, "backwards"}, {outlier_times, "outlier"}});
  s += defects.empty() ? "; no time defects" : "; repaired times: " + defects;
  if (rounded_runs > 0) s += " (" + std::to_string(rounded_runs) + " runs of one rounded value)";
  if (!record_order && (spread_times || stepped_times))
    s += "; " + nonzero({{spread_times, "spread between anchors"}, {stepped_times, "stepped at the period"}});
  const std::string odometry_fixes = nonzero({{reset_odometry_dropped, "reset odometry records dropped"},
                                              {superseded_odometry, "odometry readings superseded by a scan's"}});
  if (!odometry_fixes.empty()) s += "; " + odometry_fixes;
  if (!unknown_records.empty()) s += "; skipped " + listing(unknown_records);
  s += "; ranges: " + std::to_string(no_return_ranges) + " no return, " + std::to_string(bad_ranges) + " bad";
  if (saturated_ranges > 0) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.2f", saturation_limit);
    s += ", " + std::to_string(saturated_ranges) + " at the laser's saturation (>= " + limit + " m, no return)";
  }
  if (scans_with_reference > 0) {
    s += "; " + std::to_string(scans_with_reference) + " scans carry a reference pose";
    if (reference_equals_odometry > 0)
      s += " (" + std::to_string(reference_equals_odometry) + " equal to their odometry pose)";
  }
  if (truncated) s += "; TRUNCATED: " + truncation;
  return s + ".";
}

}  // namespace wallslam::carmen
