// Materials in POV-Ray's finish terms (facts verified by povray_facts_test):
//   ambient  = pigment ⊗ ambient ⊗ ambient_light
//   diffuse  = diffuse · max(N·L, 0)^brilliance · pigment ⊗ light        (brilliance 1)
//   phong    = phong · max(R·V, 0)^phong_size · light                   (no pigment)
//   specular = specular · max(N·H, 0)^(1/roughness) · light              (no pigment)
//   emission = emission ⊗ pigment
//   a pigment with transmit t scales ambient, diffuse and emission by (1 − t), not highlights.
// Ours: Ka⊗Ia + Σ f_att·{Kd⊗Id·max(N·L,0) + Ks⊗Is·spec} + E. With the light colour C_i = B_i
// (map_lights), pigment p and scalar diffuse δ chosen so that δ·p = Kd, an exact mapping needs,
// per lit material and light, δ·p⊗B_i = Kd⊗Id_i and φ·B_i = Ks⊗Is_i for one scalar φ. The
// ratios are compared to a relative 1e-12 (double rounding of the scene's own numbers).
#include "map_parts.hpp"

#include <algorithm>
#include <cmath>

namespace shadeproof::povray::detail {
namespace {

bool same(double a, double b) {
  return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

std::string material_name(const model::Scene& scene, std::size_t m) {
  // The name is the scene's text: it appears in terms (reports), never in the SDL.
  return "material " + std::to_string(m) + " (" + scene.materials[m].name + ")";
}

// φ with φ·B = Ks⊗Is in every channel, or NaN when there is none.
double highlight_ratio(const Color& ks_is, const Color& base) {
  double phi = std::nan("");
  for (int c = 0; c < 3; ++c) {
    if (base[c] == 0) {
      if (ks_is[c] != 0) return std::nan("");
      continue;
    }
    const double r = ks_is[c] / base[c];
    if (std::isnan(phi)) phi = r;
    else if (!same(phi, r)) return std::nan("");
  }
  return std::isnan(phi) ? 0.0 : phi;
}

}  // namespace

bool material_specular(const model::Material& material) {
  return material.specular_model != model::SpecularModel::none &&
         !material.specular.isZero(0.0);
}

void map_materials(const model::Scene& scene, Mapping& mapping) {
  mapping.finishes.resize(scene.materials.size());
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    if (!material_used(scene, m)) continue;
    const model::Material& mat = scene.materials[m];
    PovFinish& fin = mapping.finishes[m];
    const std::string name = material_name(scene, m);
    auto term = [&](std::string what, Fidelity f, std::string why) {
      mapping.terms.push_back({what + " of " + name, f, std::move(why)});
    };

    // Lights that light this material, and whether any has colour in channel c.
    Color any_light = Color::Zero();
    for (const PovLight& light : mapping.lights) any_light += light.colour.cwiseAbs();

    // Pigment and scalar diffuse: δ = max Kd, p = Kd/δ; a channel no light reaches is free.
    const double kd_max = mat.diffuse.maxCoeff();
    fin.diffuse = kd_max;
    for (int c = 0; c < 3; ++c) {
      fin.pigment[c] = kd_max > 0 ? mat.diffuse[c] / kd_max : 1.0;
      if (fin.pigment[c] == 0 && any_light[c] == 0) fin.pigment[c] = 1.0;
    }
    if (!mat.diffuse.isZero(0.0)) term("diffuse Kd⊗Id·max(N·L,0)", Fidelity::exact,
                                       "diffuse max(Kd) with pigment Kd/max(Kd), brilliance 1");
    // The checker selects the pigment, which POV-Ray multiplies into ambient, diffuse and
    // emission (PovrayTextureFacts.CheckerColourMultipliesAmbientDiffuseEmissionNotHighlights):
    // pigments c0⊗p and c1⊗p with the finish of p give c⊗Ka, c⊗Kd, c⊗E as ours.
    if (mat.texture.kind == model::TextureKind::checker) {
      fin.checker = true;
      fin.checker_colors = mat.texture.colors;
      fin.checker_size = mat.texture.size;
      term("checker texture (c⊗Ka, c⊗Kd, c⊗E)", Fidelity::exact,
           "pigment checker c0⊗p, c1⊗p, scale s, translate 1e-10·s (POV-Ray's floor(q + 1e-10) "
           "becomes floor(P/s)); a point within ~1e-7 relative of a cell edge may take either "
           "colour (the reference counts such pixels)");
    }

    // Transmission scales ambient, diffuse and emission by (1 − t): divide them by it.
    const bool traced = scene.trace;
    double keep = 1.0;
    if (mat.refract > 0) {
      if (!traced) {
        term("refraction weight·env(T_v)", Fidelity::not_expressible,
             "without trace the scene looks T_v up in the environment; POV-Ray traces it");
      } else if (mat.refract >= 1 && (kd_max > 0 || !mat.ambient.isZero(0.0) ||
                                      !mat.emission.isZero(0.0))) {
        term("refraction with local terms", Fidelity::not_expressible,
             "transmit ≥ 1 leaves POV-Ray no (1 − transmit) for ambient, diffuse, emission");
      } else {
        term("refraction (Snell)", Fidelity::exact,
             "transmit = weight, interior ior; local terms ÷ (1 − transmit)");
        // PovrayTirFacts.TotalInternalReflectionIsWeightedOneNotTheTransmit.
        if (mat.refract == 1) {
          term("total internal reflection", Fidelity::exact,
               "the reflected ray replaces the refracted one with weight 1 in both");
        } else {
          term("total internal reflection", Fidelity::approximate,
               "POV-Ray weighs the totally reflected ray 1, ours by the refract weight: equal "
               "wherever no ray reflects totally (a ray refracted into a lone sphere never "
               "does); refract 1 is exact");
        }
        keep = std::max(1.0 - mat.refract, 0.0);
      }
      fin.transmit = mat.refract;
      fin.interior = true;
      fin.ior = mat.ior;
    }
    if (keep > 0 && keep != 1.0) fin.diffuse /= keep;

    // Ambient (with ambient_light = Ia + unattenuated per-light ambients) and emission: POV-Ray
    // multiplies both by the pigment, so they are written divided by it.
    auto through_pigment = [&](const Color& wanted, const Color& weight, const char* what,
                               const char* how) {
      Color out = Color::Zero();
      bool ok = true;
      for (int c = 0; c < 3; ++c) {
        if (wanted[c] == 0 || weight[c] == 0) continue;
        if (fin.pigment[c] == 0) ok = false;
        else out[c] = wanted[c] / fin.pigment[c] / (keep > 0 ? keep : 1.0);
      }
      if (ok) term(what, Fidelity::exact, how);
      else term(what, Fidelity::not_expressible,
                "POV-Ray multiplies it by the pigment, which is 0 in a channel where it is not "
                "(Kd = 0 there and a light has colour)");
      return out;
    };
    if (!(mat.ambient.cwiseProduct(mapping.ambient_light)).isZero(0.0)) {
      fin.ambient = through_pigment(mat.ambient, mapping.ambient_light, "ambient Ka⊗Ia",
                                    "finish ambient Ka/pigment, ambient_light Ia");
    }
    if (!mat.emission.isZero(0.0)) {
      fin.emission = through_pigment(mat.emission, Color::Ones(), "emission E",
                                     "finish emission E/pigment");
    }

    // Highlights.
    if (material_specular(mat) && !scene.lights.empty()) {
      const bool phong = mat.specular_model == model::SpecularModel::phong;
      const bool blinn = mat.specular_model == model::SpecularModel::blinn;
      double phi = 0;
      bool consistent = true;
      for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const model::Light& light = scene.lights[i];
        const Color base = light.diffuse.isZero(0.0) ? light.specular : light.diffuse;
        const double r = highlight_ratio(mat.specular.cwiseProduct(light.specular), base);
        // The diffuse side: δ·p⊗B must equal Kd⊗Id (fails when B is the specular colour).
        const Color kd_id = mat.diffuse.cwiseProduct(light.diffuse);
        const Color pov_d = (fin.pigment * kd_max).cwiseProduct(base);
        for (int c = 0; c < 3; ++c) consistent = consistent && same(kd_id[c], pov_d[c]);
        if (std::isnan(r) || (i > 0 && !same(r, phi))) consistent = false;
        if (i == 0) phi = r;
      }
      if (!consistent) {
        term("specular Ks⊗Is (RGB coefficient, per-light specular colour)",
             Fidelity::not_expressible,
             "POV-Ray's highlight is a scalar times the light's one colour: Ks⊗Is,i must be "
             "φ·Id,i with one φ for every light");
      }
      if (mat.shininess == 0 && (phong || blinn)) {
        term("shininess 0", Fidelity::not_expressible,
             "0⁰ = 1 lights every N·L > 0; POV-Ray's highlight is 0 where R·V or N·H ≤ 0");
      }
      if (scene.viewer == model::Viewer::infinite) {
        term("infinite viewer", Fidelity::not_expressible,
             "POV-Ray's V is always the ray from the eye (local viewer)");
      }
      if (phong) {
        fin.phong = phi;
        fin.phong_size = mat.shininess;
        term("Phong specular max(R·V,0)ⁿ", Fidelity::exact, "phong φ, phong_size n");
      } else if (blinn) {
        fin.specular = phi;
        fin.roughness = mat.shininess > 0 ? 1.0 / mat.shininess : 1.0;
        term("Blinn specular max(N·H,0)ⁿ", Fidelity::exact, "specular φ, roughness 1/n");
      } else {
        term("Cook–Torrance specular", Fidelity::not_expressible,
             "POV-Ray has no microfacet D·G·F highlight");
      }
    } else {
      // No highlight: the diffuse side alone must be consistent with the light colour.
      for (const model::Light& light : scene.lights) {
        if (!light.diffuse.isZero(0.0) || light.specular.isZero(0.0) || kd_max == 0) continue;
        // B is the specular colour of a light with no diffuse part: δ·p⊗B ≠ 0 = Kd⊗Id.
        term("diffuse under a light with no diffuse colour", Fidelity::not_expressible,
             "POV-Ray has one colour per light for diffuse and highlights");
        break;
      }
    }

    if (mat.reflect > 0) {
      if (traced) {
        fin.reflection = mat.reflect;
        term("reflection weight·trace(R_v)", Fidelity::exact, "finish reflection weight");
      } else {
        term("reflection weight·env(R_v)", Fidelity::not_expressible,
             "without trace the scene looks R_v up in the environment; POV-Ray traces it");
      }
    }
  }
}

}  // namespace shadeproof::povray::detail
