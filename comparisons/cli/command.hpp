// Subcommands of the `shadeproof` executable register themselves here, one file each
// (cmd_<name>.cpp), so main.cpp never changes when a command is added.
#pragma once

#include "shadeproof/model/number_range.hpp"

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace shadeproof::cli {

// Adds the subcommand (its options bound to state the setup owns) to `app` and returns the
// function that runs it; that function is called only when the subcommand was chosen, and
// returns the process exit code (model::ExitCode). It may throw model::InputError,
// model::IoError or model::NotExpressible: main() turns those into a message and exit code.
using Runner = std::function<int()>;
using Setup = std::function<Runner(CLI::App& app)>;

// `order` sorts the commands in --help. Returns true, for use as a static initialiser:
//   const bool registered = shadeproof::cli::register_command("render", 10, setup);
bool register_command(const std::string& name, int order, Setup setup);

// `run` and `report`: "gate passed: " or "gate FAILED: " and the totals of OUT/summary.json
// (harness::totals_line), and where the reports are, on stderr.
void print_outcome(int code, const std::string& out_dir);

// The one check of every numeric option (docs/robustness.md, "Numbers and ranges"): the
// text must be a number — a whole number (digits, an optional '-') when `whole` — neither
// NaN nor beyond a double (1e999), in [lo, hi] ((lo, hi] when `lo_open`). "inf" is a number
// only where hi is inf (a threshold no error exceeds). --help shows the range after the
// type ("FLOAT:in [0, 100]"), and the refusal names the option ("--failpercent: must be a
// number in [0, 100], got 'nan'"); tests/comparisons/cli_numeric_options_test.cpp walks every
// numeric option of every subcommand from that --help text.
CLI::Validator number_in(const model::NumberRange& range);
CLI::Validator number_in(double lo, double hi, bool lo_open = false);
CLI::Validator whole_in(double lo, double hi);
// Durations of every subcommand: seconds in (0, 1e6] (a process killed after 11 days at most).
CLI::Validator seconds();

// Refuses, before any work is done, an output file that cannot be written where it is named:
// one of `inputs` (the same file under any name), what model::output_file_problem refuses
// (empty, a directory, a socket, a missing directory, a name too long, an unwritable
// directory), or, when `extension` is given (".exr"), a name without it (any case; a
// character device or pipe such as /dev/null takes any data). Throws
// model::InputError(option, path, problem).
void check_output_file(const std::string& option, const std::string& path,
                       const std::vector<std::string>& inputs = {},
                       const std::string& extension = {});

// Whether an optional output was asked for: the option given, even as "" (an empty path is
// then refused by the checks, never taken for "not given"), or a non-empty value.
bool output_given(const CLI::App& command, const std::string& option, const std::string& path);

// Refuses an output folder that cannot be one: an empty path, or an existing file that is no
// directory. Throws model::InputError(option, path, problem).
void check_output_dir(const std::string& option, const std::string& path);

}  // namespace shadeproof::cli
