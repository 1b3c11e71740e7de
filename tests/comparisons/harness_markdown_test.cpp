// report.md's tables of floor-ratio and steps pairs: per kind of pair the worst figure over the
// scenes, where it is and the pixels over the limit summed, every row with its header's columns.
#include "shadeproof/harness/reports.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

namespace shadeproof::harness {
namespace {

PairRecord pair(const std::string& a, const std::string& b, Metrics metrics) {
  PairRecord p;
  p.a = a;
  p.b = b;
  p.verdict = Verdict::pass;
  p.metrics = std::move(metrics);
  return p;
}

// The lines of `md` from the one starting with `header` to the first empty line.
std::vector<std::string> table(const std::string& md, const std::string& header) {
  std::vector<std::string> lines;
  const auto at = md.find("\n" + header);
  if (at == std::string::npos) return lines;
  std::istringstream in(md.substr(at + 1));
  for (std::string line; std::getline(in, line) && !line.empty();) lines.push_back(line);
  return lines;
}

TEST(HarnessMarkdown, WorstTablesOfRatioAndStepsPairs) {
  Summary s;
  s.configurations = {{"truth", "t"}, {"fast-fast", "f"}, {"povray", "p"},
                      {"reference-raycast", "r"}};
  for (const auto& [name, ratio, steps, over] :
       {std::tuple{"alpha", 3.0, 0.25, 1.0}, std::tuple{"beta", 7.5, 1.107, 2.0}}) {
    SceneRecord scene;
    scene.name = name;
    PairRecord ratio_pair = pair("fast-fast", "truth",
                                 {{"ratio_max", ratio}, {"ratio_x", 4}, {"ratio_y", 5},
                                  {"ratio_channel", 1}, {"ratio_over_pixels", over}});
    ratio_pair.thresholds.floor = "reference-f32in";
    ratio_pair.thresholds.max_ratio = 16;
    PairRecord steps_pair = pair("povray", "reference-raycast",
                                 {{"max_steps", steps}, {"max_steps_x", 6}, {"max_steps_y", 7},
                                  {"max_steps_channel", 0}, {"max_steps_a", 0.25},
                                  {"max_steps_b", 0.5}, {"fail_pixels", over}});
    steps_pair.thresholds.fail_steps = 1.5;
    scene.pairs = {ratio_pair, steps_pair};
    s.scenes.push_back(scene);
  }
  tally(s);
  const std::string md = markdown_report(s);
  const auto ratio = table(md, "| floor-ratio pair |");
  ASSERT_EQ(ratio.size(), 3u) << md;
  EXPECT_EQ(ratio[2], "| fast-fast vs truth (floor reference-f32in) | 7.5 | 16 | beta | (4, 5) | G | 3 |");
  const auto steps = table(md, "| steps pair |");
  ASSERT_EQ(steps.size(), 3u) << md;
  EXPECT_EQ(steps[2], "| povray vs reference-raycast | 1.107 | 1.5 | beta | (6, 7) | R | 0.25 | 0.5 | 3 |");
  for (const auto* t : {&ratio, &steps}) {
    const auto columns = [](const std::string& line) { return std::count(line.begin(), line.end(), '|'); };
    for (const std::string& line : *t) EXPECT_EQ(columns(line), columns((*t)[0])) << line;
  }
}

}  // namespace
}  // namespace shadeproof::harness
