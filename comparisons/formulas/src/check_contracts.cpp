// The fast path's stated contracts over the catalogue, target by target (report.hpp).
#include "measure.hpp"

#include "shadeproof/model/errors.hpp"

#if SHADEPROOF_HAVE_FAST
#include "shadeproof/fast/fast_renderer.hpp"
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shadeproof::formulas_report {
namespace {

// The spacing of floats at |x| (x exact, in double): 2^(e − 23) for normal x, 2⁻¹⁴⁹ below.
double float_ulp(double x) {
  const double a = std::abs(x);
  if (a < 0x1p-126) return 0x1p-149;
  return std::ldexp(1.0, std::ilogb(a) - 23);
}

std::vector<std::string> describe(const float* x, int n, const std::vector<float>& params) {
  std::vector<std::string> out;
  char buf[32];
  for (int k = 0; k < n; ++k) {
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(x[k]));
    out.emplace_back(buf);
  }
  for (const float p : params) {
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(p));
    out.emplace_back(buf);
  }
  return out;
}

}  // namespace

std::vector<std::string> fast_targets() {
  std::vector<std::string> names;
#if SHADEPROOF_HAVE_FAST
  for (const fast::Target t : fast::supported_targets())
    if (t != fast::Target::automatic) names.emplace_back(fast::target_name(t));
#endif
  return names;
}

std::vector<ContractCheck> check_contracts(const Options& options, const std::string& target) {
  std::vector<ContractCheck> out;
#if SHADEPROOF_HAVE_FAST
  int target_id = -1;
  for (const fast::Target t : fast::supported_targets())
    if (t != fast::Target::automatic && target == fast::target_name(t)) target_id = static_cast<int>(t);
  if (target_id < 0) throw model::InputError("--target", target, "not a fast-path target of this CPU");
  for (const detail::FormulaDef& def : detail::catalogue()) {
    const detail::Contract& contract = def.fast.contract;
    if (!def.fast.present() || !contract.bound) continue;
    if (!options.only.empty() &&
        std::find(options.only.begin(), options.only.end(), def.name) == options.only.end())
      continue;
    const auto no = static_cast<std::size_t>(def.outputs), ni = static_cast<std::size_t>(def.inputs);
    for (const detail::InputSet& set : def.sets) {
      const detail::Points pts = detail::generate(def, set, options);
      const detail::Reference ref = detail::reference(def, set, pts);
      for (const fast::Mode mode : {fast::Mode::accurate, fast::Mode::fast}) {
        const bool accurate = mode == fast::Mode::accurate;
        std::vector<float> got(pts.n * no, 0.0f);
        detail::run_fast(target_id, static_cast<int>(mode), def, set, pts, got);
        ContractCheck c;
        c.formula = def.name, c.input_set = set.name, c.target = target;
        c.mode = accurate ? "accurate" : "fast";
        c.points = pts.n, c.absolute = contract.absolute, c.kappa = contract.kappa;
        for (std::size_t i = 0; i < pts.n; ++i) {
          const float* x = pts.in.data() + i * ni;
          const double bound = contract.bound(x, set.params.data(), accurate);
          if (std::isnan(bound) || (def.fast.excluded && def.fast.excluded(x, set.params.data()))) {
            ++c.outside;
            continue;
          }
          ++c.checked;
          double error = 0;
          for (std::size_t k = 0; k < no; ++k) {
            const double g = got[i * no + k], e = ref.exact[i * no + k];
            if (std::isnan(e)) continue;  // the stated domains exclude these; safety only
            const double unit = contract.absolute ? 0x1p-23 : float_ulp(e);
            error = std::max(error, std::isfinite(g) ? std::abs(g - e) / unit
                                                     : std::numeric_limits<double>::infinity());
          }
          const double ratio = error / bound;
          if (c.checked == 1 || ratio > c.max_ratio) {
            c.max_ratio = ratio, c.error_at_worst = error, c.bound_at_worst = bound;
            c.worst_input = describe(x, def.inputs, set.params);
          }
        }
        out.push_back(std::move(c));
      }
    }
  }
#else
  (void)options;
  throw model::InputError("--target", target, "this build has no fast path");
#endif
  return out;
}

}  // namespace shadeproof::formulas_report
