// `shadeproof run`: render a suite with every configuration, gate the pairs, write reports.
#pragma once

#include "shadeproof/harness/results.hpp"

#include <string>
#include <vector>

namespace shadeproof::harness {

struct RunOptions {
  std::string suite_dir;
  std::string gate_path;                 // empty: suite_dir/gate.json
  std::string out_dir;
  std::vector<std::string> backends{"reference", "fast"};  // --backends tokens
  std::vector<std::string> commands;     // --backend 'cmd:…' values
  std::vector<std::string> require;      // --require: backends that must be in the build
  int truth_bits = 113;
  int repeat = 1;
  std::string shard;                     // "I/N", empty for the whole suite
  int threads = 0;
  double command_time_limit = 600.0;     // cmd and povray backends: seconds per render
  std::string povray_executable = "povray";  // --povray: looked up on PATH unless it has a '/' 
  bool keep_images = false;              // keep every EXR in out_dir/scenes/<scene>/
  // --reuse: take reference renders from this earlier run's kept EXRs when they are of the
  // same scene file content and configuration (reuse.hpp), instead of rendering them.
  std::string reuse_dir;
  bool plot = true;                      // run reports/tools/plot_error_time.py
  // --allow-outside-paths: OBJ paths may lead outside the suite folder (by default refused).
  bool allow_outside_paths = false;
  bool progress = true;                  // progress lines on stderr
};

// Validates everything first (suite, gate, --backends, --shard, --require) so a bad input
// costs no rendering; throws model::InputError (exit 2) or model::BackendUnavailable
// (exit 3, a --require'd backend not in this build, or povray not installed). Then renders, compares, writes
// summary.json, junit.xml, report.md, report.html and the plot into out_dir, and returns the
// exit code: 0 when no gate failed, 1 otherwise.
int run_suite(const RunOptions& options);

// The scene's output folder inside out_dir ("scenes/<name>") and the files in it.
std::string scene_folder(const std::string& scene);

}  // namespace shadeproof::harness
