// The same naive Blinn term as consumer_tests.cpp, as a variant for the accuracy report:
//
//   shadeproof formulas --only blinn_specular --variant mine=build-consumer/libconsumer_variant.so
//
// (shadeproof/formulas_report/variant_abi.h; `shadeproof formulas --list` gives each
// formula's floats.)
#include <shadeproof/formulas_report/variant_abi.h>

#include <algorithm>
#include <cmath>

extern "C" {

int shadeproof_variant_abi(void) { return SHADEPROOF_VARIANT_ABI; }

// blinn_specular: in N (3), H (3); params n; out (N·H)^n.
void shadeproof_variant_blinn_specular(const float* in, const float* params, float* out) {
  out[0] = std::pow(std::max(in[0] * in[3] + in[1] * in[4] + in[2] * in[5], 0.0f), params[0]);
}

}  // extern "C"
