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

}  // namespace

std::string markdown_report(const Summary& s) {
  std::ostringstream out;
  const auto& t = s.totals;
  out << "## shadeproof: " << (s.exit_code == 0 ? "gate passed" : "**gate FAILED**") << "\n\n";
  out << t.scenes << " scenes, " << t.pairs << " gated pairs: " << t.passed << " passed, "
      << t.warned << " warned, " << t.failed << " failed, " << t.skipped
      << " skipped (skipped pairs are not passes).";
  if (!s.shard.empty()) out << " Shard " << s.shard << ".";
  if (!s.merged_from.empty()) out << " Merged from " << s.merged_from.size() << " shards.";
  out << " Truth: the reference at " << s.truth_bits << " bits.\n\n";
  out << pairs_table(s);

  int listed = 0, unlisted = 0;
  std::ostringstream rows;
  for (const SceneRecord& scene : s.scenes) {
    if (!scene.error.empty()) {
      if (listed++ < kMaxListed) rows << "| " << cell(scene.name) << " | load | – | – | – | " << cell(scene.error) << " |\n";
      else ++unlisted;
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
