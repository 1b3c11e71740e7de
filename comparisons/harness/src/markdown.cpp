// report.md: the totals and what failed, short enough for a pull-request comment.
#include "shadeproof/harness/io_util.hpp"
#include "shadeproof/harness/reports.hpp"

#include <map>
#include <sstream>

namespace shadeproof::harness {
namespace {

constexpr int kMaxListed = 30;  // failing pairs listed; the rest are counted

std::string metric(const Metrics& m, const std::string& key) {
  const auto it = m.find(key);
  return it == m.end() ? "–" : format_short(it->second);
}

// A name or message in a table cell or heading: no Markdown of its own ('|' would end the
// cell, '[x](…)' make a link, '<' start HTML).
std::string cell(const std::string& text) { return markdown_escape(text); }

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
        << c.skipped << " | " << cell(utf8_prefix(c.reason, 160)) << " |\n";
  }
  return out.str() + "\n";
}

// A table of the pairs judged by one per-pixel figure (floor ratio, steps): per kind of pair,
// the worst figure over the scenes, where it is (metrics <prefix>x, _y, _channel and, with
// `values`, the two values <prefix>a and <prefix>b) and the pixels over its limit, summed
// over the scenes, so that the margin of the gate is visible.
struct WorstTable {
  const char* kind_header;     // "floor-ratio pair"
  const char* worst_header;    // "worst ratio"
  const char* limit_header;    // "max-ratio"
  const char* worst_metric;    // "ratio_max"
  const char* prefix;          // "ratio_"
  const char* over_metric;     // pixels over the limit in one pair
  bool values;                 // also the two values at the worst pixel
  std::string (*kind)(const PairRecord&);  // "" when the pair is not of this table
  double (*limit)(const Thresholds&);
};

std::string worst_table(const Summary& s, const WorstTable& t) {
  struct Worst { double value = -1; std::string scene; const PairRecord* pair = nullptr; double over = 0; };
  std::map<std::string, Worst> worst;
  for (const SceneRecord& scene : s.scenes) {
    for (const PairRecord& p : scene.pairs) {
      const auto it = p.metrics.find(t.worst_metric);
      const std::string kind = t.kind(p);
      if (kind.empty() || it == p.metrics.end()) continue;
      Worst& w = worst[kind];
      w.over += p.metrics.count(t.over_metric) ? p.metrics.at(t.over_metric) : 0;
      if (!(it->second <= w.value)) w = {it->second, scene.name, &p, w.over};
    }
  }
  if (worst.empty()) return {};
  const std::string prefix = t.prefix;
  std::ostringstream out;
  out << "| " << t.kind_header << " | " << t.worst_header << " | " << t.limit_header
      << " | scene | pixel | channel | " << (t.values ? "a | b | " : "")
      << "pixels over, all scenes |\n|---|---|---|---|---|---|" << (t.values ? "---|---|" : "")
      << "---|\n";
  for (const auto& [name, w] : worst) {
    const Metrics& m = w.pair->metrics;
    const int channel =
        static_cast<int>(m.count(prefix + "channel") ? m.at(prefix + "channel") : -1);
    out << "| " << cell(name) << " | " << metric(m, t.worst_metric) << " | "
        << format_short(t.limit(w.pair->thresholds)) << " | " << cell(w.scene) << " | ("
        << metric(m, prefix + "x") << ", " << metric(m, prefix + "y") << ") | "
        << (channel >= 0 && channel < 3 ? std::string(1, "RGB"[channel]) : std::string("–"))
        << " | ";
    if (t.values) out << metric(m, prefix + "a") << " | " << metric(m, prefix + "b") << " | ";
    out << format_short(w.over) << " |\n";
  }
  return out.str() + "\n";
}

// Floor-ratio pairs: the worst ratio against max-ratio.
std::string ratio_table(const Summary& s) {
  return worst_table(
      s, {"floor-ratio pair", "worst ratio", "max-ratio", "ratio_max", "ratio_", "ratio_over_pixels",
          false,
          [](const PairRecord& p) {
            return p.thresholds.floor.empty()
                       ? std::string()
                       : p.a + " vs " + p.b + " (floor " + p.thresholds.floor + ")";
          },
          [](const Thresholds& t) { return t.max_ratio.value_or(0); }});
}

// Steps pairs: the worst error in a's own output steps against fail-steps.
std::string steps_table(const Summary& s) {
  return worst_table(
      s, {"steps pair", "worst error in a's steps", "fail-steps", "max_steps", "max_steps_",
          "fail_pixels", true,
          [](const PairRecord& p) {
            return p.thresholds.fail_steps ? p.a + " vs " + p.b : std::string();
          },
          [](const Thresholds& t) { return t.fail_steps.value_or(0); }});
}

// Rows of configuration, status, time and error against the truth for one scene's renders.
void renders_rows(std::ostringstream& out, const SceneRecord& scene, bool with_scene) {
  for (const RenderRecord& r : scene.renders) {
    if (with_scene) out << "| " << cell(scene.name) << " ";
    out << "| " << cell(r.configuration) << " | " << status_name(r.status) << " | ";
    if (r.status == RenderStatus::rendered) out << format_short(r.timing.median);
    else out << "–";
    out << " | ";
    if (r.error) {
      const Metrics& m = *r.error;
      double differs = 0;
      for (const char* k : {"coverage_only_a", "coverage_only_b", "coverage_id_differs"})
        differs += m.count(k) ? m.at(k) : 0.0;
      out << cell(r.error_against) << " | " << metric(m, "max_abs") << " | "
          << metric(m, "max_ulp") << " | " << metric(m, "rmse") << " | " << format_short(differs);
    } else if (r.error_against.empty()) {
      out << (r.configuration == "truth" ? "(the truth) | | | |" : "(the raycast truth) | | | |");
    } else {
      out << cell(r.error_against) << " | – | – | – | –";
    }
    out << " | " << cell(r.status == RenderStatus::rendered ? "" : utf8_prefix(r.reason, 120))
        << " |\n";
  }
}

}  // namespace

std::string errors_report(const Summary& s) {
  std::ostringstream out;
  out << "# Error against the truth and run time\n\n"
      << "Suite " << cell(s.suite) << ", truth: the reference at " << s.truth_bits << " bits. "
      << "Per configuration and scene: the render's median wall-clock time (seconds, scene "
         "loading excluded, on the machine that ran it), and its error against the truth of "
         "the same visibility (`against`: the truth, or for POV-Ray, a ray tracer, "
         "reference-raycast: the truth in raycast visibility) over the pixels both cover: the "
         "largest absolute difference, the largest distance in float32 ulps, the RMSE, and the "
         "pixels whose coverage or primitive differs.\n\n";
  auto header = [](bool with_scene) {
    return std::string(with_scene ? "| scene " : "") +
           "| configuration | status | median s | against | max abs | max ulp | RMSE | "
           "coverage differs | why not rendered |\n" + (with_scene ? "|---" : "") +
           "|---|---|---|---|---|---|---|---|---|\n";
  };

  out << "## Each configuration's worst over the suite\n\n"
      << "| configuration | rendered | skipped | failed | total s | worst max abs | scene | "
         "worst max ulp | scene |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const ConfigurationInfo& c : s.configurations) {
    int rendered = 0, skipped = 0, failed = 0;
    double seconds = 0, worst_abs = -1, worst_ulp = -1;
    std::string abs_scene = "–", ulp_scene = "–";
    for (const SceneRecord& scene : s.scenes) {
      for (const RenderRecord& r : scene.renders) {
        if (r.configuration != c.name) continue;
        rendered += r.status == RenderStatus::rendered;
        skipped += r.status == RenderStatus::skipped;
        failed += r.status == RenderStatus::failed;
        if (r.status == RenderStatus::rendered) seconds += r.timing.median;
        if (!r.error) continue;
        const auto a = r.error->find("max_abs"), u = r.error->find("max_ulp");
        if (a != r.error->end() && !(a->second <= worst_abs)) {
          worst_abs = a->second;
          abs_scene = scene.name;
        }
        if (u != r.error->end() && !(u->second <= worst_ulp)) {
          worst_ulp = u->second;
          ulp_scene = scene.name;
        }
      }
    }
    if (worst_abs == 0) abs_scene = "every scene it rendered";
    if (worst_ulp == 0) ulp_scene = "every scene it rendered";
    out << "| " << cell(c.name) << " | " << rendered << " | " << skipped << " | " << failed
        << " | " << format_short(seconds) << " | "
        << (worst_abs < 0 ? "–" : format_short(worst_abs)) << " | " << cell(abs_scene) << " | "
        << (worst_ulp < 0 ? "–" : format_short(worst_ulp)) << " | " << cell(ulp_scene) << " |\n";
  }

  out << "\n## Stability: the stiff and extreme scenes\n\n" << header(true);
  for (const SceneRecord& scene : s.scenes)
    if (scene.name.rfind("stiff_", 0) == 0) renders_rows(out, scene, true);

  out << "\n## Every scene\n";
  for (const SceneRecord& scene : s.scenes) {
    out << "\n### " << cell(scene.name) << "\n\n" << cell(scene.file) << ", " << scene.width << "×"
        << scene.height << "\n\n";
    if (!scene.error.empty()) {
      out << "Not loaded: " << cell(scene.error) << "\n";
      continue;
    }
    out << header(false);
    renders_rows(out, scene, false);
  }
  return out.str();
}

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
  if (!s.shard.empty()) out << " Shard " << cell(s.shard) << ".";
  if (!s.merged_from.empty()) out << " Merged from " << s.merged_from.size() << " shards.";
  out << " Truth: the reference at " << s.truth_bits << " bits.\n\n";
  out << pairs_table(s);
  out << ratio_table(s);
  out << steps_table(s);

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
  if (!s.plot_message.empty()) out << "\nNo error-versus-time plot: " << cell(s.plot_message) << "\n";
  out << "\nDetails: report.html, summary.json, junit.xml.\n";
  return out.str();
}

}  // namespace shadeproof::harness
