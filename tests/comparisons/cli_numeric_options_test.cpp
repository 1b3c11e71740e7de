// Every numeric option of every subcommand goes through the one range check of
// comparisons/cli/command.hpp (number_in, whole_in). The options are not listed here: they
// are read from `shadeproof --help` and `shadeproof SUBCOMMAND --help`, where CLI11 prints each
// one's type (FLOAT, INT, UINT) and the range the check states ("FLOAT:in [0, 100]"), so an
// option added tomorrow is walked too, and one added without the check fails the test.
#include "cli_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace shadeproof::test {
namespace {

struct NumericOption {
  std::string subcommand;
  std::vector<std::string> names;  // "-o", "--diff"
  std::string type;                // FLOAT, INT, UINT
  std::string range;               // "in [0, 100]", empty when the option has none
  double lo = 0, hi = 0;
  bool lo_open = false;
};

std::vector<std::string> subcommands() {
  const CliRun help = run_shadeproof("", "--help");
  std::vector<std::string> names;
  bool in_list = false;
  std::istringstream lines(help.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("Subcommands:")) {
      in_list = true;
      continue;
    }
    std::smatch m;
    if (in_list && std::regex_search(line, m, std::regex(R"(^\s+([a-z][a-z-]*)\b)")))
      names.push_back(m[1]);
  }
  return names;
}

double parse_bound(const std::string& text) {
  if (text == "inf") return INFINITY;
  if (text == "-inf") return -INFINITY;
  return std::strtod(text.c_str(), nullptr);
}

std::vector<NumericOption> numeric_options(const std::string& subcommand) {
  const CliRun help = run_shadeproof(subcommand, "--help");
  std::vector<NumericOption> options;
  const std::regex option_line(
      R"(^\s+((?:-[A-Za-z],)?--[a-z][a-z0-9-]*(?:,--[a-z][a-z0-9-]*)*)\s+(FLOAT|INT|UINT)\b(:in ([\[(])(\S+), (\S+)\])?)");
  std::istringstream lines(help.output);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, option_line)) continue;
    NumericOption o;
    o.subcommand = subcommand;
    std::stringstream names(m[1].str());
    for (std::string name; std::getline(names, name, ',');) o.names.push_back(name);
    o.type = m[2];
    if (m[3].matched) {
      o.range = m[3].str().substr(1);
      o.lo_open = m[4] == "(";
      o.lo = parse_bound(m[5]);
      o.hi = parse_bound(m[6]);
    }
    options.push_back(o);
  }
  return options;
}

std::vector<NumericOption> all_numeric_options() {
  std::vector<NumericOption> all;
  for (const std::string& subcommand : subcommands())
    for (const NumericOption& o : numeric_options(subcommand)) all.push_back(o);
  return all;
}

std::string text_of(double x, bool whole) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, whole ? "%.0f" : "%.17g", x);
  return buffer;
}

// The values each option must refuse: never numbers, numbers no double holds, and numbers
// just outside its stated range.
std::vector<std::string> bad_values(const NumericOption& o) {
  const bool whole = o.type != "FLOAT";
  std::vector<std::string> values = {"nan", "NaN", "-inf", "1e999", "-1e999", "", "12abc"};
  if (!std::isinf(o.hi)) values.push_back("inf");  // inf is a number only where hi is
  if (o.lo >= 0) values.push_back("-1");
  if (o.lo_open) values.push_back(text_of(o.lo, whole));
  else if (o.lo > 0) values.push_back(text_of(o.lo - 1, whole));
  if (!std::isinf(o.hi)) values.push_back(text_of(2 * o.hi + 1, whole));
  if (whole) values.push_back("1.5");
  return values;
}

// What the subcommand's one positional argument list needs does not matter: a value is
// checked while the command line is parsed, before missing arguments are looked at.
TEST(CliNumericOptions, EveryNumericOptionStatesItsRange) {
  const std::vector<NumericOption> options = all_numeric_options();
  // render, compare, run, formulas each have several: a help format the regex no longer
  // reads would otherwise pass vacuously.
  ASSERT_GE(options.size(), 20u);
  for (const NumericOption& o : options)
    EXPECT_FALSE(o.range.empty()) << o.subcommand << " " << o.names.back()
                                  << ": a numeric option without number_in/whole_in";
}

TEST(CliNumericOptions, EveryNumericOptionRefusesNanInfOverflowAndOutOfRange) {
  for (const NumericOption& o : all_numeric_options()) {
    if (o.range.empty()) continue;  // reported by the test above
    for (const std::string& value : bad_values(o)) {
      const std::string option = o.names.back();
      const CliRun run = run_shadeproof(o.subcommand, option + "='" + value + "'");
      SCOPED_TRACE(o.subcommand + " " + option + "=" + value);
      EXPECT_EQ(run.exit_code, 2) << run.output;
      bool named = false;
      for (const std::string& name : o.names) named = named || run.output.find(name) != std::string::npos;
      EXPECT_TRUE(named) << run.output;
      EXPECT_EQ(run.output.find("internal error"), std::string::npos) << run.output;
    }
  }
}

// The cases that were accepted before: a NaN percentage passed every comparison, a NaN
// timeout never fired, and the pixel budget had no upper end.
TEST(CliNumericOptions, NanPercentTimeoutAndHugePixelBudgetAreRefused) {
  // render checks that its scene exists first: any existing file will do.
  const std::string scene = (std::filesystem::temp_directory_path() / "shadeproof_numeric.json").string();
  std::ofstream(scene) << "{}";
  for (const auto& [subcommand, arguments, option] :
       {std::tuple{"compare", std::string("a.exr b.exr --failpercent nan"), "--failpercent"},
        std::tuple{"run", std::string("--timeout nan"), "--time-limit"},
        std::tuple{"render", scene + " -o x.exr --max-pixels 18446744073709551615",
                   "--max-pixels"}}) {
    const CliRun run = run_shadeproof(subcommand, arguments);
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find(option), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("must be"), std::string::npos) << run.output;
  }
}

}  // namespace
}  // namespace shadeproof::test
