// Subcommands of the `shadeproof` executable register themselves here, one file each
// (cmd_<name>.cpp), so main.cpp never changes when a command is added.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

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

}  // namespace shadeproof::cli
