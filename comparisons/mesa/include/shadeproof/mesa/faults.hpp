// Fault injection for the Mesa backend: realistic bugs in shadeproof's shaders and in the
// OpenGL set-up, which the standard gate must catch (tests/faults). Only the library built
// with -DSHADEPROOF_FAULT_INJECTION=1 (shadeproof_mesa_faulty, in `shadeproof-faulty`) reads
// SHADEPROOF_MESA_FAULT (a name below; unset, empty or "none": no fault); in `shadeproof`
// every function here is the identity. A shader fault is a textual mutation of the shader,
// so the shipped shaders hold no fault code. A mutation whose text is no longer in the
// shaders would leave its run clean: the fault test, which requires every fault to fail the
// gate, then fails.
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace shadeproof::mesa::faults {

inline constexpr std::array<std::string_view, 5> kFaultNames = {
    "none",
    "halfway-unnormalised",     // Blinn's H = L + V, not (L + V)/|L + V|
    "reflect-sign",             // Phong's R = 2(N·L)N + L
    "normal-not-renormalised",  // Phong shading: the interpolated normal used as it is
    "attenuation-dropped"};     // f_att = 1 on every light (fixed function and GLSL)

// The selected fault's name; throws model::InputError naming SHADEPROOF_MESA_FAULT, the value
// and the valid names when it is unknown.
std::string_view selected();

// The shader text with the selected fault's mutation applied (unchanged for other faults).
std::string mutate_shader(std::string text);

// Whether every light's attenuation is to be dropped.
bool attenuation_dropped();

}  // namespace shadeproof::mesa::faults
