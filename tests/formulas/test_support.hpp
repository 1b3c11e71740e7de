// Shared by the formulas tests: the scalar types every identity runs at, tolerances derived
// from each type's epsilon, and seeded inputs.
#pragma once

#include "shadeproof/formulas/scalar.hpp"
#include "shadeproof/formulas/vectors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <string>

namespace shadeproof::formulas::testing {

// The precision mpfr_float runs at in the typed tests.
inline constexpr int kMpfrTestBits = 200;

using AllScalars =
    ::testing::Types<float, double, long double, float128, bin_float50, mpfr_float>;

// Gives the typed tests readable names.
struct ScalarName {
  template <class S>
  static std::string GetName(int) {
    if constexpr (std::is_same_v<S, float>) return "float";
    if constexpr (std::is_same_v<S, double>) return "double";
    if constexpr (std::is_same_v<S, long double>) return "long_double";
    if constexpr (std::is_same_v<S, float128>) return "float128";
    if constexpr (std::is_same_v<S, bin_float50>) return "bin_float50";
    if constexpr (std::is_same_v<S, mpfr_float>) return "mpfr200";
    return "unknown";
  }
};

// A typed fixture: holds mpfr_float at kMpfrTestBits for the whole test.
template <class S>
class ScalarTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if constexpr (is_mpfr_v<S>) precision_.emplace(kMpfrTestBits);
  }
  void TearDown() override { precision_.reset(); }

 private:
  std::optional<MpfrPrecision> precision_;
};

// Unit roundoff-based tolerance: k·ε, ε = 2^(1−p) for the type's p significand bits.
template <class S>
S tolerance(double k) {
  using std::ldexp;
  return S(k) * ldexp(S(1), 1 - significand_bits<S>());
}

// |a − b| ≤ tol·max(|b|, floor): relative, with an absolute floor for values near 0.
template <class S>
::testing::AssertionResult near_rel(const S& a, const S& b, const S& tol, const S& floor_value) {
  using std::abs;
  using std::max;
  const S scale_value = max(S(abs(b)), floor_value);
  const S err = abs(S(a - b));
  if (err <= tol * scale_value) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "a = " << a << ", b = " << b << ", |a − b| = " << err << " > " << tol * scale_value;
}

template <class S>
::testing::AssertionResult near_vec(const Vec3<S>& a, const Vec3<S>& b, const S& tol,
                                    const S& floor_value) {
  for (int i = 0; i < 3; ++i) {
    auto r = near_rel(a[i], b[i], tol, floor_value);
    if (!r) return r << " (component " << i << ")";
  }
  return ::testing::AssertionSuccess();
}

template <class S>
Vec3<S> vec(double x, double y, double z) {
  return Vec3<S>(from_double<S>(x), from_double<S>(y), from_double<S>(z));
}

// Seeded inputs (std::mt19937_64 has a fixed sequence; the distributions below are written
// out so that the values do not depend on the standard library).
class Inputs {
 public:
  explicit Inputs(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [lo, hi), 53 random bits.
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }
  // A direction in the upper hemisphere around +z (z ≥ zmin), normalised in double.
  Eigen::Vector3d hemisphere(double zmin = 0.05) {
    for (;;) {
      const Eigen::Vector3d v(uniform(-1, 1), uniform(-1, 1), uniform(zmin, 1));
      const double n = v.norm();
      if (n > 0.1 && n <= 1.0 && v.z() / n >= zmin) return v / n;
    }
  }
  std::uint64_t bits() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace shadeproof::formulas::testing
