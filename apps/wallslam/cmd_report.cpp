// wallslam report DIR: report.html for a run folder or a batch folder.

#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "report.hpp"
#include "wallslam/error.hpp"

namespace wallslam::app {

namespace fs = std::filesystem;

CommandFn add_report_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Write DIR/report.html, one self-contained page for a run folder or a batch folder (summary.csv)");
  cmd->add_option("dir", *dir, "Run folder (metrics.json) or batch folder (summary.csv)")->required();
  return [dir] {
    const fs::path d(*dir);
    if (!fs::is_directory(d)) throw core::InputError(core::SourceLocation(d.string()), "no such folder");
    const fs::path page = fs::exists(d / "summary.csv") ? write_batch_report(d) : write_run_report(d);
    std::cerr << "wallslam: wrote " << page.string() << "\n";
    return kExitOk;
  };
}

}  // namespace wallslam::app
