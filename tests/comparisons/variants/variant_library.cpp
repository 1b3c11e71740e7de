// A user's variant library for tests/comparisons/formulas_variant_test.cpp, built three ways
// (tests/comparisons/CMakeLists.txt): as it should be; with SHADEPROOF_TEST_ABI 2 (another ABI
// version); with SHADEPROOF_TEST_NO_ABI (no shadeproof_variant_abi at all).
#include "shadeproof/formulas_report/variant_abi.h"

#include <algorithm>
#include <cmath>
#include <csignal>

#ifndef SHADEPROOF_TEST_ABI
#define SHADEPROOF_TEST_ABI SHADEPROOF_VARIANT_ABI
#endif

extern "C" {

#ifndef SHADEPROOF_TEST_NO_ABI
int shadeproof_variant_abi(void) { return SHADEPROOF_TEST_ABI; }
#endif

// Blinn, as the lecture writes it, in double (the report's own `double` variant does the same
// operations: the two must measure alike). in: N, H; params: n.
void shadeproof_variant_blinn_specular(const float* in, const float* params, float* out) {
  const double d = double(in[0]) * in[3] + double(in[1]) * in[4] + double(in[2]) * in[5];
  const double n = params[0];
  out[0] = static_cast<float>(n == 0 ? 1.0 : std::pow(std::max(d, 0.0), n));
}

// 1/d² that crashes: a deliberate write through a null pointer.
void shadeproof_variant_attenuation_inverse_square(const float*, const float*, float* out) {
  volatile float* nowhere = nullptr;
  *nowhere = 1.0f;
  out[0] = 0.0f;
}

// 1/(k0 + k1·d + k2·d²) that returns NaN.
void shadeproof_variant_attenuation_polynomial(const float*, const float*, float* out) {
  out[0] = std::nanf("");
}

// min(…, 1) that never returns.
void shadeproof_variant_attenuation_clamped(const float*, const float*, float* out) {
  for (volatile bool forever = true; forever;) {
  }
  out[0] = 0.0f;
}

}  // extern "C"
