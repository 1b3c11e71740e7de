// junit.xml: one testcase per scene and gated pair, as CI systems read it.
#include "shadeproof/harness/io_util.hpp"
#include "shadeproof/harness/reports.hpp"

#include <sstream>

namespace shadeproof::harness {
namespace {

// The figures a failure message carries, in a fixed order.
std::string numbers(const Metrics& m) {
  std::ostringstream out;
  for (const char* key : {"max_abs", "mean_abs", "rmse", "psnr", "max_ulp", "mean_ulp",
                          "fail_pixels", "fail_percent", "coverage_only_a", "coverage_only_b",
                          "coverage_id_differs", "ratio_max", "ratio_x", "ratio_y",
                          "ratio_channel", "ratio_over_pixels", "max_steps"}) {
    const auto it = m.find(key);
    if (it != m.end()) out << key << '=' << format_short(it->second) << ' ';
  }
  return out.str();
}

double seconds_of(const SceneRecord& scene, const std::string& configuration) {
  for (const auto& r : scene.renders) {
    if (r.configuration == configuration) return r.timing.median;
  }
  return 0.0;
}

}  // namespace

std::string junit_xml(const Summary& summary) {
  // The suites first: the root's counts are their sums (pairs, and a case per scene that
  // failed to load and per unpaired failed render).
  std::ostringstream suites;
  std::size_t all_tests = 0, all_failures = 0, all_skipped = 0;
  for (const SceneRecord& scene : summary.scenes) {
    const std::vector<const RenderRecord*> failed_renders = unpaired_failures(scene);
    std::size_t failures = (scene.error.empty() ? 0 : 1) + failed_renders.size(), skipped = 0;
    for (const PairRecord& p : scene.pairs) {
      failures += p.verdict == Verdict::fail;
      skipped += p.verdict == Verdict::skipped;
    }
    const std::size_t tests =
        scene.pairs.size() + (scene.error.empty() ? 0 : 1) + failed_renders.size();
    all_tests += tests;
    all_failures += failures;
    all_skipped += skipped;
    suites << "  <testsuite name=\"" << xml_escape(scene.name) << "\" tests=\"" << tests
           << "\" failures=\"" << failures << "\" skipped=\"" << skipped << "\">\n";
    if (!scene.error.empty()) {
      suites << "    <testcase classname=\"" << xml_escape(scene.name) << "\" name=\"load\">\n"
             << "      <failure message=\"" << xml_escape(scene.error) << "\"/>\n"
             << "    </testcase>\n";
    }
    for (const RenderRecord* r : failed_renders) {
      suites << "    <testcase classname=\"" << xml_escape(scene.name) << "\" name=\"render "
             << xml_escape(r->configuration) << "\">\n"
             << "      <failure message=\""
             << xml_escape(r->configuration + " failed to render: " + r->reason) << "\"/>\n"
             << "    </testcase>\n";
    }
    for (const PairRecord& p : scene.pairs) {
      suites << "    <testcase classname=\"" << xml_escape(scene.name) << "\" name=\""
             << xml_escape(p.a + " vs " + p.b) << "\" time=\"" << seconds_of(scene, p.a)
             << "\">\n";
      if (p.verdict == Verdict::fail) {
        std::string message;
        for (const auto& f : p.failures) message += (message.empty() ? "" : "; ") + f;
        suites << "      <failure message=\"" << xml_escape(message) << "\">"
               << xml_escape(numbers(p.metrics) + "\nwhy these thresholds: " + p.why)
               << "</failure>\n";
      } else if (p.verdict == Verdict::skipped) {
        suites << "      <skipped message=\"" << xml_escape(p.reason) << "\"/>\n";
      } else {
        suites << "      <system-out>" << xml_escape(verdict_name(p.verdict)) << ' '
               << xml_escape(numbers(p.metrics)) << "</system-out>\n";
      }
      suites << "    </testcase>\n";
    }
    suites << "  </testsuite>\n";
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"shadeproof\" tests=\"" << all_tests << "\" failures=\""
      << all_failures << "\" skipped=\"" << all_skipped << "\">\n"
      << suites.str() << "</testsuites>\n";
  return out.str();
}

}  // namespace shadeproof::harness
