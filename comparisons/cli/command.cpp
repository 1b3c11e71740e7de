#include "command.hpp"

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

}  // namespace shadeproof::cli
