// `shadeproof compare A B`: colour and coverage differences of two images, idiff's thresholds.
#include "command.hpp"

#include "shadeproof/compare/comparison.hpp"
#include "shadeproof/compare/image_file.hpp"
#include "shadeproof/compare/outputs.hpp"
#include "shadeproof/compare/report.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"

#include <cmath>
#include <cstdlib>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

namespace shadeproof::cli {
namespace {

struct CompareArgs {
  std::string a, b;
  compare::Thresholds thresholds;
  std::uint64_t fail_ulp = 0, warn_ulp = 0;
  double fail_steps = 0, warn_steps = 0;
  std::string json, diff, heatmap, mask;
  std::string png_encoding = "linear";
  std::uint64_t max_pixels = model::kDefaultMaxPixels;
  bool quiet = false;
};

void write_json(const std::string& path, const nlohmann::json& json) {
  model::write_output_file(path, json.dump(2) + "\n");
}

int run_compare(const CompareArgs& args, const CLI::App& command) {
  compare::Thresholds thresholds = args.thresholds;
  if (command.count("--fail-ulp") > 0) thresholds.fail_ulp = args.fail_ulp;
  if (command.count("--warn-ulp") > 0) thresholds.warn_ulp = args.warn_ulp;
  if (command.count("--fail-steps") > 0) thresholds.fail_steps = args.fail_steps;
  if (command.count("--warn-steps") > 0) thresholds.warn_steps = args.warn_steps;
  const model::PngEncoding encoding =
      args.png_encoding == "srgb" ? model::PngEncoding::kSrgb : model::PngEncoding::kLinear;

  struct Output {
    const char* option;
    const std::string* path;
    const char* extension;  // what is written: an EXR, a PNG, or JSON (any name)
  };
  for (const Output& o : {Output{"--json", &args.json, ""}, Output{"-o", &args.diff, ".exr"},
                          Output{"--heatmap", &args.heatmap, ".png"},
                          Output{"--mask", &args.mask, ".png"}}) {
    if (output_given(command, o.option, *o.path))
      check_output_file(o.option, *o.path, {args.a, args.b}, o.extension);
  }
  const model::Image a = compare::read_image(args.a, encoding, args.max_pixels);
  const model::Image b = compare::read_image(args.b, encoding, args.max_pixels);
  compare::require_same_size(a, args.a, b, args.b);
  if ((thresholds.fail_steps || thresholds.warn_steps) && !b.has_step())
    throw model::InputError(args.b, "",
                            "has no step channels (step.R, step.G, step.B), which --fail-steps "
                            "and --warn-steps are measured in");
  const compare::Comparison comparison = compare::compare_images(a, b, thresholds);

  nlohmann::json json = compare::to_json(comparison, args.a, args.b);
  if (!args.diff.empty()) {
    compare::write_difference_exr(args.diff, a, b, comparison);
    json["outputs"]["diff"] = args.diff;
  }
  if (!args.heatmap.empty()) {
    const compare::HeatmapScale scale = compare::write_heatmap(args.heatmap, a, b, comparison);
    json["outputs"]["heatmap"] = {{"file", args.heatmap},
                                  {"scale", "log10"},
                                  {"low", scale.low},
                                  {"high", scale.high}};
  }
  if (!args.mask.empty()) {
    compare::write_mask(args.mask, comparison);
    json["outputs"]["mask"] = {
        {"file", args.mask},
        {"legend",
         "black neither, grey both, red A only, blue B only, yellow different ids; "
         "half intensity at edges"}};
  }
  if (!args.json.empty()) write_json(args.json, json);
  if (!args.quiet) compare::print_summary(std::cout, comparison, args.a, args.b);
  return comparison.verdict == compare::Verdict::kFailure ? model::kExitFail : model::kExitOk;
}

Runner setup(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* command = app.add_subcommand(
      "compare",
      "Compare two images (EXR or PNG): error over the pixels both cover, coverage apart.\n"
      "Thresholds as OpenImageIO's idiff, with ULP thresholds added. Exit 0 pass or warning,\n"
      "1 failure, 2 unreadable input or different sizes.");
  compare::Thresholds& t = args->thresholds;
  command->add_option("a", args->a, "Reference image (A)")->required();
  command->add_option("b", args->b, "Image under test (B)")->required();
  command->add_option("--fail", t.fail, "Failure absolute difference threshold")
      ->capture_default_str()->check(number_in(model::kColourThreshold));
  command->add_option("--failrelative", t.fail_relative,
                      "Failure relative threshold, |a-b|/((|a|+|b|)/2)")
      ->capture_default_str()->check(number_in(model::kColourThreshold));
  command->add_option("--failpercent", t.fail_percent, "Allow this percentage of failures")
      ->capture_default_str()->check(number_in(model::kPercentRange));
  command->add_option("--hardfail", t.hard_fail, "Fail if any one value exceeds this error")
      ->capture_default_str()->check(number_in(model::kColourThreshold));
  command->add_option("--fail-ulp", args->fail_ulp,
                      "Also require more than this many ULPs for a value to fail (default: none)")
      ->check(number_in(model::kUlpRange));
  command->add_option("--fail-steps", args->fail_steps,
                      "Also require more than this many of B's own output steps (its step.R, "
                      "step.G, step.B channels) for a value to fail (default: none)")
      ->check(number_in(model::kColourThreshold));
  command->add_option("--allow-failures,--allowfailures", t.allow_failures,
                      "OK for this number of pixels to fail by any amount")
      ->capture_default_str()->check(number_in(model::kPixelCountRange));
  command->add_option("--warn", t.warn, "Warning absolute difference threshold")
      ->capture_default_str()->check(number_in(model::kColourThreshold));
  command->add_option("--warnrelative", t.warn_relative, "Warning relative threshold")
      ->capture_default_str()->check(number_in(model::kColourThreshold));
  command->add_option("--warnpercent", t.warn_percent, "Allow this percentage of warnings")
      ->capture_default_str()->check(number_in(model::kPercentRange));
  command->add_option("--hardwarn", t.hard_warn, "Warn if any one value exceeds this error")
      ->capture_default_str()->check(number_in(model::kColourThreshold));
  command->add_option("--warn-ulp", args->warn_ulp,
                      "Also require more than this many ULPs for a value to warn (default: none)")
      ->check(number_in(model::kUlpRange));
  command->add_option("--warn-steps", args->warn_steps,
                      "Also require more than this many of B's output steps for a value to warn "
                      "(default: none)")
      ->check(number_in(model::kColourThreshold));
  command
      ->add_option("--max-pixels", args->max_pixels,
                   "Refuse an image declaring more pixels than this (width × height; a side "
                   "is at most 16384), before reading it")
      ->capture_default_str()
      ->check(whole_in(1, static_cast<double>(model::kMaxPixelsLimit)));
  command->add_flag("--ignore-coverage", t.ignore_coverage,
                    "Report coverage differences without failing on them");
  command->add_option("--json", args->json, "Write the full report as JSON");
  command->add_option("-o,--diff", args->diff, "Write the difference A - B as EXR");
  command->add_option("--heatmap", args->heatmap, "Write an error heatmap PNG (log scale)");
  command->add_option("--mask", args->mask, "Write the coverage difference mask PNG");
  command->add_option("--png-encoding", args->png_encoding, "How PNG inputs are encoded")
      ->capture_default_str()->check(CLI::IsMember({"linear", "srgb"}));
  command->add_flag("-q,--quiet", args->quiet, "Print nothing; the exit code tells");
  return [args, command] { return run_compare(*args, *command); };
}

const bool registered = register_command("compare", 20, setup);

}  // namespace
}  // namespace shadeproof::cli
