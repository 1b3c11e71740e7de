// report.html: one self-contained page (inline CSS, no script, no external resource); every
// image a relative link into the output directory, so it works opened from the file system.
#include "shadeproof/harness/io_util.hpp"
#include "shadeproof/harness/pair_compare.hpp"
#include "shadeproof/harness/reports.hpp"

#include <array>
#include <map>
#include <sstream>

namespace shadeproof::harness {
namespace {

const char* kStyle = R"(body{font-family:sans-serif;margin:1.5em;max-width:110em;color:#222}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #bbb;padding:2px 6px;
text-align:right;font-variant-numeric:tabular-nums}th{background:#eee}td.l,th.l{text-align:left}
.pass{color:#060}.warn{color:#a60}.fail{color:#b00;font-weight:bold}.skipped{color:#666}
figure{display:inline-block;margin:4px;vertical-align:top;text-align:center}
figure img{image-rendering:pixelated;width:192px;border:1px solid #999}
figcaption{font-size:80%;max-width:192px;overflow-wrap:anywhere}
section{border-top:2px solid #ccc;margin-top:1.5em}.why{font-size:85%;color:#444}
.scale img{width:256px;height:14px;border:1px solid #999;vertical-align:middle})";

// A relative URL: every byte outside [A-Za-z0-9._~/-] percent-encoded.
std::string url(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                       (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '~' ||
                       c == '/' || c == '-';
    if (plain) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::string anchor(const std::string& scene) { return "scene-" + url(scene); }

std::string verdict_span(Verdict v) {
  return std::string("<span class=\"") + verdict_name(v) + "\">" + verdict_name(v) + "</span>";
}

std::string metric(const Metrics& m, const char* key) {
  const auto it = m.find(key);
  return it == m.end() ? "–" : format_short(it->second);
}

std::string figure(const std::string& src, const std::string& caption) {
  return "<figure><img src=\"" + url(src) + "\" alt=\"" + xml_escape(caption) +
         "\"><figcaption>" + xml_escape(caption) + "</figcaption></figure>";
}

// Verdicts per kind of pair, so POV-Ray's results stand beside fast-vs-reference.
void pairs_by_kind(std::ostringstream& out, const Summary& s) {
  std::map<std::string, std::array<int, 4>> counts;  // pass, warn, fail, skipped
  for (const SceneRecord& scene : s.scenes)
    for (const PairRecord& p : scene.pairs) ++counts[p.a + " vs " + p.b][static_cast<int>(p.verdict)];
  if (counts.empty()) return;
  out << "<table><tr><th class=l>pair</th><th>passed</th><th>warned</th><th>failed</th>"
         "<th>skipped (not passes)</th></tr>\n";
  for (const auto& [name, c] : counts) {
    out << "<tr><td class=l>" << xml_escape(name) << "</td><td>" << c[0] << "</td><td>" << c[1]
        << "</td><td>" << c[2] << "</td><td>" << c[3] << "</td></tr>\n";
  }
  out << "</table>\n";
}

void summary_section(std::ostringstream& out, const Summary& s) {
  const auto& t = s.totals;
  out << "<h1>shadeproof report: " << (s.exit_code == 0 ? verdict_span(Verdict::pass)
                                                         : verdict_span(Verdict::fail))
      << "</h1>\n<p>Suite <code>" << xml_escape(s.suite) << "</code>, gate <code>"
      << xml_escape(s.gate) << "</code>, truth: the reference at " << s.truth_bits
      << " bits.";
  if (!s.shard.empty()) out << " Shard " << xml_escape(s.shard) << ".";
  if (!s.merged_from.empty()) out << " Merged from " << s.merged_from.size() << " shard reports.";
  out << "</p>\n<table><tr><th>scenes</th><th>pairs</th><th>passed</th><th>warned</th>"
         "<th>failed</th><th>skipped (not passes)</th></tr><tr><td>"
      << t.scenes << "</td><td>" << t.pairs << "</td><td>" << t.passed << "</td><td>" << t.warned
      << "</td><td>" << t.failed << "</td><td>" << t.skipped << "</td></tr></table>\n";
  pairs_by_kind(out, s);
  out << "<table><tr><th class=l>configuration</th><th class=l>what it is</th></tr>\n";
  for (const auto& c : s.configurations) {
    out << "<tr><td class=l>" << xml_escape(c.name) << "</td><td class=l>" << xml_escape(c.label)
        << "</td></tr>\n";
  }
  out << "</table>\n<h2>Error against run time</h2>\n";
  if (!s.plot.empty()) {
    out << "<p><img src=\"" << url(s.plot) << "\" alt=\"error versus time, all scenes\"></p>\n";
  } else {
    out << "<p>No plot: " << xml_escape(s.plot_message) << "</p>\n";
  }
  out << "<h2>Scenes</h2>\n<table><tr><th class=l>scene</th><th>verdict</th></tr>\n";
  for (const SceneRecord& scene : s.scenes) {
    out << "<tr><td class=l><a href=\"#" << anchor(scene.name) << "\">" << xml_escape(scene.name)
        << "</a></td><td>" << verdict_span(scene.verdict) << "</td></tr>\n";
  }
  out << "</table>\n<p class=scale>Heatmaps: the largest channel error per pixel on a log "
         "scale over six decades below the pair's max error, low <img "
         "src=\"assets/heatmap_scale.png\" alt=\"colour scale\"> high (the ends are given "
         "under each heatmap; black: exact; dark blue: not compared, coverage differs). "
         "Coverage masks (b is the reference, a the image under test): grey both, red only "
         "in b, blue only in a, yellow another primitive; interior differences bright, edge "
         "ones dim.</p>\n";
}

void renders_table(std::ostringstream& out, const SceneRecord& scene) {
  out << "<table><tr><th class=l>configuration</th><th class=l>status</th><th>median s</th>"
         "<th>min s</th><th>max s</th><th>max abs vs truth</th><th>RMSE</th><th>max ulp</th>"
         "<th>coverage differs</th></tr>\n";
  for (const RenderRecord& r : scene.renders) {
    out << "<tr><td class=l>" << xml_escape(r.configuration) << "</td><td class=l>"
        << status_name(r.status);
    if (!r.reason.empty()) out << ": " << xml_escape(r.reason);
    out << "</td>";
    if (r.status == RenderStatus::rendered) {
      out << "<td>" << format_short(r.timing.median) << "</td><td>" << format_short(r.timing.min)
          << "</td><td>" << format_short(r.timing.max) << "</td>";
    } else {
      out << "<td>–</td><td>–</td><td>–</td>";
    }
    if (r.error) {
      const Metrics& m = *r.error;
      auto get = [&](const char* k) { const auto it = m.find(k); return it == m.end() ? 0.0 : it->second; };
      out << "<td>" << metric(m, "max_abs") << "</td><td>" << metric(m, "rmse") << "</td><td>"
          << metric(m, "max_ulp") << "</td><td>"
          << format_short(get("coverage_only_a") + get("coverage_only_b") + get("coverage_id_differs"))
          << "</td>";
    } else {
      out << "<td>–</td><td>–</td><td>–</td><td>–</td>";
    }
    out << "</tr>\n";
  }
  out << "</table>\n";
}

void pair_block(std::ostringstream& out, const PairRecord& p) {
  out << "<h4>" << xml_escape(p.a) << " vs " << xml_escape(p.b) << ": " << verdict_span(p.verdict)
      << "</h4>\n";
  if (!p.reason.empty()) out << "<p>" << xml_escape(p.reason) << "</p>\n";
  for (const auto& f : p.failures) out << "<p class=fail>" << xml_escape(f) << "</p>\n";
  for (const auto& w : p.warnings) out << "<p class=warn>" << xml_escape(w) << "</p>\n";
  if (!p.heatmap.empty()) {
    out << figure(p.heatmap, "error heatmap, " + metric(p.metrics, "heatmap_low") + " … " +
                                 metric(p.metrics, "heatmap_high"));
  }
  if (!p.coverage_mask.empty()) out << figure(p.coverage_mask, "coverage mask");
  if (!p.metrics.empty()) {
    out << "<table><tr>";
    static const char* keys[] = {"max_abs", "mean_abs", "rmse", "psnr", "max_ulp", "mean_ulp",
                                 "max_relative", "fail_pixels", "fail_percent", "warn_pixels",
                                 "coverage_only_a", "coverage_only_b", "coverage_id_differs",
                                 "coverage_edge"};
    for (const char* k : keys) out << "<th>" << k << "</th>";
    out << "</tr><tr>";
    for (const char* k : keys) out << "<td>" << metric(p.metrics, k) << "</td>";
    out << "</tr></table>\n";
    if (p.metrics.count("ratio_max")) {
      out << "<table><tr>";
      static const char* ratio_keys[] = {"ratio_max", "ratio_x", "ratio_y", "ratio_channel",
                                         "ratio_a", "ratio_truth", "ratio_floor",
                                         "ratio_over_pixels", "ratio_compared_pixels"};
      for (const char* k : ratio_keys) out << "<th>" << k << "</th>";
      out << "</tr><tr>";
      for (const char* k : ratio_keys) out << "<td>" << metric(p.metrics, k) << "</td>";
      out << "</tr></table>\n";
    }
    if (p.thresholds.fail_steps && p.metrics.count("max_steps")) {
      out << "<table><tr>";
      static const char* steps_keys[] = {"max_steps", "max_steps_x", "max_steps_y",
                                         "max_steps_channel", "max_steps_a", "max_steps_b"};
      for (const char* k : steps_keys) out << "<th>" << k << "</th>";
      out << "</tr><tr>";
      for (const char* k : steps_keys) out << "<td>" << metric(p.metrics, k) << "</td>";
      out << "</tr></table>\n";
    }
  }
  const Thresholds& t = p.thresholds;
  if (!t.floor.empty()) {
    out << "<p class=why>Thresholds: |a − b| / (" << format_short(t.floor_factor) << "·|"
        << xml_escape(t.floor) << " − b| + " << format_short(t.floor_ulp)
        << " ulp(b)) ≤ max-ratio " << format_short(t.max_ratio.value_or(0))
        << ", allow-failures " << t.allow_failures << ", allow-coverage " << t.allow_coverage
        << ". Why: " << xml_escape(p.why) << "</p>\n";
    return;
  }
  if (t.fail_steps) {
    out << "<p class=why>Thresholds: |a − b| ≤ " << format_short(*t.fail_steps)
        << " of a's own output steps (one threshold per value), failpercent "
        << format_short(t.failpercent);
    if (t.warn_steps) out << ", warn-steps " << format_short(*t.warn_steps);
    out << ", allow-failures " << t.allow_failures << ", allow-coverage " << t.allow_coverage
        << ". Why: " << xml_escape(p.why) << "</p>\n";
    return;
  }
  out << "<p class=why>Thresholds: fail " << format_short(t.fail) << ", failpercent "
      << format_short(t.failpercent);
  if (t.failrelative > 0) out << ", failrelative " << format_short(t.failrelative);
  if (t.hardfail) out << ", hardfail " << format_short(*t.hardfail);
  if (t.fail_ulp) out << ", fail-ulp " << *t.fail_ulp;
  if (t.warn) out << ", warn " << format_short(*t.warn);
  out << ", allow-failures " << t.allow_failures << ", allow-coverage " << t.allow_coverage
      << ". Why: " << xml_escape(p.why) << "</p>\n";
}

}  // namespace

std::string html_report(const Summary& s) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<title>shadeproof report</title><style>"
      << kStyle << "</style></head><body>\n";
  summary_section(out, s);
  for (const SceneRecord& scene : s.scenes) {
    out << "<section id=\"" << anchor(scene.name) << "\"><h2>" << xml_escape(scene.name) << ": "
        << verdict_span(scene.verdict) << "</h2>\n<p>" << xml_escape(scene.file) << ", "
        << scene.width << "×" << scene.height << "</p>\n";
    if (!scene.error.empty()) out << "<p class=fail>" << xml_escape(scene.error) << "</p>\n";
    out << "<div>";
    for (const RenderRecord& r : scene.renders) {
      if (!r.preview.empty()) out << figure(r.preview, r.configuration);
    }
    out << "</div>\n<h3>Error against the truth and run time</h3>\n";
    renders_table(out, scene);
    if (!scene.plot.empty()) out << figure(scene.plot, "error versus time");
    out << "<h3>Gated pairs</h3>\n";
    if (scene.pairs.empty()) out << "<p>No pair gates this scene.</p>\n";
    for (const PairRecord& p : scene.pairs) pair_block(out, p);
    out << "</section>\n";
  }
  out << "</body></html>\n";
  return out.str();
}

}  // namespace shadeproof::harness
