// The camera in the chosen scalar S (docs/conventions.md, "Camera and pixels").
#pragma once

#include "shadeproof/formulas/scalar.hpp"
#include "shadeproof/formulas/vectors.hpp"
#include "shadeproof/model/scene.hpp"

#include <boost/math/constants/constants.hpp>

namespace shadeproof::reference {

using formulas::Vec3;

template <class S>
struct CameraS {
  Vec3<S> eye, forward, right, up;  // up is up' = right × forward
  S t;                              // tan(fov_y / 2)
  S a;                              // aspect W/H
  S near_plane, far_plane;
  S width, height;                  // W, H as scalars
  int width_px = 0, height_px = 0;
};

// forward = normalize(target − eye), right = normalize(forward × up), up' = right × forward.
// Every input converted exactly (from_double); tan and π evaluated in S.
template <class S>
CameraS<S> make_camera(const model::Camera& c) {
  using std::tan;
  CameraS<S> cam;
  cam.eye = formulas::from_double<S>(c.eye);
  cam.forward = formulas::normalize(Vec3<S>(formulas::from_double<S>(c.target) - cam.eye));
  cam.right = formulas::normalize(formulas::cross(cam.forward, formulas::from_double<S>(c.up)));
  cam.up = formulas::cross(cam.right, cam.forward);
  const S half_angle = formulas::from_double<S>(c.fov_y_deg) * boost::math::constants::pi<S>() /
                       S(360);
  cam.t = tan(half_angle);
  cam.width = S(c.width);
  cam.height = S(c.height);
  cam.a = cam.width / cam.height;
  cam.near_plane = formulas::from_double<S>(c.near_plane);
  cam.far_plane = formulas::from_double<S>(c.far_plane);
  cam.width_px = c.width;
  cam.height_px = c.height;
  return cam;
}

// View space: x = right, y = up', z = −forward. Its depth is w = −z = (p − eye)·forward.
template <class S>
Vec3<S> to_view(const CameraS<S>& cam, const Vec3<S>& p) {
  const Vec3<S> d = p - cam.eye;
  return Vec3<S>(formulas::dot(d, cam.right), formulas::dot(d, cam.up),
                 S(-formulas::dot(d, cam.forward)));
}

// Screen position in pixels (y down) of a view-space point with w = −zv > 0:
// sx = (1 + xv/(w·t·a))·W/2, sy = (1 − yv/(w·t))·H/2.
template <class S>
S screen_x(const CameraS<S>& cam, const S& xv, const S& w) {
  return (S(1) + xv / (w * cam.t * cam.a)) * cam.width / S(2);
}
template <class S>
S screen_y(const CameraS<S>& cam, const S& yv, const S& w) {
  return (S(1) - yv / (w * cam.t)) * cam.height / S(2);
}

// The primary ray's direction through pixel (x, y), not normalised:
// d = forward + ((2(x+½)/W − 1)·t·a)·right + ((1 − 2(y+½)/H)·t)·up'.
template <class S>
Vec3<S> primary_direction(const CameraS<S>& cam, int x, int y) {
  const S sx = (S(2) * (S(x) + S(0.5)) / cam.width - S(1)) * cam.t * cam.a;
  const S sy = (S(1) - S(2) * (S(y) + S(0.5)) / cam.height) * cam.t;
  return Vec3<S>(cam.forward + sx * cam.right + sy * cam.up);
}

}  // namespace shadeproof::reference
