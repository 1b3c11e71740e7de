// `shadeproof report --merge DIR... --out DIR`: one report from the shards of a run.
#include "command.hpp"

#include "shadeproof/model/errors.hpp"
#if SHADEPROOF_HAVE_HARNESS
#include "shadeproof/harness/merge.hpp"
#endif

#include <iostream>
#include <memory>

namespace shadeproof::cli {
namespace {

#if SHADEPROOF_HAVE_HARNESS

struct ReportArgs {
  std::vector<std::string> merge;
  std::string out;
  bool no_plot = false;
  bool quiet = false;
};

Runner setup(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* command = app.add_subcommand(
      "report",
      "Merge the outputs of `shadeproof run --shard I/N` into one report (report.html, "
      "report.md, errors.md, summary.json, junit.xml). Exit 1 when any merged gate failed.");
  command->add_option("--merge", args->merge, "Shard output directories")
      ->required()
      ->check(CLI::ExistingDirectory);
  command->add_option("--out", args->out, "Output directory of the merged report")->required();
  command->add_flag("--no-plot", args->no_plot, "Skip the error-versus-time plots");
  command->add_flag("-q,--quiet", args->quiet, "No summary line on stderr");
  return [args] {
    check_output_dir("--out", args->out);
    const int code = harness::merge_reports(args->merge, args->out, !args->no_plot);
    if (!args->quiet) print_outcome(code, args->out);
    return code;
  };
}

#else

Runner setup(CLI::App& app) {
  app.add_subcommand("report", "Merge shard reports (not in this build: no harness library)");
  return [] {
    std::cerr << "error: this build has no harness library\n";
    return static_cast<int>(model::kExitUnavailable);
  };
}

#endif

const bool registered = register_command("report", 40, setup);

}  // namespace
}  // namespace shadeproof::cli
