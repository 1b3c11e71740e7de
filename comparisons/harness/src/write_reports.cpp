// The report step: the plot (matplotlib, through reports/tools/plot_error_time.py), then
// every report file from the Summary.
#include "shadeproof/harness/command_backend.hpp"
#include "shadeproof/harness/io_util.hpp"
#include "shadeproof/harness/pair_compare.hpp"
#include "shadeproof/harness/reports.hpp"
#include "shadeproof/harness/runner.hpp"
#include "shadeproof/harness/summary_json.hpp"

#include <cstdlib>
#include <filesystem>

namespace shadeproof::harness {
namespace {

namespace fs = std::filesystem;

constexpr double kPlotTimeLimit = 300.0;  // seconds; matplotlib on 25 scenes takes a few

std::string from_environment(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return value && *value ? value : fallback;
}

}  // namespace

void make_plots(const std::string& out_dir, Summary& summary) {
  summary.plot.clear();
  summary.plot_message.clear();
  for (SceneRecord& scene : summary.scenes) scene.plot.clear();
  const std::string python = from_environment("SHADEPROOF_PYTHON", SHADEPROOF_PYTHON3);
  const std::string script =
      from_environment("SHADEPROOF_TOOLS_DIR", SHADEPROOF_TOOLS_DIR) + "/plot_error_time.py";
  fs::remove(fs::path(out_dir) / "error_time.png");
  const CommandResult run = run_command({python, script, out_dir}, kPlotTimeLimit);
  if (!run.started) {
    summary.plot_message = run.error;
    return;
  }
  if (run.exit_code != 0) {
    summary.plot_message = run.stderr_text.empty()
                               ? "the plot script failed (exit code " +
                                     std::to_string(run.exit_code) + ")"
                               : run.stderr_text;
    return;
  }
  if (fs::exists(fs::path(out_dir) / "error_time.png")) {
    summary.plot = "error_time.png";
  } else {
    summary.plot_message = "no configuration has both a time and an error against the truth";
  }
  for (SceneRecord& scene : summary.scenes) {
    const std::string plot = scene_folder(scene.name) + "/error_time.png";
    if (fs::exists(fs::path(out_dir) / plot)) scene.plot = plot;
  }
}

void write_reports(const std::string& out_dir, Summary& summary, bool plot) {
  tally(summary);
  fs::create_directories(fs::path(out_dir) / "assets");
  write_heatmap_scale_png((fs::path(out_dir) / "assets" / "heatmap_scale.png").string(), 256, 14);
  const std::string summary_path = (fs::path(out_dir) / "summary.json").string();
  if (plot) {
    write_summary(summary_path, summary);  // the plot script reads it
    make_plots(out_dir, summary);
  } else {
    summary.plot.clear();
    for (SceneRecord& scene : summary.scenes) scene.plot.clear();
    summary.plot_message = "plots not requested (--no-plot)";
  }
  write_summary(summary_path, summary);
  write_text_file((fs::path(out_dir) / "junit.xml").string(), junit_xml(summary));
  write_text_file((fs::path(out_dir) / "report.md").string(), markdown_report(summary));
  write_text_file((fs::path(out_dir) / "errors.md").string(), errors_report(summary));
  write_text_file((fs::path(out_dir) / "report.html").string(), html_report(summary));
}

}  // namespace shadeproof::harness
