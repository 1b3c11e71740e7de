// SHADEPROOF_MESA_FAULT: the mutations (faults.hpp).
#include "shadeproof/mesa/faults.hpp"

#include "shadeproof/model/errors.hpp"

#include <cstdlib>

namespace shadeproof::mesa::faults {
namespace {

#if SHADEPROOF_FAULT_INJECTION
struct Mutation {
  std::string_view fault, from, to;
};
// Each `from` is text of shaders/ as it is (tests/faults proves each fault is caught).
constexpr Mutation kMutations[] = {
    {"halfway-unnormalised", "vec3 H = normalize(L + V);  // H = (L + V)/|L + V|",
     "vec3 H = L + V;"},
    {"reflect-sign", "vec3 R = 2.0 * NoL * N - L;", "vec3 R = 2.0 * NoL * N + L;"},
    {"normal-not-renormalised", "sp_shade(sp_position, normalize(sp_normal))",
     "sp_shade(sp_position, sp_normal)"},
};
#endif

}  // namespace

std::string_view selected() {
#if SHADEPROOF_FAULT_INJECTION
  const char* value = std::getenv("SHADEPROOF_MESA_FAULT");
  const std::string_view name = value ? value : "";
  if (name.empty()) return kFaultNames[0];
  for (std::string_view f : kFaultNames)
    if (f == name) return f;
  std::string valid;
  for (std::string_view f : kFaultNames) valid += (valid.empty() ? "" : ", ") + std::string(f);
  throw model::InputError("SHADEPROOF_MESA_FAULT", std::string(name),
                          "unknown fault (expected one of: " + valid + ")");
#else
  return kFaultNames[0];
#endif
}

std::string mutate_shader(std::string text) {
#if SHADEPROOF_FAULT_INJECTION
  const std::string_view fault = selected();
  for (const Mutation& m : kMutations) {
    if (m.fault != fault) continue;
    const auto at = text.find(m.from);
    if (at != std::string::npos) text.replace(at, m.from.size(), m.to);
  }
#endif
  return text;
}

bool attenuation_dropped() { return selected() == "attenuation-dropped"; }

}  // namespace shadeproof::mesa::faults
