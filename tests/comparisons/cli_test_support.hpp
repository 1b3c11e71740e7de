// Running the `shadeproof` executable from a test: exit code and everything it printed.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace shadeproof::test {

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// `shadeproof SUBCOMMAND ARGUMENTS` through the shell (arguments are quoted by the caller).
inline CliRun run_shadeproof(const std::string& subcommand, const std::string& arguments) {
  CliRun run;
  const std::string command =
      std::string(SHADEPROOF_CLI) + " " + subcommand + " " + arguments + " 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) run.output += buffer;
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace shadeproof::test
