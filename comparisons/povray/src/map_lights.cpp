// Lights and their attenuation in POV-Ray's terms.
//
// POV-Ray's light factor with fade_distance D and fade_power p is 2/(1 + (d/D)^p) (verified
// by povray_facts_test: FadeIsTwoOverOnePlusDOverDToThePower), multiplied into the light's
// colour. So f_att = c·2/(1 + (d/D)^p) is expressible exactly for
//   1/(k0 + k1·d) = (1/(2·k0)) · 2/(1 + d/(k0/k1))          (k0 > 0: D = k0/k1, p = 1)
//   1/(k0 + k2·d²) = (1/(2·k0)) · 2/(1 + (d/√(k0/k2))²)     (k0 > 0: D = √(k0/k2), p = 2)
// and for k0 = 0 (1/(k1·d), 1/(k2·d²), inverse_square) in the limit D → 0:
//   2/(1 + (d/D)^p) = 2·(D/d)^p / (1 + (D/d)^p), relative error (D/d)^p,
// with D = 2^-40 for p = 1 and 2^-30 for p = 2 the error is below 10^-9 for every d ≥ 10^-3,
// far under float32 rounding (6·10^-8); the colour scale 1/(2·D^p·k) stays within float range.
// The general three-term form has no equivalent.
#include "map_parts.hpp"

#include <cmath>
#include <sstream>

namespace shadeproof::povray::detail {
namespace {

constexpr double kTinyFadeLinear = 0x1p-40;
constexpr double kTinyFadeSquare = 0x1p-30;

std::string light_name(std::size_t i) { return "light " + std::to_string(i); }

// c·2/(1 + (d/D)^p) for f_att(d) = 1/(k0 + k·d^p), k > 0.
void fade_for(double k0, double k, double p, PovLight& light, double& scale) {
  light.fade = true;
  light.fade_power = p;
  if (k0 > 0) {
    light.fade_distance = std::pow(k0 / k, 1.0 / p);
    scale = 1.0 / (2.0 * k0);
  } else {
    const double tiny = p == 1 ? kTinyFadeLinear : kTinyFadeSquare;
    light.fade_distance = tiny;
    scale = 1.0 / (2.0 * std::pow(tiny, p) * k);
  }
}

}  // namespace

// Maps one light's attenuation: sets light.fade*, returns the colour scale, appends its term.
double map_attenuation(const model::Light& source, std::size_t index, PovLight& light,
                       std::vector<TermClass>& terms) {
  const auto& att = source.attenuation;
  const std::string name = light_name(index);
  double scale = 1.0;
  switch (att.form) {
    case model::AttenuationForm::none:
      return 1.0;
    case model::AttenuationForm::inverse_square:
      fade_for(0.0, 1.0, 2.0, light, scale);
      terms.push_back({"attenuation 1/d² on " + name, Fidelity::exact,
                       "fade_power 2 with fade_distance 2^-30: relative error (D/d)² < 1e-12 "
                       "for d ≥ 1e-3"});
      return scale;
    case model::AttenuationForm::polynomial:
      break;
  }
  const double k0 = att.k0, k1 = att.k1, k2 = att.k2;
  if (k1 > 0 && k2 > 0) {
    terms.push_back({"attenuation 1/(k0+k1·d+k2·d²) on " + name, Fidelity::not_expressible,
                     "POV-Ray's fade is 2/(1+(d/D)^p): one power of d, not a sum of two"});
    return 1.0;
  }
  if (k1 > 0) {
    fade_for(k0, k1, 1.0, light, scale);
    terms.push_back({"attenuation 1/(k0+k1·d) on " + name, Fidelity::exact,
                     k0 > 0 ? "fade_power 1, fade_distance k0/k1, colour ÷ 2k0"
                            : "fade_power 1 with fade_distance 2^-40: relative error D/d < 1e-9 "
                              "for d ≥ 1e-3"});
  } else if (k2 > 0) {
    fade_for(k0, k2, 2.0, light, scale);
    terms.push_back({"attenuation 1/(k0+k2·d²) on " + name, Fidelity::exact,
                     k0 > 0 ? "fade_power 2, fade_distance √(k0/k2), colour ÷ 2k0"
                            : "fade_power 2 with fade_distance 2^-30: relative error (D/d)² < "
                              "1e-12 for d ≥ 1e-3"});
  } else {
    scale = 1.0 / k0;
    terms.push_back({"attenuation 1/k0 on " + name, Fidelity::exact, "colour ÷ k0, no fade"});
  }
  if (att.clamp) {
    if (k0 >= 1) {
      terms.push_back({"min(…, 1) clamp on " + name, Fidelity::exact,
                       "k0 ≥ 1: 1/(k0+…) never exceeds 1, the clamp never acts"});
    } else {
      terms.push_back({"min(…, 1) clamp on " + name, Fidelity::not_expressible,
                       "POV-Ray's fade has no clamp and k0 < 1 lets 1/(k0+…) exceed 1"});
    }
  }
  return scale;
}

void map_lights(const model::Scene& scene, Mapping& mapping) {
  mapping.ambient_light = scene.global_ambient;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const model::Light& source = scene.lights[i];
    PovLight light;
    if (source.type == model::LightType::directional) {
      // L = −direction everywhere; POV-Ray's parallel light uses point_at − location.
      light.parallel = true;
      light.position = -source.direction;
      light.point_at = Vec3::Zero();
      mapping.terms.push_back({"directional " + light_name(i), Fidelity::exact,
                               "parallel light, point_at − location = direction"});
    } else {
      light.position = source.position;
      mapping.terms.push_back({"point " + light_name(i), Fidelity::exact, "light_source"});
    }
    const double scale = map_attenuation(source, i, light, mapping.terms);
    // POV-Ray has one colour per light for diffuse and highlights: the diffuse colour, or the
    // specular one when the light has no diffuse part (map_materials checks the rest).
    light.colour = (source.diffuse.isZero(0.0) ? source.specular : source.diffuse) * scale;
    if (!source.ambient.isZero(0.0)) {
      if (source.attenuation.form == model::AttenuationForm::none) {
        mapping.ambient_light += source.ambient;
        mapping.terms.push_back({"per-light ambient Ka⊗Ia on " + light_name(i), Fidelity::exact,
                                 "unattenuated: added to ambient_light"});
      } else {
        mapping.terms.push_back({"per-light ambient Ka⊗Ia on " + light_name(i),
                                 Fidelity::not_expressible,
                                 "attenuated ambient: POV-Ray's ambient ignores lights"});
      }
    }
    mapping.lights.push_back(light);
  }
}

}  // namespace shadeproof::povray::detail
