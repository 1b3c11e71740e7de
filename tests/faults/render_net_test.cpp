// The net under every backend (docs/robustness.md): `render` never writes an image with a
// NaN or infinite colour. The clean build never makes one for a scene the loader accepts; a
// fault does (reflect-sign on stiff_shininess_1e4 in the fast mode), and the render then ends
// with exit 70 — a defect of the backend — naming the count and the first pixel, and
// nothing is written.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string stderr_text;
};

Result render(const std::string& fault, const fs::path& out) {
  const fs::path log = out.parent_path() / "stderr.txt";
  const std::string command = "SHADEPROOF_FAULT=" + fault + " " + SHADEPROOF_FAULTY_CLI +
                              " render " + SHADEPROOF_SCENE_DIR +
                              "/stiff_shininess_1e4.json --backend fast --mode fast -q -o " +
                              out.string() + " 2> " + log.string();
  const int status = std::system(command.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  if (FILE* f = std::fopen(log.c_str(), "r")) {
    char buffer[4096];
    r.stderr_text.assign(buffer, std::fread(buffer, 1, sizeof buffer, f));
    std::fclose(f);
  }
  return r;
}

TEST(RenderNet, ANonFiniteColourIsAnInternalErrorAndNothingIsWritten) {
  const fs::path dir = fs::temp_directory_path() / "shadeproof_render_net_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Result clean = render("none", dir / "clean.exr");
  EXPECT_EQ(clean.code, 0) << clean.stderr_text;
  EXPECT_TRUE(fs::exists(dir / "clean.exr"));

  const Result faulty = render("reflect-sign", dir / "faulty.exr");
  EXPECT_EQ(faulty.code, 70) << faulty.stderr_text;
  EXPECT_NE(faulty.stderr_text.find("pixels have a NaN or infinite colour, the first at x "),
            std::string::npos)
      << faulty.stderr_text;
  EXPECT_FALSE(fs::exists(dir / "faulty.exr"));
  fs::remove_all(dir);
}

}  // namespace
