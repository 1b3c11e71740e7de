// `shadeproof run`: render a suite with every backend, compare, time, gate, report.
#include "command.hpp"

#include "shadeproof/model/errors.hpp"
#if SHADEPROOF_HAVE_HARNESS
#include "shadeproof/harness/reports.hpp"
#include "shadeproof/harness/runner.hpp"
#include "shadeproof/harness/summary_json.hpp"
#endif

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace shadeproof::cli {
namespace {

#if SHADEPROOF_HAVE_HARNESS

// "reference,fast" → {"reference", "fast"}; empty tokens are refused.
std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> tokens;
  std::stringstream in(list);
  for (std::string token; std::getline(in, token, ',');) {
    if (token.empty()) throw model::InputError("--backends", list, "empty name in the list");
    tokens.push_back(token);
  }
  return tokens;
}

}  // namespace

void print_outcome(int code, const std::string& out_dir) {
  const harness::Summary summary =
      harness::read_summary((std::filesystem::path(out_dir) / "summary.json").string());
  std::cerr << (code == model::kExitOk ? "gate passed: " : "gate FAILED: ")
            << harness::totals_line(summary) << "; reports in " << out_dir
            << "/ (report.html, report.md, errors.md, summary.json, junit.xml)\n";
}

namespace {

struct RunArgs {
  harness::RunOptions options;
  std::string backends = "reference,fast";
  std::vector<std::string> require;
  bool quiet = false;
  bool no_plot = false;
};

int run(RunArgs& args) {
  check_output_dir("--out", args.options.out_dir);
  args.options.backends = split_list(args.backends);
  for (const std::string& value : args.require) {
    for (const std::string& name : split_list(value)) args.options.require.push_back(name);
  }
  args.options.progress = !args.quiet;
  args.options.plot = !args.no_plot;
  const int code = harness::run_suite(args.options);
  if (!args.quiet) print_outcome(code, args.options.out_dir);
  return code;
}

Runner setup(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  args->options.suite_dir = "comparisons/scenes";
  args->options.out_dir = "out/run";
  CLI::App* command = app.add_subcommand(
      "run",
      "Render a suite with every backend and configuration, compare each with the truth "
      "and the pairs its gate file lists, time them, and write report.html, report.md, "
      "errors.md, summary.json and junit.xml (docs/harness.md). Exit 1 when any gate fails. "
      "Scenes are held to render's limits (16777216 pixels, 16777216 triangles; "
      "docs/robustness.md); a render with a NaN colour is a failed render.");
  auto& o = args->options;
  command->add_option("--suite", o.suite_dir, "Suite directory: scenes *.json and gate.json")
      ->capture_default_str();
  command->add_option("--gate", o.gate_path, "Gate file (default: SUITE/gate.json)");
  command->add_option("--out", o.out_dir, "Output directory")->capture_default_str();
  command
      ->add_option("--backends", args->backends,
                   "Comma list: reference (truth, lower precisions, float32 inputs), fast "
                   "(accurate and fast modes), povray (POV-Ray and the truth in raycast "
                   "visibility, reference-raycast), mesa (OpenGL: mesa-llvmpipe and "
                   "mesa-softpipe), or single configurations (reference-53, reference-f32in, "
                   "fast-accurate, mesa-llvmpipe, …). The truth is always rendered.")
      ->capture_default_str();
  command->add_option("--backend", o.commands,
                      "Your own renderer: 'cmd:PROGRAM ARGS {scene} {out}' or "
                      "'NAME=cmd:…' (no shell; exit code 4 means not expressible); your own "
                      "GLSL shaders: 'NAME=mesa-glsl:FRAG[,VERT]' (configuration glsl-NAME, "
                      "docs/mesa.md)");
  command
      ->add_option("--precision", o.truth_bits,
                   "Significand bits of the truth (113 float128; more: MPFR, slow)")
      ->check(whole_in(16, 100000))
      ->capture_default_str();
  command->add_option("--repeat", o.repeat, "Renders per configuration; the median is reported")
      ->check(whole_in(1, 1000))
      ->capture_default_str();
  command->add_option("--shard", o.shard, "Run slice I of N (I/N, 1 ≤ I ≤ N) of the suite");
  command->add_option("--require", args->require,
                      "Backends that must be in this build and able to run (reference, fast, "
                      "cmd, povray, mesa; cmd: every --backend program can be started; mesa: "
                      "every Gallium driver the run uses makes a context): exit 3 otherwise, before anything is rendered");
  command->add_option("--threads", o.threads, "Worker threads, 0 = all cores")
      ->check(whole_in(0, 1024))
      ->capture_default_str();
  command->add_option("--povray", o.povray_executable,
                      "The POV-Ray 3.7 executable (looked up on PATH unless it has a '/')")
      ->capture_default_str();
  command->add_option("--time-limit,--timeout", o.command_time_limit,
                      "cmd, povray and mesa backends: seconds per render (--timeout as in "
                      "render)")
      ->check(seconds())
      ->capture_default_str();
  command->add_flag("--keep-images", o.keep_images, "Keep every EXR in OUT/scenes/<scene>/");
  command->add_option("--reuse", o.reuse_dir,
                      "Take reference renders from this earlier run's --out (kept with "
                      "--keep-images) when of the same scene file and configuration")
      ->check(CLI::ExistingDirectory);
  command->add_flag("--allow-outside-paths", o.allow_outside_paths,
                    "Let scenes read OBJ files outside the suite folder (refused by default)");
  command->add_flag("--no-plot", args->no_plot, "Skip the error-versus-time plots");
  command->add_flag("-q,--quiet", args->quiet, "No progress on stderr");
  return [args] { return run(*args); };
}

#else

Runner setup(CLI::App& app) {
  app.add_subcommand("run", "Run a suite (not in this build: no harness library)");
  return [] {
    std::cerr << "error: this build has no harness library\n";
    return static_cast<int>(model::kExitUnavailable);
  };
}

#endif

const bool registered = register_command("run", 30, setup);

}  // namespace
}  // namespace shadeproof::cli
