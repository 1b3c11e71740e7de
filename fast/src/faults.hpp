// Fault injection: the realistic bugs the gate must catch, compiled into the fast path only
// where the formula they break is computed, as
//   if (SHADEPROOF_FAULT(kReflectSign)) R = …;  // the faulty alternative
// In a normal build SHADEPROOF_FAULT(f) is the constant false: the faulty branch is parsed
// and type-checked but never emitted (zero cost). The library built with
// -DSHADEPROOF_FAULT_INJECTION=1 (shadeproof_fast_faulty, the `shadeproof-faulty` command)
// compares f with the fault selected for the process: set once, before rendering, from the
// environment variable SHADEPROOF_FAULT (a name below; unset, empty or "none": no fault).
// The selection is a plain global read by the kernels, so no hot loop ever throws or
// synchronises; select_fault_from_environment() is called at the start of every render.
#pragma once

#include "shadeproof/model/errors.hpp"

#include <array>
#include <cstdlib>
#include <string>
#include <string_view>

namespace shadeproof::fast::faults {

enum class Fault {
  kNone,
  kSpecularDropped,         // the Ks⊗Is·spec term left out
  kReflectSign,             // R = 2(N·L)N + L instead of 2(N·L)N − L
  kHalfwayUnnormalised,     // H = L + V, not (L + V)/|L + V|
  kNdotLUnclamped,          // N·L instead of max(N·L, 0)
  kSpecularBehindLight,     // spec not zeroed where N·L ≤ 0
  kAttenuationK1K2Swapped,  // 1/(k0 + k2·d + k1·d²)
  kAttenuationOnAmbient,    // f_att applied to Ka⊗Ia (and E) as well
  kNormalNotRenormalised,   // the interpolated normal used as it is (|N| < 1 inside)
  kAffineInterpolation,     // screen-space instead of perspective-correct barycentrics
  kFillRuleRightEdge,       // right edges' bias off by one: centres on them covered
  kRefractEtaInverted,      // η → 1/η in the refracted direction
  kEmissionOmitted,         // E not added
  kCount
};

// The names SHADEPROOF_FAULT takes, in enum order (kNone is "none").
inline constexpr std::array<std::string_view, static_cast<int>(Fault::kCount)> kFaultNames = {
    "none",
    "specular-dropped",
    "reflect-sign",
    "halfway-unnormalised",
    "ndotl-unclamped",
    "specular-behind-light",
    "attenuation-k1-k2-swapped",
    "attenuation-on-ambient",
    "normal-not-renormalised",
    "affine-interpolation",
    "fill-rule-right-edge",
    "refract-eta-inverted",
    "emission-omitted"};

// The fault of a name; an unknown name throws model::InputError naming the variable, the
// value and every valid name.
inline Fault parse_fault(std::string_view name) {
  if (name.empty()) return Fault::kNone;
  for (std::size_t i = 0; i < kFaultNames.size(); ++i) {
    if (kFaultNames[i] == name) return static_cast<Fault>(i);
  }
  std::string valid;
  for (std::string_view n : kFaultNames) valid += (valid.empty() ? "" : ", ") + std::string(n);
  throw model::InputError("SHADEPROOF_FAULT", std::string(name),
                          "unknown fault (expected one of: " + valid + ")");
}

#if defined(SHADEPROOF_FAULT_INJECTION) && SHADEPROOF_FAULT_INJECTION

// The two builds' definitions differ, so they live in different inline namespaces: never the
// same symbol with two meanings, even if both libraries met in one program.
inline namespace with_faults {

inline Fault g_selected = Fault::kNone;  // written only by select_fault_from_environment

// Reads SHADEPROOF_FAULT once per process (a thread-safe static: the first render that
// gets here sets the selection before any of its threads start; an unknown name throws
// here, before anything is rendered, and again at the next call).
inline void select_fault_from_environment() {
  static const bool selected = [] {
    const char* value = std::getenv("SHADEPROOF_FAULT");
    g_selected = parse_fault(value == nullptr ? std::string_view() : std::string_view(value));
    return true;
  }();
  (void)selected;
}

}  // namespace with_faults

#define SHADEPROOF_FAULT(fault) \
  (::shadeproof::fast::faults::g_selected == ::shadeproof::fast::faults::Fault::fault)

#else

inline namespace without_faults {
inline void select_fault_from_environment() {}
}  // namespace without_faults

#define SHADEPROOF_FAULT(fault) false

#endif

}  // namespace shadeproof::fast::faults
