// The fast path's variant of a formula: its own kernel through shadeproof/fast/test_hooks.hpp.
#include "measure.hpp"

#if SHADEPROOF_HAVE_FAST
#include "shadeproof/fast/fast_renderer.hpp"
#include "shadeproof/fast/test_hooks.hpp"
#endif

#include <algorithm>

namespace shadeproof::formulas_report::detail {

#if SHADEPROOF_HAVE_FAST
void run_fast(int target_id, int mode_id, const FormulaDef& def, const InputSet& set,
              const Points& pts, std::vector<float>& out) {
  const auto target = static_cast<fast::Target>(target_id);
  const auto mode = static_cast<fast::Mode>(mode_id);
  const auto& ff = def.fast;
  if (ff.point) {
    const auto ni = static_cast<std::size_t>(def.inputs), no = static_cast<std::size_t>(def.outputs);
    for (std::size_t i = 0; i < pts.n; ++i)
      ff.point(target_id, mode_id, pts.in.data() + i * ni,
               set.params.data(), out.data() + i * no);
    return;
  }
  const auto hi = static_cast<std::size_t>(ff.hook_inputs), ho = static_cast<std::size_t>(ff.hook_outputs);
  std::vector<std::vector<float>> in(hi, std::vector<float>(pts.n)), res(ho, std::vector<float>(pts.n));
  std::vector<float> h(hi), params(16, 0.0f);
  for (std::size_t i = 0; i < pts.n; ++i) {
    ff.adapt(pts.in.data() + i * def.inputs, set.params.data(), h.data(), params.data());
    for (std::size_t k = 0; k < hi; ++k) in[k][i] = h[k];
  }
  std::vector<const float*> ip;
  std::vector<float*> op;
  for (auto& v : in) ip.push_back(v.data());
  for (auto& v : res) op.push_back(v.data());
  fast::hooks::evaluate(static_cast<fast::hooks::Formula>(ff.hook), target, mode, pts.n, ip.data(),
                        op.data(), params.data());
  const auto no = static_cast<std::size_t>(def.outputs);
  for (std::size_t i = 0; i < pts.n; ++i)
    for (std::size_t k = 0; k < std::min(no, ho); ++k) out[i * no + k] = res[k][i];
}
#endif

}  // namespace shadeproof::formulas_report::detail
