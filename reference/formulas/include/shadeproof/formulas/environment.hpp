// The analytic environment looked up by the reflected and refracted view vectors
// (docs/conventions.md, "Environment terms").
#pragma once

#include "shadeproof/formulas/vectors.hpp"
#include "shadeproof/model/scene.hpp"

#include <boost/math/constants/constants.hpp>

#include <algorithm>

namespace shadeproof::formulas {

// env(d) of the `sky` kind, with u = d/|d| and y = u_y:
// - y ≥ 0: horizon + (zenith − horizon)·y;
// - y < 0: ground, or checker when ⌊nφ/π⌋ + ⌊nθ/π⌋ is odd, with φ = atan2(u_z, u_x),
//   θ = acos(y), n = checker_cells (n = 0: always ground).
// y is clamped to [−1, 1] before acos: the rounding of u may put it one ulp outside.
// d = 0 or a NaN component gives NaN in every channel.
template <class S>
Vec3<S> sky(const Vec3<S>& d, const model::Environment& env) {
  using std::acos;
  using std::atan2;
  using std::floor;
  using std::max;
  using std::min;
  const Vec3<S> u = normalize(d);
  const S y = u.y();
  if (y != y) return Vec3<S>(y, y, y);
  if (y >= S(0)) {
    const Vec3<S> horizon = from_double<S>(env.horizon), zenith = from_double<S>(env.zenith);
    return Vec3<S>(horizon + scale(y, Vec3<S>(zenith - horizon)));
  }
  const Vec3<S> ground = from_double<S>(env.ground);
  if (env.checker_cells == 0) return ground;
  const S pi = boost::math::constants::pi<S>();
  const S n = S(env.checker_cells);
  const S phi = atan2(u.z(), u.x());
  const S theta = acos(max(S(-1), min(y, S(1))));
  // Both floors are small integers, so their sum and its halving are exact in S.
  const S cells = floor(n * phi / pi) + floor(n * theta / pi);
  const S half = cells / S(2);
  const bool odd = floor(half) != half;
  return odd ? from_double<S>(env.checker) : ground;
}

// env(d) for the scene's kind: none → 0, sky → sky(d, env).
template <class S>
Vec3<S> environment(const Vec3<S>& d, const model::Environment& env) {
  switch (env.kind) {
    case model::EnvironmentKind::none: return Vec3<S>(S(0), S(0), S(0));
    case model::EnvironmentKind::sky: return sky(d, env);
  }
  return Vec3<S>(S(0), S(0), S(0));
}

}  // namespace shadeproof::formulas
