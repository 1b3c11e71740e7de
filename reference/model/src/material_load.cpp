// The "materials" object of scene.json (docs/scene-format.md#materials).
#include "loader_parts.hpp"

namespace shadeproof::model::detail {

namespace {

// F0 = ((η − 1)/(η + 1))², the normal-incidence reflectance of a dielectric of relative
// index η (Fresnel at cos θ = 1).
double normal_incidence_reflectance(double ior) {
  const double r = (ior - 1.0) / (ior + 1.0);
  return r * r;
}

// Ranges outside which some backend's float32 arithmetic, or the formula itself, leaves its
// documented value (docs/scene-format.md#materials): an ior of 1e300 or 1e-300 gives F0 = 1,
// a roughness of 1e-300 squares to 0 in float32, a shininess of 1e308 is inf in float32.
constexpr double kMinIor = 0.01, kMaxIor = 100;
constexpr double kMinRoughness = 1e-3;
constexpr double kMaxShininess = 1e6;

double read_ior(const JsonField& field) { return field.number_in(kMinIor, false, kMaxIor, false); }

CookTorrance read_cook_torrance(const JsonField& field) {
  field.expect_object({"roughness", "distribution", "fresnel", "f0", "ior"});
  CookTorrance ct;
  if (const auto m = field.find("roughness")) ct.roughness = m->number_in(kMinRoughness, false, 1, false);
  ct.distribution = choice_or(field, "distribution", {"beckmann", "ggx"}, ct.distribution);
  ct.fresnel = choice_or(field, "fresnel", {"exact", "schlick"}, ct.fresnel);
  if (const auto f0 = field.find("f0")) {
    if (field.has("ior")) field.required("ior").fail("cannot be combined with 'f0' (give one)");
    ct.f0 = f0->vec3();
    for (std::size_t i = 0; i < 3; ++i) f0->element(i).number_in(0, false, 1, true);
  } else if (const auto ior = field.find("ior")) {
    ct.f0 = Color::Constant(normal_incidence_reflectance(read_ior(*ior)));
  }
  return ct;
}

// {"type": "checker", "colors": [c0, c1], "size": s} (docs/scene-format.md#texture).
Texture read_texture(const JsonField& field) {
  field.expect_object({"type", "colors", "size"});
  Texture t;
  field.required("type").choice({"checker"});
  t.kind = TextureKind::checker;
  const JsonField colors = field.required("colors");
  if (colors.array_size() != 2)
    colors.fail("expected an array of 2 colours, got an array of " +
                std::to_string(colors.array_size()));
  for (std::size_t i = 0; i < 2; ++i) t.colors[i] = colors.element(i).color();
  if (const auto s = field.find("size")) t.size = s->positive();
  return t;
}

Material read_material(const JsonField& field, const std::string& name) {
  field.expect_object({"ambient", "diffuse", "specular", "emission", "shininess",
                       "specular_model", "cook_torrance", "reflect", "refract", "ior",
                       "texture"});
  Material m;
  m.name = name;
  m.ambient = color_or(field, "ambient", m.ambient);
  m.diffuse = color_or(field, "diffuse", m.diffuse);
  m.specular = color_or(field, "specular", m.specular);
  m.emission = color_or(field, "emission", m.emission);
  if (const auto n = field.find("shininess")) m.shininess = n->number_in(0, false, kMaxShininess, false);
  m.specular_model = choice_or(field, "specular_model",
                               {"none", "phong", "blinn", "cook_torrance"}, m.specular_model);
  if (const auto ct = field.find("cook_torrance")) m.cook_torrance = read_cook_torrance(*ct);
  if (const auto w = field.find("reflect")) m.reflect = w->number_in(0, false, JsonField::kMaxColour, false);
  if (const auto w = field.find("refract")) m.refract = w->number_in(0, false, JsonField::kMaxColour, false);
  if (const auto ior = field.find("ior")) m.ior = read_ior(*ior);
  if (const auto t = field.find("texture")) m.texture = read_texture(*t);
  return m;
}

}  // namespace

std::vector<Material> read_materials(const JsonField& field) {
  if (!field.value().is_object())
    field.fail("expected an object mapping names to materials, got " + json_kind(field.value()));
  if (field.value().empty()) field.fail("must define at least one material");
  std::vector<Material> materials;
  for (const auto& [name, unused] : field.value().items()) {
    const JsonField material = field.member(name);
    if (name.empty()) material.fail("a material name must not be empty");
    materials.push_back(read_material(material, name));
  }
  return materials;
}

}  // namespace shadeproof::model::detail
