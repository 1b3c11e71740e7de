// The "lights" entries of scene.json (docs/scene-format.md#lights).
#include "loader_parts.hpp"

namespace shadeproof::model::detail {

namespace {

// "attenuation": "none" | "inverse_square" | {"k0", "k1", "k2", "clamp"}:
// f_att(d) = 1, 1/d², or 1/(k0 + k1·d + k2·d²) (min(…, 1) when clamped).
// A coefficient is 0 or in [1e-9, 1e9]: 1e-308 alone would make f_att 1e308 (inf in
// float32), and is 0 in float32 besides.
double read_coefficient(const JsonField& field) {
  const double k = field.number();
  if (!(k == 0 || (k >= 1e-9 && k <= 1e9)))
    field.fail("must be 0 or in [1e-9, 1e9], got " + format_number(k));
  return k;
}

Attenuation read_attenuation(const JsonField& field) {
  Attenuation att;
  if (field.value().is_string()) {
    att.form = field.choice({"none", "inverse_square"}) == 0 ? AttenuationForm::none
                                                             : AttenuationForm::inverse_square;
    return att;
  }
  if (!field.value().is_object())
    field.fail("expected \"none\", \"inverse_square\" or an object {k0, k1, k2, clamp}, got " +
               json_kind(field.value()));
  field.expect_object({"k0", "k1", "k2", "clamp"});
  att.form = AttenuationForm::polynomial;
  if (const auto k = field.find("k0")) att.k0 = read_coefficient(*k);
  if (const auto k = field.find("k1")) att.k1 = read_coefficient(*k);
  if (const auto k = field.find("k2")) att.k2 = read_coefficient(*k);
  att.clamp = boolean_or(field, "clamp", att.clamp);
  if (att.k0 == 0 && att.k1 == 0 && att.k2 == 0)
    field.fail("k0, k1 and k2 must not all be 0 (1/(k0 + k1 d + k2 d^2) would be infinite)");
  return att;
}

// Either the explicit colours, or "color" scaled by the three intensities.
void read_light_colours(const JsonField& field, Light& light) {
  const bool explicit_style =
      field.has("ambient") || field.has("diffuse") || field.has("specular");
  const char* const intensities[] = {"ambient_intensity", "diffuse_intensity",
                                     "specular_intensity"};
  if (field.has("color")) {
    if (explicit_style)
      field.required("color").fail(
          "cannot be combined with 'ambient', 'diffuse' or 'specular' (use 'color' with "
          "'ambient_intensity', 'diffuse_intensity', 'specular_intensity', or the three "
          "colours alone)");
    const Color color = field.required("color").color();
    auto intensity = [&](const char* name, double fallback) {
      return field.has(name) ? field.required(name).number_in(0, false, JsonField::kMaxColour, false)
                             : fallback;
    };
    const double ambient = intensity(intensities[0], 0.0);
    const double diffuse = intensity(intensities[1], 1.0);
    const double specular = intensity(intensities[2], 1.0);
    light.ambient = color * ambient;
    light.diffuse = color * diffuse;
    light.specular = color * specular;
    return;
  }
  for (const char* name : intensities)
    if (field.has(name)) field.required(name).fail("needs 'color'");
  light.ambient = color_or(field, "ambient", light.ambient);
  light.diffuse = color_or(field, "diffuse", light.diffuse);
  light.specular = color_or(field, "specular", light.specular);
}

}  // namespace

Light read_light(const JsonField& field) {
  if (!field.value().is_object()) field.fail("expected an object, got " + json_kind(field.value()));
  Light light;
  light.type = field.required("type").choice({"point", "directional"}) == 0
                   ? LightType::point
                   : LightType::directional;
  if (light.type == LightType::point) {
    field.expect_object({"type", "position", "ambient", "diffuse", "specular", "color",
                         "ambient_intensity", "diffuse_intensity", "specular_intensity",
                         "attenuation"});
    light.position = field.required("position").vec3();
    if (const auto att = field.find("attenuation")) light.attenuation = read_attenuation(*att);
  } else {
    if (const auto att = field.find("attenuation"))
      att->fail("not allowed for a directional light (its attenuation is always 1)");
    field.expect_object({"type", "direction", "ambient", "diffuse", "specular", "color",
                         "ambient_intensity", "diffuse_intensity", "specular_intensity"});
    const JsonField direction = field.required("direction");
    const Vec3 d = direction.vec3();
    if (d == Vec3::Zero()) direction.fail("must not be zero");
    // Scale-safe (unit_vector): 1e200 or 1e-200 components neither overflow nor underflow;
    // |d̂| = 1 within a few ulps of double.
    light.direction = unit_vector(d);
  }
  read_light_colours(field, light);
  return light;
}

}  // namespace shadeproof::model::detail
