// Light attenuation f_att(d), d = |S − P| the distance from the point to the light
// (lecture: "Light Attenuation").
#pragma once

#include "shadeproof/formulas/scalar.hpp"
#include "shadeproof/model/scene.hpp"

#include <algorithm>

namespace shadeproof::formulas {

// The inverse square law I(d) = I_0/d²: f_att(d) = 1/d². d = 0 gives +inf.
template <class S>
S attenuation_inverse_square(const S& d) {
  return S(1) / (d * d);
}

// f_att(d) = 1/(k0 + k1·d + k2·d²), the denominator summed left to right. k_i ≥ 0, not all
// 0; a zero denominator gives +inf.
template <class S>
S attenuation_polynomial(const S& d, const S& k0, const S& k1, const S& k2) {
  return S(1) / (k0 + k1 * d + k2 * (d * d));
}

// f_att(d) = min(1/(k0 + k1·d + k2·d²), 1): never brightens. NaN in, NaN out.
template <class S>
S attenuation_clamped(const S& d, const S& k0, const S& k1, const S& k2) {
  using std::min;
  return min(attenuation_polynomial(d, k0, k1, k2), S(1));
}

// The scene's form: none → 1, inverse_square → 1/d², polynomial → 1/(…), or min(…, 1)
// when `clamp` (clamp applies to the polynomial form only, as in the scene model).
template <class S>
S attenuation(const model::Attenuation& a, const S& d) {
  switch (a.form) {
    case model::AttenuationForm::none: return S(1);
    case model::AttenuationForm::inverse_square: return attenuation_inverse_square(d);
    case model::AttenuationForm::polynomial: {
      const S k0 = from_double<S>(a.k0), k1 = from_double<S>(a.k1), k2 = from_double<S>(a.k2);
      return a.clamp ? attenuation_clamped(d, k0, k1, k2) : attenuation_polynomial(d, k0, k1, k2);
    }
  }
  return S(1);
}

}  // namespace shadeproof::formulas
