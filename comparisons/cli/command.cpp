#include "command.hpp"

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <utility>

namespace shadeproof::cli {

struct RegisteredCommand {
  std::string name;
  Setup setup;
};

// Function-local so that registration from other translation units' static initialisers
// never runs before the map exists.
std::multimap<int, RegisteredCommand>& registry() {
  static std::multimap<int, RegisteredCommand> commands;
  return commands;
}

bool register_command(const std::string& name, int order, Setup setup) {
  registry().emplace(order, RegisteredCommand{name, std::move(setup)});
  return true;
}

const CLI::Validator kCount(
    [](std::string& text) -> std::string {
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        return "must be a whole number >= 0, got '" + text + "'";
      return {};
    },
    "COUNT");

const CLI::Validator kSeconds(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !(value > 0) || !std::isfinite(value))
        return "must be a number of seconds > 0, got '" + text + "'";
      return {};
    },
    "SECONDS");

void check_output_file(const std::string& option, const std::string& path,
                       const std::vector<std::string>& inputs, const std::string& extension) {
  namespace fs = std::filesystem;
  auto refuse = [&](const std::string& problem) { throw model::InputError(option, path, problem); };
  if (path.empty()) refuse("empty path");
  std::error_code error;
  const fs::path file(path);
  if (fs::exists(file, error)) {  // by identity: a hard link or a symbolic link is caught too
    for (const std::string& input : inputs)
      if (fs::equivalent(file, input, error))
        refuse("is the input " + input + " (it would be overwritten)");
  }
  if (const std::string problem = model::output_file_problem(path); !problem.empty())
    refuse(problem);
  const fs::file_status status = fs::status(file, error);
  const bool device = fs::is_character_file(status) || fs::is_fifo(status);
  if (!extension.empty() && !device) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != extension) refuse("expected a " + extension + " file name");
  }
}

bool output_given(const CLI::App& command, const std::string& option, const std::string& path) {
  return command.count(option) > 0 || !path.empty();
}

void check_output_dir(const std::string& option, const std::string& path) {
  if (path.empty()) throw model::InputError(option, path, "empty path");
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_directory(path, error))
    throw model::InputError(option, path, "exists and is not a directory");
}

}  // namespace shadeproof::cli
