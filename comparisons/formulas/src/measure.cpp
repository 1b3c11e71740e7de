// The measurement: each formula's input sets through every variant, against MPFR at 256 bits
// (checked against 512 bits), accumulated into ULP statistics.
#include "measure.hpp"

#include "shadeproof/formulas/scalar.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace shadeproof::formulas_report {

std::uint64_t ulp_distance(float a, float b) {
  // The bit patterns mapped onto one ordered integer line: −0 and +0 both to 0.
  auto ordered = [](float x) {
    const auto i = static_cast<std::int64_t>(std::bit_cast<std::int32_t>(x));
    return i < 0 ? -(i & 0x7fffffff) : i;
  };
  const std::int64_t d = ordered(a) - ordered(b);
  return static_cast<std::uint64_t>(d < 0 ? -d : d);
}

namespace detail {

using formulas::MpfrPrecision;

// The stream of one set: the seed and the names, mixed by FNV-1a then splitmix64.
std::uint64_t set_seed(std::uint64_t seed, const std::string& formula, const std::string& set) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : formula + '\x1f' + set) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  std::uint64_t z = h + seed * 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

Points generate(const FormulaDef& def, const InputSet& set, const Options& options) {
  Points pts;
  pts.n = static_cast<std::size_t>(std::max(1, options.samples));
  pts.in.assign(pts.n * static_cast<std::size_t>(def.inputs), 0.0f);
  Rng rng(set_seed(options.seed, def.name, set.name));
  for (std::size_t i = 0; i < pts.n; ++i) set.point(rng, pts.in.data() + i * def.inputs);
  return pts;
}

// Agreeing bits of a (p bits) and b (2p): −log2 |a − b|/|b|, both carried at well over 2p
// bits so that the difference is exact. Only where b is within float's range: the reference
// is used rounded to float, and a value far beyond it (Beckmann's exp(−10⁸)) rounds to 0 or
// ∞ whatever its last bits.
double agreeing_bits(const mpfr_float& a, const mpfr_float& b) {
  if (isnan(a) && isnan(b)) return 512;
  if (a == b) return 512;  // equal, or the same infinity
  if (isfinite(b) && (abs(b) < mpfr_float(0x1p-150) || abs(b) > mpfr_float(0x1p128))) return 512;
  if (isnan(a) || isnan(b) || isinf(a) || isinf(b) || b == 0) return 0;
  const mpfr_float wide_a(a, 400), wide_b(b, 400);  // 400 decimal digits: > 1300 bits
  const mpfr_float rel = abs(mpfr_float(wide_a - wide_b) / wide_b);
  if (rel == 0) return 512;
  return std::min(512.0, -static_cast<double>(log2(rel)));
}

// The formula at `bits` bits on the float inputs x and the set's parameters.
void evaluate_at(const FormulaDef& def, const InputSet& set, const float* x, int bits,
                 std::vector<mpfr_float>& out) {
  const MpfrPrecision scope(bits);
  std::vector<mpfr_float> in(static_cast<std::size_t>(def.inputs)), p(set.params.size());
  for (std::size_t k = 0; k < in.size(); ++k) in[k] = mpfr_float(double(x[k]));
  for (std::size_t k = 0; k < p.size(); ++k) p[k] = mpfr_float(double(set.params[k]));
  out.assign(static_cast<std::size_t>(def.outputs), mpfr_float(0));
  def.mp(in.data(), p.data(), out.data());
}

Reference reference(const FormulaDef& def, const InputSet& set, const Points& pts) {
  Reference ref;
  const auto no = static_cast<std::size_t>(def.outputs), ni = static_cast<std::size_t>(def.inputs);
  ref.out.assign(pts.n * no, 0.0f);
  ref.exact.assign(pts.n * no, 0.0);
  constexpr int kLevels[] = {64, 113, 256};
  for (const int p : kLevels) ref.levels.push_back({p, 512, 512});
  // Single-threaded: each lower precision's scope nests inside the 512-bit one, on this
  // thread only (MpfrPrecision).
  const MpfrPrecision outer(512);
  std::vector<mpfr_float> lo, hi;
  for (std::size_t i = 0; i < pts.n; ++i) {
    const float* x = pts.in.data() + i * ni;
    const double log_kappa =
        def.condition != nullptr ? std::log2(def.condition(x, set.params.data())) : 0.0;
    for (Convergence& level : ref.levels) {
      evaluate_at(def, set, x, level.bits, lo);
      evaluate_at(def, set, x, 2 * level.bits, hi);
      for (std::size_t k = 0; k < no; ++k) {
        if (level.bits == 256) {
          ref.out[i * no + k] = formulas::to_float(lo[k]);
          ref.exact[i * no + k] = lo[k].convert_to<double>();
        }
        const double bits = agreeing_bits(lo[k], hi[k]);
        level.min_agreeing_bits = std::min(level.min_agreeing_bits, bits);
        level.min_conditioned_bits = std::min(level.min_conditioned_bits, std::min(512.0, bits + log_kappa));
      }
    }
  }
  ref.min_bits = ref.levels.back().min_agreeing_bits;
  ref.min_conditioned_bits = ref.levels.back().min_conditioned_bits;
  return ref;
}

std::vector<std::string> describe(const float* x, int n, const std::vector<float>& params) {
  std::vector<std::string> out;
  char buf[32];
  auto add = [&](float v) {
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
    out.emplace_back(buf);
  };
  for (int k = 0; k < n; ++k) add(x[k]);
  for (const float p : params) add(p);
  return out;
}

Measurement compare(const FormulaDef& def, const InputSet& set, const Points& pts,
                    const Reference& ref, const std::vector<float>& got,
                    const std::vector<char>& excluded) {
  Measurement m;
  m.formula = def.name, m.input_set = set.name, m.points = pts.n;
  m.conditioned = def.condition != nullptr;
  const auto no = static_cast<std::size_t>(def.outputs);
  double sum_ulp = 0, sum_bits = 0;
  for (std::size_t i = 0; i < pts.n; ++i) {
    if (!excluded.empty() && excluded[i]) {
      ++m.excluded;
      continue;
    }
    bool nan = false, inf = false, mismatch = false;
    double worst = 0;
    for (std::size_t k = 0; k < no; ++k) {
      const float g = got[i * no + k], r = ref.out[i * no + k];
      nan = nan || std::isnan(g);
      inf = inf || std::isinf(g);
      if (std::isnan(g) || std::isnan(r)) {
        mismatch = mismatch || std::isnan(g) != std::isnan(r);
        continue;
      }
      worst = std::max(worst, static_cast<double>(ulp_distance(g, r)));
    }
    m.nan_produced += nan, m.inf_produced += inf;
    if (mismatch) {
      ++m.special_mismatch;
      continue;
    }
    ++m.compared;
    const double bits = std::log2(1 + worst);
    sum_ulp += worst, sum_bits += bits;
    if (m.compared == 1 || worst > m.max_ulp)
      m.worst_input = describe(pts.in.data() + i * def.inputs, def.inputs, set.params);
    m.max_ulp = std::max(m.max_ulp, worst);
    m.max_bits = std::max(m.max_bits, bits);
    if (m.conditioned) {
      const double kappa = def.condition(pts.in.data() + i * def.inputs, set.params.data());
      m.max_conditioned_ulp = std::max(m.max_conditioned_ulp, worst / kappa);
    }
  }
  if (m.compared > 0) {
    m.mean_ulp = sum_ulp / static_cast<double>(m.compared);
    m.mean_bits = sum_bits / static_cast<double>(m.compared);
  }
  return m;
}

double time_ns(std::size_t points, const std::function<void()>& pass) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  int passes = 0;
  // At least one pass, then until 2 ms have gone by: enough to smooth the clock's resolution.
  do {
    pass();
    ++passes;
  } while (clock::now() - start < std::chrono::milliseconds(2));
  const double ns = std::chrono::duration<double, std::nano>(clock::now() - start).count();
  return ns / (static_cast<double>(passes) * static_cast<double>(points));
}

}  // namespace detail
}  // namespace shadeproof::formulas_report
