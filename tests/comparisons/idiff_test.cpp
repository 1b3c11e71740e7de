// Our figures against OpenImageIO's idiff (Debian openimageio-tools) on the same pairs:
// mean error, RMS error, PSNR, max error and its pixel, and the verdict.
#include "compare_test_support.hpp"
#include "shadeproof/compare/comparison.hpp"
#include "shadeproof/model/image.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <regex>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace shadeproof;

constexpr const char* kIdiff = "/usr/bin/idiff";

// R, G, B only: idiff averages over every channel of the file, ours over R, G, B.
void write_rgb_exr(const std::string& path, const model::Image& image) {
  Imf::Header header(image.width, image.height);
  Imf::FrameBuffer frame;
  const std::size_t row = sizeof(float) * static_cast<std::size_t>(image.width);
  for (auto [name, plane] : {std::pair{"R", &image.r}, {"G", &image.g}, {"B", &image.b}}) {
    header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    frame.insert(name, Imf::Slice(Imf::FLOAT,
                                  reinterpret_cast<char*>(const_cast<float*>(plane->data())),
                                  sizeof(float), row));
  }
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(image.height);
}

struct IdiffResult {
  int exit_code = -1;
  std::string output;
  double mean = NAN, rms = NAN, psnr = NAN, max = NAN;
  int max_x = -1, max_y = -1;
  std::string max_channel;
};

double parse_number(const std::string& text) {
  if (text == "inf") return INFINITY;
  if (text == "nan") return NAN;
  return std::stod(text);
}

IdiffResult run_idiff(const std::string& a, const std::string& b, const std::string& options) {
  IdiffResult result;
  const std::string command =
      std::string(kIdiff) + " -v " + options + " '" + a + "' '" + b + "' 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) result.output += buffer;
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::smatch m;
  const std::string number = "([-+0-9.eEinfa]+)";
  if (std::regex_search(result.output, m, std::regex("Mean error = " + number))) {
    result.mean = parse_number(m[1]);
  }
  if (std::regex_search(result.output, m, std::regex("RMS error = " + number))) {
    result.rms = parse_number(m[1]);
  }
  if (std::regex_search(result.output, m, std::regex("Peak SNR = " + number))) {
    result.psnr = parse_number(m[1]);
  }
  if (std::regex_search(result.output, m, std::regex("Max error  = " + number))) {
    result.max = parse_number(m[1]);
  }
  if (std::regex_search(result.output, m, std::regex("@ \\((\\d+), (\\d+), (\\w+)\\)"))) {
    result.max_x = std::stoi(m[1]);
    result.max_y = std::stoi(m[2]);
    result.max_channel = m[3];
  }
  return result;
}

// idiff prints 6 significant digits (%g): equal means equal to within half a unit of the
// sixth digit of what it printed.
void expect_printed_equal(double ours, double printed, const char* what) {
  if (std::isinf(printed)) {
    EXPECT_TRUE(std::isinf(ours)) << what << ": ours " << ours;
    return;
  }
  EXPECT_NEAR(ours, printed, 5e-6 * std::abs(printed) + 1e-300) << what;
}

// A seeded pair: A uniform in [lo, hi), B = A + noise·(u − ½) on every value, plus `spikes`
// values moved by `spike`. Deterministic: mt19937 outputs are fixed by the standard.
std::pair<model::Image, model::Image> seeded_pair(unsigned seed, int w, int h, double lo,
                                                  double hi, double noise, int spikes,
                                                  double spike) {
  std::mt19937 random(seed);
  auto uniform = [&] { return static_cast<double>(random()) / 4294967296.0; };
  model::Image a = test::flat_image(w, h, 0, 0, 0);
  model::Image b = a;
  for (auto plane : {&model::Image::r, &model::Image::g, &model::Image::b}) {
    for (std::size_t i = 0; i < a.pixel_count(); ++i) {
      (a.*plane)[i] = static_cast<float>(lo + (hi - lo) * uniform());
      (b.*plane)[i] =
          static_cast<float>(static_cast<double>((a.*plane)[i]) + noise * (uniform() - 0.5));
    }
  }
  for (int k = 0; k < spikes; ++k) {
    const auto i = static_cast<std::size_t>(random() % a.pixel_count());
    b.g[i] = static_cast<float>(static_cast<double>(a.g[i]) + spike);
  }
  return {a, b};
}

struct Case {
  const char* name;
  unsigned seed;
  double lo, hi, noise;
  int spikes;
  double spike;
  const char* idiff_options;
  compare::Thresholds thresholds;
};

compare::Thresholds thresholds(double fail, double warn, double fail_percent, double hard_fail) {
  compare::Thresholds t;
  t.fail = fail;
  t.warn = warn;
  t.fail_percent = fail_percent;
  t.hard_fail = hard_fail;
  return t;
}

class AgainstIdiff : public ::testing::TestWithParam<Case> {};

TEST_P(AgainstIdiff, SameFiguresAndVerdict) {
  if (!fs::exists(kIdiff)) GTEST_SKIP() << "idiff unavailable (" << kIdiff << ")";
  const Case& c = GetParam();
  const fs::path dir = fs::path(testing::TempDir()) / ("shadeproof_idiff_" + std::string(c.name));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto [a, b] = seeded_pair(c.seed, 37, 23, c.lo, c.hi, c.noise, c.spikes, c.spike);
  const std::string pa = (dir / "a.exr").string(), pb = (dir / "b.exr").string();
  write_rgb_exr(pa, a);
  write_rgb_exr(pb, b);

  const IdiffResult idiff = run_idiff(pa, pb, c.idiff_options);
  ASSERT_FALSE(std::isnan(idiff.mean)) << idiff.output;
  const compare::Comparison ours = compare::compare_images(a, b, c.thresholds);
  expect_printed_equal(ours.colour.mean_abs, idiff.mean, "mean error");
  expect_printed_equal(ours.colour.rmse, idiff.rms, "RMS error");
  expect_printed_equal(ours.colour.psnr, idiff.psnr, "PSNR");
  expect_printed_equal(ours.colour.max_abs, idiff.max, "max error");
  if (idiff.max > 0) {
    EXPECT_EQ(ours.colour.max_abs_at.x, idiff.max_x) << idiff.output;
    EXPECT_EQ(ours.colour.max_abs_at.y, idiff.max_y) << idiff.output;
    EXPECT_EQ(std::string(1, "RGB"[ours.colour.max_abs_at.channel]), idiff.max_channel);
  }
  // idiff exits 0 PASS, 1 WARNING, 2 FAILURE.
  EXPECT_EQ(static_cast<int>(ours.verdict), idiff.exit_code) << idiff.output;
}

INSTANTIATE_TEST_SUITE_P(
    Pairs, AgainstIdiff,
    ::testing::Values(
        Case{"identical", 1, 0.0, 1.0, 0.0, 0, 0.0, "", compare::Thresholds{}},
        Case{"noise", 2, 0.0, 1.0, 1e-4, 0, 0.0, "", compare::Thresholds{}},
        Case{"hdr", 4, -4.0, 12.0, 1e-3, 3, 0.5, "-fail 0.01 -warn 0.01 -failpercent 1",
             thresholds(0.01, 0.01, 1.0, INFINITY)},
        Case{"hardfail", 6, 0.0, 1.0, 1e-7, 5, 0.25,
             "-fail 0.001 -warn 0.001 -failpercent 1 -hardfail 0.1",
             thresholds(0.001, 0.001, 1.0, 0.1)}),
    [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

}  // namespace
