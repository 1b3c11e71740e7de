// Verdict arithmetic over a run's results.
#include "shadeproof/harness/results.hpp"

#include "shadeproof/model/errors.hpp"

#include <algorithm>

namespace shadeproof::harness {

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::pass: return "pass";
    case Verdict::warn: return "warn";
    case Verdict::fail: return "fail";
    case Verdict::skipped: return "skipped";
  }
  return "skipped";
}

const char* status_name(RenderStatus status) {
  switch (status) {
    case RenderStatus::rendered: return "rendered";
    case RenderStatus::skipped: return "skipped";
    case RenderStatus::failed: return "failed";
  }
  return "skipped";
}

Verdict worse(Verdict a, Verdict b) {
  auto rank = [](Verdict v) {
    switch (v) {
      case Verdict::fail: return 3;
      case Verdict::warn: return 2;
      case Verdict::pass: return 1;
      case Verdict::skipped: return 0;
    }
    return 0;
  };
  return rank(a) >= rank(b) ? a : b;
}

std::vector<const RenderRecord*> unpaired_failures(const SceneRecord& scene) {
  std::vector<const RenderRecord*> out;
  for (const RenderRecord& r : scene.renders) {
    if (r.status != RenderStatus::failed) continue;
    bool reported = false;  // by a failed pair that names it
    for (const PairRecord& p : scene.pairs)
      reported = reported || (p.verdict == Verdict::fail &&
                              (p.a == r.configuration || p.b == r.configuration ||
                               p.thresholds.floor == r.configuration));
    if (!reported) out.push_back(&r);
  }
  return out;
}

void tally(Summary& summary) {
  Totals totals;
  for (SceneRecord& scene : summary.scenes) {
    ++totals.scenes;
    scene.verdict = scene.error.empty() && unpaired_failures(scene).empty() ? Verdict::skipped
                                                                            : Verdict::fail;
    for (const PairRecord& pair : scene.pairs) {
      ++totals.pairs;
      switch (pair.verdict) {
        case Verdict::pass: ++totals.passed; break;
        case Verdict::warn: ++totals.warned; break;
        case Verdict::fail: ++totals.failed; break;
        case Verdict::skipped: ++totals.skipped; break;
      }
      scene.verdict = worse(scene.verdict, pair.verdict);
    }
  }
  summary.totals = totals;
  // A scene fails with a failed pair, a load error or an unpaired failed render.
  const bool failed = std::any_of(summary.scenes.begin(), summary.scenes.end(),
                                  [](const SceneRecord& s) { return s.verdict == Verdict::fail; });
  summary.exit_code = failed ? model::kExitFail : model::kExitOk;
}

}  // namespace shadeproof::harness
