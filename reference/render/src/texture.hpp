// Solid textures (model::Texture, docs/scene-format.md#texture): the material's terms at a
// world position. Not a lecture formula: the lighting equation is the lecture's, with Ka, Kd
// and E replaced by c⊗Ka, c⊗Kd, c⊗E, c the texture's colour at the point.
#pragma once

#include "shadeproof/formulas/illumination.hpp"
#include "shadeproof/formulas/scalar.hpp"
#include "shadeproof/model/scene.hpp"

#include <array>

namespace shadeproof::reference {

using formulas::Vec3;

template <class S>
struct TextureS {
  model::TextureKind kind = model::TextureKind::none;
  std::array<Vec3<S>, 2> colors;
  S size;
};

template <class S>
TextureS<S> make_texture(const model::Texture& t) {
  TextureS<S> out;
  out.kind = t.kind;
  out.colors = {formulas::from_double<S>(t.colors[0]), formulas::from_double<S>(t.colors[1])};
  out.size = formulas::from_double<S>(t.size);
  return out;
}

// A checker cell boundary is ambiguous to another renderer within this distance, relative to
// the point's size max(|x|, |y|, |z|, s): two hit points computed in double differ by some
// 1e-15 relative (more after refraction), but POV-Ray keeps a mesh triangle's plane in single
// precision (docs/povray.md, PovrayMeshStorage), so its hit points on meshes can be off by
// ~2⁻²⁴ ≈ 6e-8 relative: 1e-7 covers that (grazing rays, which stretch it, can exceed it).
// A point that close to a cell boundary may take either colour.
inline constexpr double kCheckerAmbiguity = 1e-7;

// The checker's parity at P: (floor(x/s) + floor(y/s) + floor(z/s)) mod 2, 0 or 1; each
// floor is reduced mod 2 first (f − 2·floor(f/2), exact for an integral f), so no integer
// conversion can overflow. Domain: finite P. Exact: x/s is one rounding in S, floor and the
// reduction are exact. `near_boundary` is set when some coordinate lies within
// kCheckerAmbiguity·max(|x|, |y|, |z|, s) of a cell boundary (in world units).
template <class S>
int checker_parity(const Vec3<S>& P, const S& size, bool& near_boundary) {
  using std::abs;
  using std::floor;
  using std::max;
  int parity = 0;
  const S scale = max(max(S(abs(P[0])), S(abs(P[1]))), max(S(abs(P[2])), size));
  near_boundary = false;
  for (int k = 0; k < 3; ++k) {
    const S u = P[k] / size;
    const S f = floor(u);
    const S bit = f - S(2) * floor(f / S(2));
    parity ^= bit != S(0) ? 1 : 0;
    const S gap = u - f < S(f + S(1)) - u ? S(u - f) : S(S(f + S(1)) - u);  // in cells
    if (gap * size <= S(kCheckerAmbiguity) * scale) near_boundary = true;
  }
  return parity;
}

// The material's terms at P: with a checker, c⊗Ka, c⊗Kd, c⊗E for the cell colour c; Ks and
// the model unchanged.
template <class S>
formulas::MaterialTerms<S> textured_terms(const formulas::MaterialTerms<S>& terms,
                                          const TextureS<S>& texture, const Vec3<S>& P,
                                          bool& near_boundary) {
  near_boundary = false;
  if (texture.kind == model::TextureKind::none) return terms;
  const Vec3<S>& c = texture.colors[static_cast<std::size_t>(
      checker_parity(P, texture.size, near_boundary))];
  formulas::MaterialTerms<S> out = terms;
  out.Ka = c.cwiseProduct(terms.Ka);
  out.Kd = c.cwiseProduct(terms.Kd);
  out.E = c.cwiseProduct(terms.E);
  return out;
}

}  // namespace shadeproof::reference
