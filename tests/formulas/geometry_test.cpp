// Vectors, normals, reflection and refraction: closed forms and identities at every scalar
// type, with tolerances in units of the type's ε = 2^(1−p).
#include "shadeproof/formulas/normals.hpp"
#include "shadeproof/formulas/reflection.hpp"
#include "test_support.hpp"

#include <array>
#include <vector>

namespace shadeproof::formulas::testing {
namespace {

template <class S>
class Geometry : public ScalarTest<S> {};
TYPED_TEST_SUITE(Geometry, AllScalars, ScalarName);

// Unit vector prepared in S (input preparation, not an expected value).
template <class S>
Vec3<S> unit(const Eigen::Vector3d& d) {
  using std::sqrt;
  const Vec3<S> v = from_double<S>(d);
  const S l = sqrt(v.x() * v.x() + v.y() * v.y() + v.z() * v.z());
  return Vec3<S>(v.x() / l, v.y() / l, v.z() / l);
}

template <class S>
bool is_nan(const S& x) {
  return x != x;
}

TYPED_TEST(Geometry, VectorAlgebraOnSmallIntegersIsExact) {
  using S = TypeParam;
  const Vec3<S> a = vec<S>(1, 2, 3), b = vec<S>(4, 5, 6);
  EXPECT_EQ(dot(a, b), S(32));
  EXPECT_EQ(cross(a, b), vec<S>(-3, 6, -3));
  EXPECT_EQ(cross(b, a), vec<S>(3, -6, 3));
  EXPECT_EQ(hadamard(a, b), vec<S>(4, 10, 18));
  EXPECT_EQ(length(vec<S>(3, 4, 12)), S(13));
}

TYPED_TEST(Geometry, NormalizeDividesByTheLength) {
  using S = TypeParam;
  using std::sqrt;
  // (3, 4, 12)/13: each component within 2ε of the exact quotient.
  const Vec3<S> n = normalize(vec<S>(3, 4, 12));
  const Vec3<S> expected(S(3) / S(13), S(4) / S(13), S(12) / S(13));
  EXPECT_TRUE(near_vec(n, expected, tolerance<S>(2), S(0)));
  // A zero vector gives NaN, never a made-up direction.
  const Vec3<S> z = normalize(vec<S>(0, 0, 0));
  EXPECT_TRUE(is_nan(z.x()) && is_nan(z.y()) && is_nan(z.z()));
}

TYPED_TEST(Geometry, FaceNormalIsTheUnitCrossProductOrthogonalToTheTriangle) {
  using S = TypeParam;
  // The axis triangle: exactly +z.
  EXPECT_EQ(face_normal(vec<S>(0, 0, 0), vec<S>(1, 0, 0), vec<S>(0, 1, 0)), vec<S>(0, 0, 1));
  // p0 = (1,0,0), p1 = (0,2,0), p2 = (0,0,3): (−1,2,0) × (−1,0,3) = (6,3,2), |n| = 7.
  const Vec3<S> p0 = vec<S>(1, 0, 0), p1 = vec<S>(0, 2, 0), p2 = vec<S>(0, 0, 3);
  EXPECT_EQ(face_normal_unnormalized(p0, p1, p2), vec<S>(6, 3, 2));
  const Vec3<S> n = face_normal(p0, p1, p2);
  EXPECT_TRUE(near_vec(n, Vec3<S>(S(6) / S(7), S(3) / S(7), S(2) / S(7)), tolerance<S>(2), S(0)));
  // n · (p − p0) = 0 on the plane.
  EXPECT_TRUE(near_rel(dot(n, Vec3<S>(p1 - p0)), S(0), tolerance<S>(8), S(1)));
  EXPECT_TRUE(near_rel(dot(n, Vec3<S>(p2 - p0)), S(0), tolerance<S>(8), S(1)));
  // Swapping two vertices flips it.
  EXPECT_EQ(face_normal(p0, p2, p1), Vec3<S>(-n));
  // A degenerate triangle has no normal.
  EXPECT_TRUE(is_nan(face_normal(p0, p1, Vec3<S>(p0 + p0 - p0)).x()));
}

TYPED_TEST(Geometry, VertexNormalOfACubeCornerIsTheDiagonal) {
  using S = TypeParam;
  using std::sqrt;
  // The corner (1,1,1) of the cube [0,1]³ and one triangle of each of its three faces,
  // counter-clockwise seen from outside.
  const Vec3<S> c = vec<S>(1, 1, 1);
  const std::vector<Vec3<S>> faces{
      face_normal(c, vec<S>(1, 0, 1), vec<S>(1, 0, 0)),   // x = 1
      face_normal(c, vec<S>(0, 1, 0), vec<S>(0, 1, 1)),   // y = 1
      face_normal(c, vec<S>(0, 1, 1), vec<S>(1, 0, 1))};  // z = 1
  EXPECT_EQ(faces[0], vec<S>(1, 0, 0));
  EXPECT_EQ(faces[1], vec<S>(0, 1, 0));
  EXPECT_EQ(faces[2], vec<S>(0, 0, 1));
  const S k = S(1) / sqrt(S(3));
  EXPECT_TRUE(near_vec(vertex_normal<S>(faces), Vec3<S>(k, k, k), tolerance<S>(4), S(0)));
  // The lecture's four faces: n = (n1 + n2 + n3 + n4)/|…|, here symmetric about +z.
  const std::vector<Vec3<S>> four{vec<S>(1, 0, 1), vec<S>(-1, 0, 1), vec<S>(0, 1, 1),
                                  vec<S>(0, -1, 1)};
  EXPECT_EQ(vertex_normal<S>(four), vec<S>(0, 0, 1));
  EXPECT_TRUE(is_nan(vertex_normal<S>(std::vector<Vec3<S>>{}).z()));
}

TYPED_TEST(Geometry, SphereNormalIsThePositionOnTheUnitSphere) {
  using S = TypeParam;
  // (2/3, 1/3, 2/3) lies on the unit sphere; ∇f/2 = p exactly.
  const Vec3<S> p(S(2) / S(3), S(1) / S(3), S(2) / S(3));
  EXPECT_EQ(sphere_normal(p), p);
  // Centre (1, 2, 3), radius 3, the point c + (2, 1, 2): n = (2, 1, 2)/3.
  const Vec3<S> n = sphere_normal(vec<S>(3, 3, 5), vec<S>(1, 2, 3), S(3));
  EXPECT_TRUE(near_vec(n, p, tolerance<S>(1), S(0)));
  EXPECT_TRUE(near_rel(length(n), S(1), tolerance<S>(4), S(0)));
}

TYPED_TEST(Geometry, ReflectionIsUnitAndMirrorsTheAngle) {
  using S = TypeParam;
  // A 3-4-5 case: L = (3, 0, 4)/5 about +z gives (−3, 0, 4)/5.
  const Vec3<S> R0 = reflect(Vec3<S>(S(3) / S(5), S(0), S(4) / S(5)), vec<S>(0, 0, 1));
  EXPECT_TRUE(near_vec(R0, Vec3<S>(S(-3) / S(5), S(0), S(4) / S(5)), tolerance<S>(4), S(1)));
  Inputs in(0x5eed0001);
  for (int i = 0; i < 64; ++i) {
    const Vec3<S> N = unit<S>(in.hemisphere(-1.0));
    const Vec3<S> L = unit<S>(in.hemisphere(-1.0));
    const Vec3<S> R = reflect(L, N);
    EXPECT_TRUE(near_rel(length(R), S(1), tolerance<S>(16), S(1))) << i;
    // θ_i = θ_r: N · R = N · L, and R, L, N coplanar.
    EXPECT_TRUE(near_rel(dot(N, R), dot(N, L), tolerance<S>(16), S(1))) << i;
    EXPECT_TRUE(near_rel(dot(cross(L, N), R), S(0), tolerance<S>(16), S(1))) << i;
    // The lecture's derivation gives the same vector.
    EXPECT_TRUE(near_vec(reflect_via_s(L, N), R, tolerance<S>(16), S(1))) << i;
  }
}

TYPED_TEST(Geometry, RefractionObeysSnellAndIsUnit) {
  using S = TypeParam;
  Inputs in(0x5eed0002);
  for (int i = 0; i < 64; ++i) {
    const Vec3<S> N = unit<S>(in.hemisphere(-1.0));
    Vec3<S> L = unit<S>(in.hemisphere(-1.0));
    if (dot(N, L) < S(0)) L = Vec3<S>(-L);
    const S eta = from_double<S>(in.uniform(1.0, 2.5));
    const Refraction<S> r = refract(L, N, eta);
    ASSERT_FALSE(r.total_internal_reflection) << "η > 1 never reflects totally";
    EXPECT_TRUE(near_rel(length(r.T), S(1), tolerance<S>(32), S(1))) << i;
    // η sin θ_t = sin θ_i, the sines as |N × ·|; T on the far side, cos θ_t = −N · T.
    EXPECT_TRUE(near_rel(S(eta * length(cross(N, r.T))), length(cross(N, L)), tolerance<S>(64),
                         S(1)))
        << i;
    EXPECT_TRUE(near_rel(r.cos_theta_t, S(-dot(N, r.T)), tolerance<S>(32), S(1))) << i;
    EXPECT_TRUE(near_rel(dot(cross(L, N), r.T), S(0), tolerance<S>(32), S(1))) << i;
  }
  // η = 1: straight through.
  const Vec3<S> L = Vec3<S>(S(3) / S(5), S(0), S(4) / S(5));
  EXPECT_TRUE(near_vec(refract(L, vec<S>(0, 0, 1), S(1)).T, Vec3<S>(-L), tolerance<S>(4), S(1)));
}

TYPED_TEST(Geometry, TotalInternalReflectionExactlyWhenTheRadicandIsNegative) {
  using S = TypeParam;
  using std::ldexp;
  using std::sqrt;
  const Vec3<S> N = vec<S>(0, 0, 1);
  const Vec3<S> grazing = vec<S>(1, 0, 0);  // cos θ_i = 0: radicand = 1 − 1/η²
  // η = 1: radicand exactly 0, the boundary itself: transmitted, cos θ_t = 0, T = −L.
  const Refraction<S> boundary = refract(grazing, N, S(1));
  EXPECT_FALSE(boundary.total_internal_reflection);
  EXPECT_EQ(boundary.cos_theta_t, S(0));
  EXPECT_EQ(boundary.T, vec<S>(-1, 0, 0));
  // Just below η = 1 the radicand is negative; just above, positive.
  const S tiny = ldexp(S(1), -(significand_bits<S>() / 2));
  const Refraction<S> below = refract(grazing, N, S(S(1) - tiny));
  EXPECT_TRUE(below.total_internal_reflection);
  EXPECT_EQ(below.cos_theta_t, S(0));
  EXPECT_EQ(below.T, vec<S>(0, 0, 0));
  EXPECT_FALSE(refract(grazing, N, S(S(1) + tiny)).total_internal_reflection);
  // η = ½: critical cos θ_i = √3/2 ≈ 0.8660254. Either side of it, well clear of rounding.
  for (const double c : {0.8650, 0.8670}) {
    const S cs = from_double<S>(c);
    const Vec3<S> Lc(sqrt(S(S(1) - cs * cs)), S(0), cs);
    EXPECT_EQ(refract(Lc, N, S(0.5)).total_internal_reflection, c < 0.8660254) << c;
  }
  // NaN is not negative: no TIR, NaN out.
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const Refraction<S> r = refract(Vec3<S>(nan, S(0), S(1)), N, S(1.5));
  EXPECT_FALSE(r.total_internal_reflection);
  EXPECT_TRUE(is_nan(r.T.x()));
}

}  // namespace
}  // namespace shadeproof::formulas::testing
