// shadeproof: the command line. Each subcommand lives in its own cmd_<name>.cpp and
// registers itself (command.hpp); this file parses, dispatches and maps errors to exit codes.
#include "command.hpp"

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/interrupt.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <new>
#include <string>
#include <vector>

namespace shadeproof::cli {
struct RegisteredCommand {
  std::string name;
  Setup setup;
};
std::multimap<int, RegisteredCommand>& registry();
}  // namespace shadeproof::cli

namespace {

constexpr int kExitInternal = 70;  // a bug: an exception nothing expected

const char* kDescription =
    "shadeproof: reference-accuracy validation of lighting and shading.\n"
    "Renders scenes with a high-precision reference, a fast SIMD rasterizer and external\n"
    "renderers, and measures how far each is from the truth.\n\n"
    "Exit codes: 0 ok, 1 a comparison or gate failed, 2 bad usage or input,\n"
    "3 a required backend is unavailable, 4 the scene is not expressible by the backend,\n"
    "70 an internal error (a defect of shadeproof: please report it with the command).";

}  // namespace

int main(int argc, char** argv) {
  using namespace shadeproof;
  model::handle_interrupts();  // before any thread: an interrupt leaves no child, no temporary
  CLI::App app{kDescription, "shadeproof"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "shadeproof 0.1.0");

  std::vector<std::pair<CLI::App*, cli::Runner>> runners;
  for (auto& [order, command] : cli::registry()) {
    const std::size_t before = app.get_subcommands({}).size();
    cli::Runner runner = command.setup(app);
    const auto subcommands = app.get_subcommands({});
    if (subcommands.size() == before + 1) runners.emplace_back(subcommands.back(), runner);
  }

  // A first word that is no option and no subcommand: named, with the subcommands (CLI11
  // would say only that a subcommand is required, or print the help for "WORD --help").
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const auto& [subcommand, runner] : runners) {
      known = known || subcommand->check_name(argv[1]);
      names += (names.empty() ? "" : ", ") + subcommand->get_name();
    }
    if (!known) {
      std::cerr << "error: unknown subcommand '" << argv[1] << "' (the subcommands: " << names
                << "; see shadeproof --help)\n";
      return model::kExitBadInput;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and the usage hint
    return model::kExitBadInput;
  }

  try {
    for (auto& [subcommand, runner] : runners) {
      if (subcommand->parsed()) return runner();
    }
    std::cerr << "error: no subcommand given (see shadeproof --help)\n";
    return model::kExitBadInput;
  } catch (const model::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return model::kExitBadInput;
  } catch (const model::IoError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return model::kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {  // names the path and the problem
    std::cerr << "error: " << e.what() << '\n';
    return model::kExitBadInput;
  } catch (const model::NotExpressible& e) {
    std::cerr << "not expressible: " << e.what() << '\n';
    return model::kExitNotExpressible;
  } catch (const model::BackendUnavailable& e) {
    std::cerr << "unavailable: " << e.what() << '\n';
    return model::kExitUnavailable;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << '\n';
    return kExitInternal;
  }
}
