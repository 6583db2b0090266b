#pragma once
// `wallslam report DIR`: one self-contained report.html for a run folder
// (metrics, pictures, the path against the truth, the error over time,
// per-stage timing, faults) or for a batch folder (the summary table,
// sortable, each row linking its run's page, and the distributions of the
// main figures).

#include <filesystem>

namespace wallslam::app {

// Both throw core::InputError when the folder is not a run (no
// metrics.json) or not a batch (no summary.csv). They return the page.
std::filesystem::path write_run_report(const std::filesystem::path& dir);
// Also writes the page of every run folder the summary names.
std::filesystem::path write_batch_report(const std::filesystem::path& dir);

}  // namespace wallslam::app
