// `shadeproof run` end to end on a tiny suite written here: exit codes, skipped scenes,
// JUnit well-formed, report.html's links, shards merged equal to the whole run.
#if __has_include("shadeproof/harness/runner.hpp")
#include "shadeproof/harness/runner.hpp"

#include "cli_test_support.hpp"
#include "harness/harness_test_util.hpp"
#include "shadeproof/harness/command_backend.hpp"
#include "shadeproof/harness/io_util.hpp"
#include "shadeproof/harness/merge.hpp"
#include "shadeproof/harness/pair_compare.hpp"
#include "shadeproof/harness/reports.hpp"
#include "shadeproof/harness/summary_json.hpp"
#include "shadeproof/model/errors.hpp"

#include <gtest/gtest.h>

#include <regex>

namespace shadeproof::harness {
namespace {

namespace fs = std::filesystem;

std::string gate_comparing(const std::string& fail) {
  return R"({"version": 1, "why": "test", "default": {"why": "constant images", "pairs": [
    {"a": "cmd-near", "b": "cmd-half", "fail": )" + fail + R"(, "why": "one ulp apart"}]}})";
}

RunOptions options_for(const fs::path& suite, const fs::path& out) {
  RunOptions o;
  o.suite_dir = suite.string();
  o.out_dir = out.string();
  o.backends = {"truth"};
  o.commands = {testing::constant_backend("half", "0.5"),
                testing::constant_backend("near", "0.50000006")};
  o.plot = false;
  o.progress = false;
  return o;
}

// Parses junit.xml with Python's xml.etree (its root as r) and runs `check` on it, which
// exits 0 when the file is as expected.
void expect_junit(const fs::path& junit, const std::string& check) {
  const std::string script =
      "import sys, xml.etree.ElementTree as E\nr = E.parse(sys.argv[1]).getroot()\n" + check;
  const auto r = run_command({testing::python3(), "-c", script, junit.string()}, 60);
  EXPECT_TRUE(r.started) << r.error;
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text << '\n' << read_text_file(junit.string());
}

class HarnessRun : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!comparison_available()) GTEST_SKIP() << "no comparison library in this build";
    dir_ = testing::make_temp_dir("run");
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(HarnessRun, PassesThenFailsWhenTheThresholdIsZero) {
  const auto suite = testing::write_tiny_suite(dir_ / "suite", gate_comparing("1e-6"));
  EXPECT_EQ(run_suite(options_for(suite, dir_ / "pass")), model::kExitOk);
  const Summary pass = read_summary((dir_ / "pass" / "summary.json").string());
  EXPECT_EQ(pass.totals.scenes, 3);
  EXPECT_EQ(pass.totals.passed, 2);
  EXPECT_EQ(pass.totals.skipped, 1);  // gamma_trace: the renderer refuses "trace"
  EXPECT_EQ(pass.totals.failed, 0);
  const PairRecord& skipped = pass.scenes[2].pairs[0];
  EXPECT_EQ(pass.scenes[2].name, "gamma_trace");
  EXPECT_EQ(skipped.verdict, Verdict::skipped);
  EXPECT_NE(skipped.reason.find("cannot trace rays"), std::string::npos) << skipped.reason;

  testing::write_tiny_suite(suite, gate_comparing("0"));
  EXPECT_EQ(run_suite(options_for(suite, dir_ / "fail")), model::kExitFail);
  const Summary fail = read_summary((dir_ / "fail" / "summary.json").string());
  EXPECT_EQ(fail.totals.failed, 2);
  const PairRecord& failed = fail.scenes[0].pairs[0];
  EXPECT_EQ(failed.verdict, Verdict::fail);
  EXPECT_FLOAT_EQ(static_cast<float>(failed.metrics.at("max_abs")), 0.50000006f - 0.5f);
  EXPECT_FALSE(failed.failures.empty());
}

TEST_F(HarnessRun, BadInputAndMissingRequiredBackend) {
  const auto suite = testing::write_tiny_suite(dir_ / "suite", gate_comparing("1e-6"));
  RunOptions o = options_for(suite, dir_ / "out");
  o.require = {"povray"};
  o.povray_executable = (dir_ / "no-such-povray").string();  // cannot be started
  EXPECT_THROW(run_suite(o), model::BackendUnavailable);
  o.require = {"nonsense"};
  EXPECT_THROW(run_suite(o), model::InputError);
  o.require.clear();
  o.shard = "3/2";
  EXPECT_THROW(run_suite(o), model::InputError);
  o.shard.clear();
  write_text_file((suite / "gate.json").string(), R"({"version": 1})");
  EXPECT_THROW(run_suite(o), model::InputError);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));  // refused before rendering
}

// A renderer no gated pair names still fails the run when it does not render (here: it
// cannot be started), and says so in report.md and junit.xml; --require cmd refuses the run
// before rendering when a program given with --backend cannot be started, or none is given.
TEST_F(HarnessRun, AFailedRenderFailsTheRunEvenWhenNoPairNamesIt) {
  const auto suite = testing::write_tiny_suite(dir_ / "suite", gate_comparing("1e-6"));
  RunOptions o = options_for(suite, dir_ / "out");
  EXPECT_EQ(run_suite(o), model::kExitOk);  // the two gated renderers alone pass
  o.commands.push_back("broken=cmd:/nonexistent/renderer {scene} {out}");
  EXPECT_EQ(run_suite(o), model::kExitFail);
  const Summary s = read_summary((dir_ / "out" / "summary.json").string());
  EXPECT_EQ(s.totals.failed, 0);  // no pair failed: the scenes did
  ASSERT_EQ(s.scenes.size(), 3u);
  for (const SceneRecord& scene : s.scenes) {
    EXPECT_EQ(scene.verdict, Verdict::fail) << scene.name;
    ASSERT_EQ(unpaired_failures(scene).size(), 1u) << scene.name;
    EXPECT_EQ(unpaired_failures(scene)[0]->configuration, "cmd-broken");
  }
  const std::string md = read_text_file((dir_ / "out" / "report.md").string());
  EXPECT_NE(md.find("**gate FAILED**"), std::string::npos) << md;
  EXPECT_NE(md.find("| alpha_flat | render cmd-broken |"), std::string::npos) << md;
  EXPECT_NE(md.find("/nonexistent/renderer"), std::string::npos) << md;
  expect_junit(dir_ / "out" / "junit.xml",
               "cases = [c for c in r.findall('./testsuite/testcase')"
               " if c.get('name') == 'render cmd-broken']\n"
               "ok = len(cases) == 3 and all(c.find('failure') is not None for c in cases)\n"
               "sys.exit(0 if ok and r.get('failures') == '3' and r.get('tests') == '6' else 1)\n");

  o.require = {"cmd"};
  o.out_dir = (dir_ / "refused").string();
  try {
    run_suite(o);
    ADD_FAILURE() << "--require cmd ran with a program that cannot start";
  } catch (const model::BackendUnavailable& e) {
    EXPECT_NE(std::string(e.what()).find("cmd-broken"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/nonexistent/renderer: no such file"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "refused" / "summary.json"));  // refused before rendering

  // Gated with a configuration that is not in the run: the pair fails on the failed render
  // (it is not skipped because its other side is missing), and the scene with it.
  const auto gated = testing::write_tiny_suite(dir_ / "gated", R"({"version": 1, "why": "test",
    "default": {"why": "a broken renderer against one not in the run", "pairs": [
      {"a": "cmd-broken", "b": "reference-64", "why": "b is not rendered"}]}})");
  RunOptions g = options_for(gated, dir_ / "gated-out");
  g.commands.push_back("broken=cmd:/nonexistent/renderer {scene} {out}");
  EXPECT_EQ(run_suite(g), model::kExitFail);
  const Summary gs = read_summary((dir_ / "gated-out" / "summary.json").string());
  EXPECT_EQ(gs.totals.failed, 3);
  for (const SceneRecord& scene : gs.scenes) {
    ASSERT_EQ(scene.pairs.size(), 1u);
    EXPECT_EQ(scene.pairs[0].verdict, Verdict::fail) << scene.name << ": " << scene.pairs[0].reason;
    ASSERT_FALSE(scene.pairs[0].failures.empty());
    EXPECT_NE(scene.pairs[0].failures[0].find("cmd-broken failed to render"), std::string::npos);
    EXPECT_TRUE(unpaired_failures(scene).empty()) << "reported twice: " << scene.name;
  }

  o.commands.clear();
  EXPECT_THROW(run_suite(o), model::BackendUnavailable);  // cmd required, none given
  EXPECT_FALSE(fs::exists(dir_ / "refused" / "summary.json"));
  o = options_for(suite, dir_ / "started");
  o.require = {"cmd"};
  EXPECT_EQ(run_suite(o), model::kExitOk);  // every program starts
}

// `shadeproof run` and `report --merge` end with the verdict and the totals on stderr,
// skipped pairs counted apart from passed ones.
TEST_F(HarnessRun, TheCommandLineEndsWithTheTotals) {
  const auto suite = testing::write_tiny_suite(dir_ / "suite", gate_comparing("1e-6"));
  const RunOptions o = options_for(suite, dir_ / "out");
  auto quote = [](const std::string& text) { return "'" + text + "'"; };
  std::string arguments = "--suite " + quote(o.suite_dir) + " --out " + quote(o.out_dir) +
                          " --backends truth --no-plot";
  for (const std::string& c : o.commands) arguments += " --backend " + quote(c);
  const test::CliRun run = test::run_shadeproof("run", arguments);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const std::string totals =
      "3 scenes, 3 gated pairs: 2 passed, 0 warned, 0 failed, 1 skipped (skipped pairs are not "
      "passes)";
  EXPECT_NE(run.output.find("gate passed: " + totals + "; reports in " + o.out_dir),
            std::string::npos)
      << run.output;
  const test::CliRun merged = test::run_shadeproof(
      "report", "--merge " + quote(o.out_dir) + " --out " + quote((dir_ / "merged").string()) +
                    " --no-plot");
  EXPECT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_NE(merged.output.find("gate passed: " + totals), std::string::npos) << merged.output;
  const test::CliRun broken = test::run_shadeproof(
      "run", arguments + " --backend 'broken=cmd:/nonexistent/renderer {scene} {out}' -q");
  EXPECT_EQ(broken.exit_code, 1) << broken.output;
  EXPECT_EQ(broken.output.find("gate"), std::string::npos) << "-q: " << broken.output;
  const Summary s = read_summary((dir_ / "out" / "summary.json").string());
  EXPECT_NE(totals_line(s).find("; 3 scenes failed by a render no pair names"), std::string::npos)
      << totals_line(s);
}

// A failed render fails its scene unless a failed pair reports it: a pair that names it but
// was skipped (or passed) does not hide it.
TEST(HarnessResults, AFailedRenderIsReportedByAFailedPairOrFailsItsScene) {
  SceneRecord scene;
  RenderRecord broken;
  broken.configuration = "cmd-broken";
  broken.status = RenderStatus::failed;
  scene.renders.push_back(broken);
  PairRecord pair;
  pair.a = "cmd-broken";
  pair.b = "reference-64";
  for (const Verdict v : {Verdict::skipped, Verdict::pass, Verdict::warn}) {
    pair.verdict = v;
    scene.pairs = {pair};
    EXPECT_EQ(unpaired_failures(scene).size(), 1u) << verdict_name(v);
  }
  pair.verdict = Verdict::fail;
  scene.pairs = {pair};
  EXPECT_TRUE(unpaired_failures(scene).empty());
  pair.a = "cmd-other";  // a failed pair about something else
  scene.pairs = {pair};
  EXPECT_EQ(unpaired_failures(scene).size(), 1u);
  Summary s;
  s.scenes = {scene};
  tally(s);
  EXPECT_EQ(s.exit_code, model::kExitFail);
  EXPECT_EQ(s.scenes[0].verdict, Verdict::fail);
}

TEST(HarnessText, Utf8PrefixNeverSplitsACharacter) {
  const std::string text = "a·b²c";  // '·' and '²' are two bytes each
  EXPECT_EQ(utf8_prefix(text, 100), text);
  EXPECT_EQ(utf8_prefix(text, 1), "a");
  EXPECT_EQ(utf8_prefix(text, 2), "a");  // not half of '·'
  EXPECT_EQ(utf8_prefix(text, 3), "a·");
  EXPECT_EQ(utf8_prefix(text, 5), "a·b");
  EXPECT_EQ(utf8_prefix(text, 6), "a·b²");
  EXPECT_EQ(utf8_prefix("", 3), "");
  EXPECT_EQ(utf8_prefix("€", 2), "");  // three bytes
}

TEST(HarnessCommandLookup, ProgramStartableFollowsPath) {
  std::string why;
  EXPECT_TRUE(program_startable("sh", &why)) << why;
  EXPECT_TRUE(program_startable("/bin/sh", &why)) << why;
  EXPECT_FALSE(program_startable("/nonexistent/renderer", &why));
  EXPECT_NE(why.find("no such file"), std::string::npos) << why;
  const auto dir = testing::make_temp_dir("lookup");
  write_text_file((dir / "plain").string(), "#!/bin/sh\n");  // not executable
  EXPECT_FALSE(program_startable((dir / "plain").string(), &why));
  EXPECT_NE(why.find("not executable"), std::string::npos) << why;
  fs::remove_all(dir);
  EXPECT_FALSE(program_startable("/tmp", &why));
  EXPECT_NE(why.find("not a regular file"), std::string::npos) << why;
  EXPECT_FALSE(program_startable("shadeproof-no-such-program", &why));
  EXPECT_NE(why.find("not found in PATH"), std::string::npos) << why;
}

// errors.md: a row per scene and configuration with the figures of summary.json, and each
// configuration's worst over the suite.
TEST_F(HarnessRun, ErrorsReportHasARowPerRenderWithItsFigures) {
  const auto suite = testing::write_tiny_suite(dir_ / "suite", gate_comparing("1e-6"));
  ASSERT_EQ(run_suite(options_for(suite, dir_ / "out")), model::kExitOk);
  const Summary s = read_summary((dir_ / "out" / "summary.json").string());
  const std::string md = read_text_file((dir_ / "out" / "errors.md").string());
  int rows = 0;
  for (const SceneRecord& scene : s.scenes) {
    EXPECT_NE(md.find("\n### " + scene.name + "\n"), std::string::npos) << scene.name;
    for (const RenderRecord& r : scene.renders) {
      std::string row = "| " + r.configuration + " | " + status_name(r.status) + " | ";
      if (r.status == RenderStatus::rendered) {
        row += format_short(r.timing.median) + " | ";
        if (r.error) row += r.error_against + " | " + format_short(r.error->at("max_abs")) +
                            " | " + format_short(r.error->at("max_ulp")) + " |";
      }
      EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
      ++rows;
    }
  }
  EXPECT_EQ(rows, 3 * 3);  // truth, cmd-half, cmd-near on each scene
  // cmd-near is 0.50000006 where the truth is 0.5 or more: its worst is a few ulps, not 0.
  const std::regex worst(R"(\| cmd-near \| 2 \| 1 \| 0 \| [^|]+ \| ([^ |]+) \| (alpha_flat|beta_phong) \|)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(md, m, worst)) << md;
  EXPECT_GT(std::stod(m[1]), 0.0);
}

// Every src= and href= of report.html that is not an anchor names a file that exists.
TEST_F(HarnessRun, ReportHtmlLinksExistAndNameEveryScene) {
  const auto suite = testing::write_tiny_suite(dir_ / "suite", gate_comparing("0"));
  run_suite(options_for(suite, dir_ / "out"));
  const std::string html = read_text_file((dir_ / "out" / "report.html").string());
  const std::regex link(R"((src|href)="([^"]*)\")");
  int links = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[2];
    if (target.rfind('#', 0) == 0) continue;
    EXPECT_EQ(target.find(':'), std::string::npos) << "not relative: " << target;
    std::string path;  // percent-decoded
    for (std::size_t i = 0; i < target.size(); ++i) {
      if (target[i] == '%' && i + 2 < target.size()) {
        path += static_cast<char>(std::stoi(target.substr(i + 1, 2), nullptr, 16));
        i += 2;
      } else {
        path += target[i];
      }
    }
    EXPECT_TRUE(fs::is_regular_file(dir_ / "out" / path)) << "broken link: " << target;
    ++links;
  }
  // At least the two cmd previews of the two scenes they render, a heatmap and a mask per
  // compared pair, and the scale (the truth's previews come on top when the reference is built).
  EXPECT_GE(links, 2 * 2 + 2 * 2 + 1);
  for (const char* scene : {"alpha_flat", "beta_phong", "gamma_trace"}) {
    EXPECT_NE(html.find("id=\"scene-" + std::string(scene) + "\""), std::string::npos) << scene;
  }
}

// junit.xml parses as XML (Python's xml.etree) with one testcase per scene and pair.
TEST_F(HarnessRun, JunitIsWellFormedWithOneCasePerPair) {
  const auto suite = testing::write_tiny_suite(dir_ / "suite", gate_comparing("0"));
  run_suite(options_for(suite, dir_ / "out"));
  expect_junit(dir_ / "out" / "junit.xml",
               "cases = r.findall('./testsuite/testcase')\n"
               "f = sum(1 for c in cases if c.find('failure') is not None)\n"
               "s = sum(1 for c in cases if c.find('skipped') is not None)\n"
               "sys.exit(0 if (len(cases), f, s) == (3, 2, 1) and r.get('failures') == '2' else 1)\n");
}

// Timings and the shard bookkeeping differ between runs; nothing else may.
std::string without_timings(Summary s) {
  s.shard.clear();
  s.merged_from.clear();
  for (SceneRecord& scene : s.scenes) {
    for (RenderRecord& r : scene.renders) r.timing = {};
  }
  return summary_to_json(s);
}

TEST_F(HarnessRun, MergedShardsEqualTheWholeRun) {
  const auto suite = testing::write_tiny_suite(dir_ / "suite", gate_comparing("0"));
  RunOptions o = options_for(suite, dir_ / "whole");
  EXPECT_EQ(run_suite(o), model::kExitFail);
  o.out_dir = (dir_ / "s1").string();
  o.shard = "1/2";
  run_suite(o);
  o.out_dir = (dir_ / "s2").string();
  o.shard = "2/2";
  run_suite(o);
  EXPECT_EQ(read_summary((dir_ / "s1" / "summary.json").string()).scenes.size(), 2u);
  EXPECT_EQ(merge_reports({(dir_ / "s1").string(), (dir_ / "s2").string()},
                          (dir_ / "merged").string(), false),
            model::kExitFail);
  const Summary whole = read_summary((dir_ / "whole" / "summary.json").string());
  const Summary merged = read_summary((dir_ / "merged" / "summary.json").string());
  EXPECT_EQ(merged.merged_from.size(), 2u);
  EXPECT_EQ(without_timings(merged), without_timings(whole));
  for (const auto& scene : merged.scenes) {
    for (const auto& r : scene.renders) {
      if (!r.preview.empty()) {
        EXPECT_TRUE(fs::exists(dir_ / "merged" / r.preview)) << r.preview;
      }
    }
  }
  // The same shard twice is refused: a scene would be counted twice.
  EXPECT_THROW(merge_reports({(dir_ / "s1").string(), (dir_ / "s1").string()},
                             (dir_ / "twice").string(), false),
               model::InputError);
  // An --out that is a file (or under one) is an I/O error naming it, not an internal one.
  write_text_file((dir_ / "a_file").string(), "x");
  for (const fs::path& out : {dir_ / "a_file", dir_ / "a_file" / "merged"}) {
    try {
      merge_reports({(dir_ / "s1").string(), (dir_ / "s2").string()}, out.string(), false);
      ADD_FAILURE() << "merged into " << out;
    } catch (const model::IoError& e) {
      EXPECT_NE(std::string(e.what()).find(out.string() + ": cannot create"), std::string::npos)
          << e.what();
    }
  }
}

// The plot comes from matplotlib or not at all: without a working interpreter the report
// says why and no image is left behind.
TEST_F(HarnessRun, PlotIsMadeOrItsAbsenceExplained) {
  const auto suite = testing::write_tiny_suite(dir_ / "suite", gate_comparing("1e-6"));
  RunOptions o = options_for(suite, dir_ / "plot");
  o.plot = true;
  run_suite(o);
  const Summary s = read_summary((dir_ / "plot" / "summary.json").string());
  if (s.plot.empty()) {
    EXPECT_FALSE(s.plot_message.empty());
  } else {
    EXPECT_TRUE(fs::is_regular_file(dir_ / "plot" / s.plot));
  }
  setenv("SHADEPROOF_PYTHON", "/nonexistent/python3", 1);
  o.out_dir = (dir_ / "noplot").string();
  run_suite(o);
  unsetenv("SHADEPROOF_PYTHON");
  const Summary none = read_summary((dir_ / "noplot" / "summary.json").string());
  EXPECT_TRUE(none.plot.empty());
  EXPECT_NE(none.plot_message.find("/nonexistent/python3"), std::string::npos) << none.plot_message;
  EXPECT_FALSE(fs::exists(dir_ / "noplot" / "error_time.png"));
  const std::string md = read_text_file((dir_ / "noplot" / "report.md").string());
  EXPECT_NE(md.find("No error-versus-time plot"), std::string::npos);
}

}  // namespace
}  // namespace shadeproof::harness
#endif
