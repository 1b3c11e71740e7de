// report.md: the totals and what failed, short enough for a pull-request comment.
#include "shadeproof/harness/io_util.hpp"
#include "shadeproof/harness/reports.hpp"

#include <map>
#include <sstream>

namespace shadeproof::harness {
namespace {

constexpr int kMaxListed = 30;  // failing pairs listed; the rest are counted

std::string metric(const Metrics& m, const char* key) {
  const auto it = m.find(key);
  return it == m.end() ? "–" : format_short(it->second);
}

// '|' would end a table cell.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

// Verdicts per kind of pair ("fast-accurate vs reference-f32in", "povray vs
// reference-raycast", …), so each backend's results stand beside the others'; a skipped
// pair's first reason is kept (POV-Ray unavailable, not expressible).
std::string pairs_table(const Summary& s) {
  struct Count { int pass = 0, warn = 0, fail = 0, skipped = 0; std::string reason; };
  std::map<std::string, Count> counts;
  for (const SceneRecord& scene : s.scenes) {
    for (const PairRecord& p : scene.pairs) {
      Count& c = counts[p.a + " vs " + p.b];
      switch (p.verdict) {
        case Verdict::pass: ++c.pass; break;
        case Verdict::warn: ++c.warn; break;
        case Verdict::fail: ++c.fail; break;
        case Verdict::skipped:
          ++c.skipped;
          if (c.reason.empty()) c.reason = p.reason;
          break;
      }
    }
  }
  if (counts.empty()) return {};
  std::ostringstream out;
  out << "| pair | passed | warned | failed | skipped | e.g. skipped because |\n"
      << "|---|---|---|---|---|---|\n";
  for (const auto& [name, c] : counts) {
    out << "| " << cell(name) << " | " << c.pass << " | " << c.warn << " | " << c.fail << " | "
        << c.skipped << " | " << cell(c.reason.substr(0, 160)) << " |\n";
  }
  return out.str() + "\n";
}

// Floor-ratio pairs: per kind of pair, the worst ratio over the scenes, where it is and how
// many pixels passed max-ratio (summed), so the margin of the gate is visible.
std::string ratio_table(const Summary& s) {
  struct Worst { double ratio = -1; std::string scene; const PairRecord* pair = nullptr; double over = 0; };
  std::map<std::string, Worst> worst;
  for (const SceneRecord& scene : s.scenes) {
    for (const PairRecord& p : scene.pairs) {
      const auto it = p.metrics.find("ratio_max");
      if (p.thresholds.floor.empty() || it == p.metrics.end()) continue;
      Worst& w = worst[p.a + " vs " + p.b + " (floor " + p.thresholds.floor + ")"];
      w.over += p.metrics.count("ratio_over_pixels") ? p.metrics.at("ratio_over_pixels") : 0;
      if (!(it->second <= w.ratio)) w = {it->second, scene.name, &p, w.over};
    }
  }
  if (worst.empty()) return {};
  std::ostringstream out;
  out << "| floor-ratio pair | worst ratio | max-ratio | scene | pixel | channel | pixels over, all scenes |\n"
      << "|---|---|---|---|---|---|---|\n";
  for (const auto& [name, w] : worst) {
    const Metrics& m = w.pair->metrics;
    const int channel = static_cast<int>(m.count("ratio_channel") ? m.at("ratio_channel") : -1);
    out << "| " << cell(name) << " | " << metric(m, "ratio_max") << " | "
        << format_short(w.pair->thresholds.max_ratio.value_or(0)) << " | " << cell(w.scene)
        << " | (" << metric(m, "ratio_x") << ", " << metric(m, "ratio_y") << ") | "
        << (channel >= 0 && channel < 3 ? std::string(1, "RGB"[channel]) : std::string("–"))
        << " | " << format_short(w.over) << " |\n";
  }
  return out.str() + "\n";
}

}  // namespace

std::string totals_line(const Summary& s) {
  const auto& t = s.totals;
  std::ostringstream out;
  out << t.scenes << " scenes, " << t.pairs << " gated pairs: " << t.passed << " passed, "
      << t.warned << " warned, " << t.failed << " failed, " << t.skipped
      << " skipped (skipped pairs are not passes)";
  int load = 0, render = 0;
  for (const SceneRecord& scene : s.scenes) {
    load += !scene.error.empty();
    render += !unpaired_failures(scene).empty();
  }
  if (load > 0) out << "; " << load << " scenes failed to load";
  if (render > 0) out << "; " << render << " scenes failed by a render no pair names";
  return out.str();
}

std::string markdown_report(const Summary& s) {
  std::ostringstream out;
  out << "## shadeproof: " << (s.exit_code == 0 ? "gate passed" : "**gate FAILED**") << "\n\n";
  out << totals_line(s) << ".";
  if (!s.shard.empty()) out << " Shard " << s.shard << ".";
  if (!s.merged_from.empty()) out << " Merged from " << s.merged_from.size() << " shards.";
  out << " Truth: the reference at " << s.truth_bits << " bits.\n\n";
  out << pairs_table(s);
  out << ratio_table(s);

  int listed = 0, unlisted = 0;
  std::ostringstream rows;
  for (const SceneRecord& scene : s.scenes) {
    if (!scene.error.empty()) {
      if (listed++ < kMaxListed) rows << "| " << cell(scene.name) << " | load | – | – | – | " << cell(scene.error) << " |\n";
      else ++unlisted;
    }
    for (const RenderRecord* r : unpaired_failures(scene)) {
      if (listed++ < kMaxListed) {
        rows << "| " << cell(scene.name) << " | render " << cell(r->configuration)
             << " | – | – | – | " << cell(r->configuration + " failed to render: " + r->reason)
             << " |\n";
      } else {
        ++unlisted;
      }
    }
    for (const PairRecord& p : scene.pairs) {
      if (p.verdict != Verdict::fail) continue;
      if (listed++ >= kMaxListed) {
        ++unlisted;
        continue;
      }
      std::string why;
      for (const auto& f : p.failures) why += (why.empty() ? "" : "; ") + f;
      rows << "| " << cell(scene.name) << " | " << cell(p.a + " vs " + p.b) << " | "
           << metric(p.metrics, "max_abs") << " | " << metric(p.metrics, "max_ulp") << " | "
           << metric(p.metrics, "rmse") << " | " << cell(why) << " |\n";
    }
  }
  if (listed > 0) {
    out << "| scene | pair | max abs | max ulp | RMSE | why it failed |\n"
        << "|---|---|---|---|---|---|\n"
        << rows.str();
    if (unlisted > 0) out << "\n… and " << unlisted << " more failures (report.html).\n";
  }
  if (!s.plot_message.empty()) out << "\nNo error-versus-time plot: " << s.plot_message << "\n";
  out << "\nDetails: report.html, summary.json, junit.xml.\n";
  return out.str();
}

}  // namespace shadeproof::harness
