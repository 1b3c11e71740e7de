// Suite discovery, sharding and the configurations of a run.
#if __has_include("shadeproof/harness/suite.hpp")
#include "shadeproof/harness/suite.hpp"

#include "harness/harness_test_util.hpp"
#include "shadeproof/harness/configuration.hpp"
#include "shadeproof/model/errors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace shadeproof::harness {
namespace {

std::vector<SuiteScene> named(int count) {
  std::vector<SuiteScene> scenes;
  for (int i = 0; i < count; ++i) {
    const std::string name = "scene_" + std::to_string(1000 + i);
    scenes.push_back({name, name + ".json"});
  }
  return scenes;
}

TEST(HarnessShard, ParsesIOfN) {
  const Shard s = parse_shard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(s.text(), "2/5");
  for (const char* bad : {"0/3", "4/3", "1/0", "2", "a/b", "1/2/3", "/2", "1/", "-1/2", " 1/2"}) {
    EXPECT_THROW(parse_shard(bad), model::InputError) << bad;
  }
}

// For every shard count, the shards are disjoint, their union is the suite, their sizes
// differ by at most one, and scene k is in shard (k mod N) + 1.
TEST(HarnessShard, ShardsPartitionTheSuiteExactly) {
  const auto scenes = named(24);
  for (int n = 1; n <= 30; ++n) {
    std::multiset<std::string> seen;
    std::size_t smallest = scenes.size(), largest = 0;
    for (int i = 1; i <= n; ++i) {
      const auto part = shard_scenes(scenes, {i, n});
      smallest = std::min(smallest, part.size());
      largest = std::max(largest, part.size());
      for (const auto& s : part) seen.insert(s.name);
      for (std::size_t j = 0; j < part.size(); ++j) {
        const auto k = static_cast<std::size_t>(i - 1) + j * static_cast<std::size_t>(n);
        EXPECT_EQ(part[j].name, scenes[k].name);
      }
    }
    EXPECT_EQ(seen.size(), scenes.size()) << n;
    for (const auto& s : scenes) EXPECT_EQ(seen.count(s.name), 1u) << s.name << " n=" << n;
    EXPECT_LE(largest - smallest, 1u) << n;
  }
}

TEST(HarnessSuite, DiscoversScenesSortedWithoutTheGate) {
  const auto dir = testing::make_temp_dir("suite");
  for (const char* name : {"zeta", "alpha", "Mid", "beta"}) {
    write_text_file((dir / (std::string(name) + ".json")).string(), "{}");
  }
  write_text_file((dir / "notes.txt").string(), "not a scene");
  write_text_file((dir / "gate.json").string(), "{}");
  const Suite suite = discover_suite(dir.string());
  std::vector<std::string> names;
  for (const auto& s : suite.scenes) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"Mid", "alpha", "beta", "zeta"}));
  EXPECT_EQ(suite.gate_path, (dir / "gate.json").string());
  std::filesystem::remove(dir / "gate.json");
  EXPECT_THROW(discover_suite(dir.string()), model::InputError);
  EXPECT_THROW(discover_suite((dir / "missing").string()), model::InputError);
  std::filesystem::remove_all(dir);
}

std::vector<std::string> names_of(const std::vector<Configuration>& configurations) {
  std::vector<std::string> names;
  for (const auto& c : configurations) names.push_back(c.name);
  return names;
}

TEST(HarnessConfigurations, DefaultSetAtTheDefaultTruth) {
  const auto c = make_configurations({"reference", "fast"}, 113, {});
  EXPECT_EQ(names_of(c), (std::vector<std::string>{"truth", "reference-24", "reference-53",
                                                   "reference-64", "reference-f32in",
                                                   "fast-accurate", "fast-fast"}));
  EXPECT_EQ(c[0].precision_bits, 113);
  EXPECT_TRUE(c[4].inputs_float32);
  EXPECT_EQ(c[4].precision_bits, kFloat32InputsPrecision);
  EXPECT_TRUE(c[6].fast_mode);
  EXPECT_FALSE(c[5].fast_mode);
}

TEST(HarnessConfigurations, HigherTruthAddsFloat128AndAliasesItsOwnPrecision) {
  const auto c = make_configurations({"reference"}, 200, {});
  EXPECT_EQ(names_of(c), (std::vector<std::string>{"truth", "reference-24", "reference-53",
                                                   "reference-64", "reference-113",
                                                   "reference-f32in"}));
  EXPECT_EQ(canonical_name("reference-113", 113), "truth");
  EXPECT_EQ(canonical_name("reference-113", 200), "reference-113");
  EXPECT_EQ(names_of(make_configurations({"reference-113"}, 113, {})),
            (std::vector<std::string>{"truth"}));
  EXPECT_EQ(names_of(make_configurations({"truth"}, 113, {})),
            (std::vector<std::string>{"truth"}));
}

TEST(HarnessConfigurations, CommandBackendsAndRefusals) {
  const auto c = make_configurations({}, 113, {"cmd:render {scene} {out}",
                                               "mine=cmd:other --x {scene} -o {out}"});
  EXPECT_EQ(names_of(c), (std::vector<std::string>{"truth", "cmd", "cmd-mine"}));
  EXPECT_EQ(c[2].command, "other --x {scene} -o {out}");
  // mesa brings both Gallium drivers; a user's shaders come as NAME=mesa-glsl:FRAG[,VERT].
  EXPECT_EQ(names_of(make_configurations({"mesa"}, 113, {})),
            (std::vector<std::string>{"truth", "mesa-llvmpipe", "mesa-softpipe"}));
  const auto shader = make_configurations({}, 113, {"mine=mesa-glsl:a.frag,b.vert"});
  ASSERT_EQ(names_of(shader), (std::vector<std::string>{"truth", "glsl-mine"}));
  EXPECT_EQ(shader[1].fragment_shader, "a.frag");
  EXPECT_EQ(shader[1].vertex_shader, "b.vert");
  EXPECT_EQ(shader[1].gl_driver, "llvmpipe");
  for (const char* bad : {"mesa-glsl:a.frag", "mine=mesa-glsl:", "mine=mesa-glsl:a.frag,",
                          "Bad=mesa-glsl:a.frag"}) {
    EXPECT_THROW(make_configurations({}, 113, {bad}), model::InputError) << bad;
  }
  EXPECT_THROW(make_configurations({}, 113, {"m=mesa-glsl:a.frag", "m=mesa-glsl:b.frag"}),
               model::InputError);
  // povray brings the truth in raycast visibility it is compared with.
  EXPECT_EQ(names_of(make_configurations({"povray"}, 113, {})),
            (std::vector<std::string>{"truth", "povray", "reference-raycast"}));
  EXPECT_THROW(make_configurations({}, 113, {"render {scene} {out}"}), model::InputError);
  EXPECT_THROW(make_configurations({}, 113, {"cmd:render {scene}"}), model::InputError);
  EXPECT_THROW(make_configurations({}, 113, {"Bad Name=cmd:r {scene} {out}"}), model::InputError);
  EXPECT_THROW(make_configurations({}, 113, {"cmd:a {scene} {out}", "cmd:b {scene} {out}"}),
               model::InputError);
  for (const char* name : {"truth", "reference-24", "reference-200", "reference-f32in",
                           "fast-accurate", "fast-fast", "cmd", "cmd-mine", "povray",
                           "reference-raycast", "mesa-llvmpipe", "mesa-softpipe", "glsl-mine"}) {
    EXPECT_TRUE(is_configuration_name(name)) << name;
  }
  for (const char* name : {"reference", "reference-8", "reference-x", "fast", "cmd-", "cmd-A",
                           "mesa", "glsl-", "glsl-A"}) {
    EXPECT_FALSE(is_configuration_name(name)) << name;
  }
}

}  // namespace
}  // namespace shadeproof::harness
#endif
