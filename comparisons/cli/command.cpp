#include "command.hpp"

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"
#include "shadeproof/model/number_range.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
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

namespace {

// "" when `input` is a number in `range`, else the refusal. A whole number is written with
// digits alone (an optional '-', so that -1 is refused for its range, not its spelling).
std::string check_number(const model::NumberRange& range, const std::string& input) {
  const std::string refusal = "must be " + range.text() + ", got '" + input + "'";
  const std::size_t digits = input.starts_with('-') ? 1 : 0;
  if (range.whole && (input.size() == digits ||
                      input.find_first_not_of("0123456789", digits) != std::string::npos))
    return refusal;
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(input.c_str(), &end);
  if (end == input.c_str() || *end != '\0') return refusal;
  // strtod gives ±inf both for "inf" and for an overflow such as 1e999: only the first is a
  // number (and contains() takes it only where the range reaches it).
  if (errno == ERANGE && std::isinf(value)) return refusal;
  return range.contains(value) ? std::string() : refusal;
}

}  // namespace

CLI::Validator number_in(const model::NumberRange& range) {
  return CLI::Validator([range](std::string& text) { return check_number(range, text); },
                        range.interval());
}

CLI::Validator number_in(double lo, double hi, bool lo_open) {
  return number_in(model::NumberRange{lo, hi, lo_open, false});
}

CLI::Validator whole_in(double lo, double hi) {
  return number_in(model::NumberRange{lo, hi, false, true});
}

CLI::Validator seconds() { return number_in(0, 1e6, /*lo_open=*/true); }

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
