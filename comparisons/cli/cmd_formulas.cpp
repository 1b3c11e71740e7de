// `shadeproof formulas [--json OUT] [--out DIR] [--samples N] [--seed S]`: the accuracy of
// every lecture formula, variant by variant, against MPFR at 256 bits (docs/formulas.md).
#include "command.hpp"

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"
#if SHADEPROOF_HAVE_FORMULAS_REPORT
#include "shadeproof/formulas_report/report.hpp"
#endif

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace shadeproof::cli {
namespace {

#if SHADEPROOF_HAVE_FORMULAS_REPORT

struct FormulasArgs {
  std::string json, out;
  formulas_report::Options options;
  bool no_timing = false;
  bool no_plots = false;
  bool contracts = false;
  bool list = false;
  std::vector<std::string> variants;  // NAME=LIB.so
};

// --list: each formula's signature for a user's variant (variant_abi.h).
int list_formulas() {
  std::cout << "formula\tin (floats)\tout (floats)\tinputs; parameters\toutputs\tlecture\n";
  for (const formulas_report::FormulaSignature& f : formulas_report::formula_signatures())
    std::cout << f.name << "\t" << f.inputs << "\t" << f.outputs << "\t" << f.inputs_doc << "\t"
              << f.outputs_doc << "\t" << f.lecture << "\n";
  return static_cast<int>(model::kExitOk);
}

// --contracts: every stated contract of the fast path on every target, one line per
// formula × set × mode × target; exit 1 when one does not hold.
int check_contracts(const formulas_report::Options& options) {
  bool held = true;
  std::cout << "target\tmode\tformula\tinput set\tchecked\toutside\tmax error/bound\t"
               "error at worst\tbound there\tworst input\n";
  for (const std::string& target : formulas_report::fast_targets())
    for (const formulas_report::ContractCheck& c : formulas_report::check_contracts(options, target)) {
      held = held && c.max_ratio <= 1;
      std::string input;
      for (const std::string& x : c.worst_input) input += (input.empty() ? "" : " ") + x;
      std::cout << c.target << "\t" << c.mode << "\t" << c.formula << "\t" << c.input_set << "\t"
                << c.checked << "\t" << c.outside << "\t" << c.max_ratio << "\t"
                << c.error_at_worst << "\t" << c.bound_at_worst << "\t" << input << "\n";
    }
  return static_cast<int>(held ? model::kExitOk : model::kExitFail);
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  model::write_output_file(path.string(), text);
}

int run(const FormulasArgs& args, const CLI::App& command) {
  if (args.list) return list_formulas();
  formulas_report::Options options = args.options;
  options.timing = !args.no_timing;
  for (const std::string& v : args.variants) {
    const auto eq = v.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == v.size())
      throw model::InputError("--variant", v, "expected NAME=LIB.so (a name, then the library)");
    options.user_variants.push_back({v.substr(0, eq), v.substr(eq + 1)});
  }
  const std::vector<std::string> known = formulas_report::formula_names();
  for (const std::string& name : options.only) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string names;
      for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
      throw model::InputError("--only", name, "no such formula (the formulas: " + names + ")");
    }
  }
  if (args.contracts) return check_contracts(options);
  // Where the results go is checked before the measurements run (--out first: --json may
  // name a file in it).
  if (output_given(command, "--out", args.out)) check_output_dir("--out", args.out);
  if (!args.out.empty()) {
    std::error_code error;
    std::filesystem::create_directories(args.out, error);
    if (error || !std::filesystem::is_directory(args.out)) {
      throw model::InputError("--out", args.out,
                              "cannot create the directory: " +
                                  (error ? error.message() : std::string("not a directory")));
    }
  }
  if (output_given(command, "--json", args.json)) check_output_file("--json", args.json);
  const formulas_report::Report report = formulas_report::run(options);
  const std::string json = formulas_report::to_json(report).dump(1) + "\n";
  if (!args.json.empty()) write_file(args.json, json);
  if (!args.out.empty()) {
    write_file(std::filesystem::path(args.out) / "formulas.md", formulas_report::to_markdown(report));
    write_file(std::filesystem::path(args.out) / "formulas.json", json);
    if (!args.no_plots) {
      const std::string why = formulas_report::make_plots(args.out);
      if (!why.empty()) std::cerr << "warning: no plots: " << why << "\n";
    }
  }
  if (args.json.empty() && args.out.empty()) std::cout << formulas_report::to_markdown(report);
  return static_cast<int>(model::kExitOk);
}

Runner setup(CLI::App& app) {
  auto args = std::make_shared<FormulasArgs>();
  CLI::App* command = app.add_subcommand(
      "formulas",
      "Measure every lecture formula (naive float32, double, the fast path's kernels in both "
      "modes) against MPFR at 256 bits on seeded random and stiff input sets; write JSON and "
      "formulas.md.");
  command->add_option("--json", args->json, "Write the measurements as JSON to this file");
  command->add_option("--out", args->out, "Write formulas.md and formulas.json into this directory");
  command->add_option("--samples", args->options.samples, "Points per input set")
      ->check(whole_in(1, 1000000));
  command->add_option("--seed", args->options.seed, "Seed of every input set's stream")
      ->check(whole_in(0, 18446744073709551615.0));
  command->add_option("--only", args->options.only, "Only these formulas (by name)");
  command->add_flag("--no-timing", args->no_timing, "Skip the ns/eval column (fully deterministic output)");
  command->add_flag("--contracts", args->contracts,
                    "Check the fast path's stated contracts on every target instead (a table on "
                    "standard output; exit 1 when one does not hold)");
  command
      ->add_option("--variant", args->variants,
                   "Your own variant: NAME=LIB.so, a shared library of C functions "
                   "shadeproof_variant_<formula> (shadeproof/formulas_report/variant_abi.h, "
                   "--list), measured like ours in a child process per input set; repeatable")
      ->take_all();
  command
      ->add_option("--variant-timeout", args->options.user_time_limit,
                   "Seconds one input set of your variant may take before it is killed")
      ->capture_default_str()
      ->check(number_in(0, 1e6, /*lo_open=*/true));
  command->add_flag("--list", args->list,
                    "Print every formula's name, floats in and out, and what they are (for "
                    "--variant), and exit");
  command->add_flag("--no-plots", args->no_plots,
                    "With --out: skip the plots (reports/tools/plot_formulas.py, matplotlib)");
  return [args, command] { return run(*args, *command); };
}

#else

Runner setup(CLI::App& app) {
  app.add_subcommand("formulas", "Formula accuracy (not in this build: no formulas_report library)");
  return [] {
    std::cerr << "error: this build has no formulas_report library\n";
    return static_cast<int>(model::kExitUnavailable);
  };
}

#endif

const bool registered = register_command("formulas", 60, setup);

}  // namespace
}  // namespace shadeproof::cli
