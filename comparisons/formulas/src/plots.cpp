// The plots of `shadeproof formulas --out DIR`: reports/tools/plot_formulas.py on the JSON.
#include "shadeproof/formulas_report/report.hpp"

#include <cstdlib>
#include <filesystem>

namespace shadeproof::formulas_report {
namespace {

std::string from_environment(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : fallback;
}

// A word for /bin/sh: single-quoted, each ' written as '\''.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string make_plots(const std::string& out_dir) {
  namespace fs = std::filesystem;
  const std::string python = from_environment("SHADEPROOF_PYTHON", SHADEPROOF_PYTHON3);
  const std::string script =
      from_environment("SHADEPROOF_TOOLS_DIR", SHADEPROOF_TOOLS_DIR) + std::string("/plot_formulas.py");
  if (python.empty()) return "no python3 in this build";
  if (!fs::exists(script)) return script + ": not found";
  const fs::path json = fs::path(out_dir) / "formulas.json";
  const std::string command =
      quoted(python) + " " + quoted(script) + " " + quoted(json.string()) + " " + quoted(out_dir);
  const int status = std::system(command.c_str());
  if (status != 0) return script + ": failed (status " + std::to_string(status) + ")";
  return "";
}

}  // namespace shadeproof::formulas_report
