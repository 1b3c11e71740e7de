// Users' shaders: refused with the file and line when they do not compile, killed at the time
// limit when they hang, and held to the truth by the gate: the correct example passes, the one
// with the classic bug fails with a report that points at pixels.
#include "cli_test_support.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

namespace shadeproof::test {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path dir;
  Scratch() {
    dir = fs::temp_directory_path() /
          ("shadeproof-mesa-test-" + std::to_string(::getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

const std::string kScene = std::string(SHADEPROOF_SCENES_DIR) + "/phong_sphere.json";
const std::string kExamples = SHADEPROOF_EXAMPLES_DIR;

TEST(MesaUserShader, ACompileErrorNamesTheFileAndTheLine) {
  Scratch s;
  const std::string frag = s.write("broken.frag",
                                   "#version 330 compatibility\n"
                                   "void main() {\n"
                                   "  sp_colour = vec4(undeclared_name, 1.0);\n"
                                   "}\n");
  const std::string out = (s.dir / "out.exr").string();
  const CliRun run = run_shadeproof(
      "render", "--backend mesa --fragment-shader '" + frag + "' '" + kScene + "' -o '" + out + "'");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(frag + ": line 3: GLSL error"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
}

// Files that are no shader are refused before any process starts, naming the file and the
// option, and nothing is written.
TEST(MesaUserShader, FilesThatAreNoShaderAreRefused) {
  Scratch s;
  const std::string out = (s.dir / "out.exr").string();
  const std::string good = kExamples + "/blinn_phong.frag";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--fragment-shader '" + s.write("empty.frag", "  \n") + "'", "the shader is empty"},
      {"--fragment-shader '" + s.write("nul.frag", std::string("void main() {}\0x", 16)) + "'",
       "a NUL byte"},
      {"--fragment-shader '" + s.write("big.frag", std::string(1 << 21, ' ')) + "'",
       "more than the 1048576 a GLSL shader may have"},
      {"--vertex-shader '" + good + "'", "a vertex shader needs a fragment shader"},
      {"--fragment-shader '" + good + "' --backend fast", "belong to the mesa backend"},
  };
  for (const auto& [options, problem] : cases) {
    const std::string backend = options.find("--backend") == std::string::npos ? "--backend mesa " : "";
    const CliRun run = run_shadeproof("render", backend + options + " '" + kScene + "' -o '" + out + "'");
    EXPECT_EQ(run.exit_code, 2) << options << "\n" << run.output;
    EXPECT_NE(run.output.find(problem), std::string::npos) << options << "\n" << run.output;
    EXPECT_FALSE(fs::exists(out)) << options;
  }
}

// A render past the time limit is killed, with the child and everything it started. A
// shader cannot hang llvmpipe for good (it ends every loop after 65535 iterations), so the
// limit is set below what making the context and compiling the shader take (> 50 ms).
TEST(MesaUserShader, ARenderPastTheTimeLimitIsKilled) {
  Scratch s;
  const std::string out = (s.dir / "out.exr").string();
  const CliRun run = run_shadeproof("render", "--backend mesa --timeout 0.005 --fragment-shader '" +
                                                  kExamples + "/blinn_phong.frag' '" + kScene +
                                                  "' -o '" + out + "'");
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("killed after"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(MesaUserShader, NotExpressibleScenesExitFour) {
  Scratch s;
  const CliRun run = run_shadeproof(
      "render", "--backend mesa '" + std::string(SHADEPROOF_SCENES_DIR) +
                    "/analytic_sphere.json' -o '" + (s.dir / "out.exr").string() + "'");
  EXPECT_EQ(run.exit_code, 4) << run.output;
  EXPECT_NE(run.output.find("analytic sphere"), std::string::npos) << run.output;
}

// The two commands of the README: the correct Blinn–Phong example passes the gate, the one
// whose halfway vector is not normalised fails it at the highlight.
TEST(MesaUserShader, TheGatePassesTheCorrectExampleAndFailsTheBuggyOne) {
  Scratch s;
  const std::string suite = std::string(SHADEPROOF_MESA_TEST_DATA) + "/shader_suite";
  auto run_with = [&](const std::string& shader, const std::string& out) {
    return run_shadeproof("run", "--suite '" + suite + "' --out '" + out +
                                     "' --backends reference-f32in --backend 'mine=mesa-glsl:" +
                                     kExamples + "/" + shader + "' --require mesa --quiet");
  };
  const CliRun good = run_with("blinn_phong.frag", (s.dir / "good").string());
  EXPECT_EQ(good.exit_code, 0) << good.output;
  const CliRun bad = run_with("blinn_phong_unnormalised_halfway.frag", (s.dir / "bad").string());
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  std::ifstream report(s.dir / "bad" / "report.md");
  const std::string text((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("glsl-mine"), std::string::npos);
  EXPECT_NE(text.find("worst"), std::string::npos) << "the failure names its worst pixel";
  EXPECT_NE(text.find(" at ("), std::string::npos) << "and where it is";
}

}  // namespace
}  // namespace shadeproof::test
