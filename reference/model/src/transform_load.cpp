// An object's "transform" (docs/scene-format.md#transforms): world = T·R·S·object.
#include "loader_parts.hpp"

#include <Eigen/LU>

#include <cmath>
#include <numbers>

namespace shadeproof::model::detail {

namespace {

// (cos, sin) of an angle in degrees. Whole multiples of 90° are exact (cos 90° = 0, not
// the 6.1e-17 of cos(π/2 rounded)), so axis-aligned rotations keep axis-aligned geometry;
// other angles are reduced modulo 360 exactly (fmod) before the conversion to radians.
std::array<double, 2> cos_sin_degrees(double degrees) {
  const double d = std::fmod(degrees, 360.0);
  if (std::fmod(d, 90.0) == 0.0) {
    const int quarter = static_cast<int>(std::lround(d / 90.0)) & 3;  // −270..270 → 0..3
    const std::array<double, 2> table[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    return table[quarter];
  }
  const double radians = d * (std::numbers::pi / 180.0);
  return {std::cos(radians), std::sin(radians)};
}

// Rodrigues: R = cos a·I + sin a·[k]× + (1 − cos a)·k kᵀ, k the unit axis (right-handed:
// counter-clockwise looking from +k toward the origin).
Eigen::Matrix3d rotation(const JsonField& field) {
  field.expect_object({"axis", "degrees"});
  const JsonField axis_field = field.required("axis");
  const Vec3 axis = axis_field.vec3();
  if (axis == Vec3::Zero()) axis_field.fail("must not be zero");
  const Vec3 k = axis / axis.stableNorm();
  const auto [c, s] = cos_sin_degrees(field.required("degrees").number());
  Eigen::Matrix3d cross;
  cross << 0, -k.z(), k.y(), k.z(), 0, -k.x(), -k.y(), k.x(), 0;
  return c * Eigen::Matrix3d::Identity() + s * cross + (1 - c) * (k * k.transpose());
}

Mat4 explicit_matrix(const JsonField& field) {
  if (field.array_size() != 16)
    field.fail("expected an array of 16 numbers (row-major 4x4), got an array of " +
               std::to_string(field.value().size()));
  Mat4 m;
  for (std::size_t i = 0; i < 16; ++i)
    m(static_cast<Eigen::Index>(i / 4), static_cast<Eigen::Index>(i % 4)) =
        field.element(i).number();
  if (m.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
    field.fail("the last row must be 0 0 0 1 (an affine transform), got " +
               format_number(m(3, 0)) + " " + format_number(m(3, 1)) + " " +
               format_number(m(3, 2)) + " " + format_number(m(3, 3)));
  return m;
}

}  // namespace

Mat4 read_transform(const JsonField& field) {
  if (!field.value().is_object()) field.fail("expected an object, got " + json_kind(field.value()));
  Mat4 m = Mat4::Identity();
  if (field.has("matrix")) {
    field.expect_object({"matrix"});
    m = explicit_matrix(field.required("matrix"));
  } else {
    field.expect_object({"scale", "rotate", "translate", "matrix"});
    Eigen::Matrix3d scale = Eigen::Matrix3d::Identity();
    if (const auto s = field.find("scale")) {
      const Vec3 v = s->value().is_number() ? Vec3::Constant(s->number()) : s->vec3();
      for (Eigen::Index i = 0; i < 3; ++i)
        if (v[i] == 0)
          (s->value().is_number() ? *s : s->element(static_cast<std::size_t>(i)))
              .fail("a scale factor must not be 0");
      scale = v.asDiagonal();
    }
    Eigen::Matrix3d rotate = Eigen::Matrix3d::Identity();
    if (const auto r = field.find("rotate")) {
      if (r->value().is_array()) {
        // Applied in order: the first rotation acts first, R = Rn ⋯ R2·R1.
        for (std::size_t i = 0; i < r->array_size(); ++i) rotate = rotation(r->element(i)) * rotate;
      } else {
        rotate = rotation(*r);
      }
    }
    m.topLeftCorner<3, 3>() = rotate * scale;
    if (const auto t = field.find("translate")) m.topRightCorner<3, 1>() = t->vec3();
  }
  // Singular (or too close to it to invert meaningfully): |det| relative to the product of
  // the row lengths (Hadamard's bound, so the test does not depend on the overall scale) at
  // most 1e-12. Computed as the determinant of the rows made unit first, so that neither
  // the determinant nor the bound overflows (scale 1e150) or underflows (1e-150).
  const Eigen::Matrix3d a = m.topLeftCorner<3, 3>();
  Eigen::Matrix3d unit_rows = a;
  for (Eigen::Index i = 0; i < 3; ++i) {
    const double length = a.row(i).stableNorm();
    if (length > 0) unit_rows.row(i) /= length;
  }
  const double relative = unit_rows.determinant();
  if (!(std::abs(relative) > 1e-12))
    field.fail("the transform is singular (its 3x3 part's determinant is " +
               format_number(relative) + " times the product of its row lengths)");
  return m;
}

}  // namespace shadeproof::model::detail
