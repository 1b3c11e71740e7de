// The scalar types the formulas are instantiated at, exact conversion in, correctly rounded
// conversion out, and the choice of type by significand bits.
//
// Every formula in this folder is a template on S ∈ {float, double, long double, float128,
// bin_float50, mpfr_float}. All multiprecision types have expression templates off, so
// that Eigen (through boost/multiprecision/eigen.hpp) stores and combines them like any
// scalar, and `auto` never captures an unevaluated expression.
#pragma once

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/float128.hpp>
#include <boost/multiprecision/mpfr.hpp>
// eigen.hpp after the backends: it specialises Eigen::NumTraits for every number<>.
#include <boost/multiprecision/eigen.hpp>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include <mpfr.h>

namespace shadeproof::formulas {

// Vectors and RGB colours alike.
template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;

using float128 = boost::multiprecision::float128;  // IEEE binary128 (113 bits), libquadmath
using bin_float50 = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<50>,
                                                  boost::multiprecision::et_off>;
using mpfr_float = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<0>,
                                                 boost::multiprecision::et_off>;

template <class S>
inline constexpr bool is_mpfr_v = std::is_same_v<S, mpfr_float>;

// The significand bits of S, the implicit bit included: 24, 53, 64, 113, 168 for
// bin_float50; for mpfr_float the precision a value constructed now receives (see
// MpfrPrecision for how that relates to the bits asked for).
template <class S>
int significand_bits() {
  if constexpr (is_mpfr_v<S>) {
    const mpfr_float probe;
    return static_cast<int>(mpfr_get_prec(probe.backend().data()));
  } else {
    return std::numeric_limits<S>::digits;
  }
}

// x as an S. Exact for every S here (each has at least 53 significand bits and a wider
// exponent range than double), except for float, where it is the correctly rounded
// narrowing, and mpfr_float below 53 bits, where MPFR rounds to nearest.
template <class S>
S from_double(double x) {
  return S(x);
}

template <class S>
Vec3<S> from_double(const Eigen::Vector3d& v) {
  return Vec3<S>(from_double<S>(v.x()), from_double<S>(v.y()), from_double<S>(v.z()));
}

namespace detail {

// Round-to-nearest-even of any binary floating-point S with more significand bits and a
// wider exponent range than float, by exact steps only: with |x| = m·2^e, m ∈ [½, 1), the
// float grid spacing near x is 2^q, q = max(e − 24, −149) (−149: the subnormal spacing).
// y = |x|·2^−q is exact (a power-of-two scaling in S), f = ⌊y⌋ and y − f are exact (the
// fraction of y needs no more bits than y has), so the tie test is exact; f·2^q is then a float exactly, or overflows to
// infinity, which is the correctly rounded result of |x| ≥ 2^128(1 − 2^−25).
template <class S>
float round_binary_to_float(const S& x) {
  using std::floor;
  using std::frexp;
  using std::ldexp;
  using std::signbit;
  if (x != x) return std::numeric_limits<float>::quiet_NaN();
  const bool negative = x < 0 || (x == 0 && signbit(x));
  const S a = negative ? S(-x) : x;
  if (a == 0) return negative ? -0.0f : 0.0f;
  if (a > S(std::numeric_limits<float>::max()) * 2) {  // includes infinity
    return negative ? -std::numeric_limits<float>::infinity()
                    : std::numeric_limits<float>::infinity();
  }
  int e = 0;
  (void)frexp(a, &e);
  const int q = e - 24 > -149 ? e - 24 : -149;
  const S y = ldexp(a, -q);
  S f = floor(y);
  const S rest = y - f;
  const S half = S(1) / 2;
  const double fd = static_cast<double>(f);  // an integer < 2^24: exact
  const bool odd = std::fmod(fd, 2.0) != 0.0;
  const double k = (rest > half || (rest == half && odd)) ? fd + 1.0 : fd;
  const float r = std::ldexp(static_cast<float>(k), q);  // k ≤ 2^24: exact, or ±inf
  return negative ? -r : r;
}

}  // namespace detail

// x rounded to the nearest float, ties to even, in one rounding (never through double):
// subnormal results are the correctly rounded subnormals, |x| ≥ 2^128(1 − 2^−25) gives ±inf,
// ±0 keeps its sign, NaN gives NaN.
// - double, long double: the hardware conversion (IEEE 754 round to nearest).
// - float128: __float128 → float (libgcc's soft-float truncation, correctly rounded).
// - mpfr_float: mpfr_get_flt(·, MPFR_RNDN).
// - bin_float50: detail::round_binary_to_float (exact steps, see above).
template <class S>
float to_float(const S& x) {
  if constexpr (std::is_same_v<S, float>) {
    return x;
  } else if constexpr (std::is_same_v<S, double> || std::is_same_v<S, long double>) {
    return static_cast<float>(x);
  } else if constexpr (std::is_same_v<S, float128>) {
    return static_cast<float>(x.backend().value());
  } else if constexpr (is_mpfr_v<S>) {
    return mpfr_get_flt(x.backend().data(), MPFR_RNDN);
  } else {
    return detail::round_binary_to_float(x);
  }
}

template <class S>
Eigen::Vector3f to_float(const Vec3<S>& v) {
  return Eigen::Vector3f(to_float(v.x()), to_float(v.y()), to_float(v.z()));
}

// ---------------------------------------------------------------------------------------
// Precision of mpfr_float.
//
// Boost 1.74 (Debian 12) keeps the default precision of mpfr_float_backend<0> in *decimal*
// digits d, in one process-wide atomic (no per-thread default), and gives a new value
// digits10_2_2(d) = ⌊1000d/301⌋ + (1 or 2) bits; every arithmetic operation also sets that
// default to its operands' precision while it creates its result. Two consequences:
// - Not every bit count is reachable. MpfrPrecision(bits) chooses the smallest d whose
//   values have at least `bits` bits; they have at most 4 more (significand_bits() and
//   mpfr_get_prec() say exactly how many). Results of arithmetic keep that precision.
// - Threads share the default. Any number of threads may hold an MpfrPrecision of the same
//   precision at once (each TBB task constructs one: that is cheap and safe); a scope of a
//   different precision may be opened only by a thread that holds every open scope (nesting,
//   e.g. re-evaluating at 2p inside a p scope). Anything else would silently change the
//   precision of another thread's values, so the constructor throws std::logic_error instead.
// The thread's MPFR default (mpfr_set_default_prec, thread-local in MPFR) is set to the same
// bits for the scope, for code that calls MPFR directly.
namespace detail {

// Boost's own conversion (boost/multiprecision/detail/digits.hpp).
inline unsigned long mpfr_bits_of_digits10(unsigned long d10) {
  return (d10 * 1000uL) / 301uL + ((d10 * 1000uL) % 301 ? 2u : 1u);
}

inline unsigned mpfr_digits10_for_bits(int bits) {
  unsigned d = 1;
  while (mpfr_bits_of_digits10(d) < static_cast<unsigned long>(bits)) ++d;
  return d;
}

// The open scopes, bottom to top: the digits10 set by a level, the default before it, and
// how many MpfrPrecision objects share it.
struct MpfrScopeLevel {
  unsigned digits10;
  unsigned previous_digits10;
  int holders;
};

struct MpfrScopes {
  std::mutex mutex;
  std::vector<MpfrScopeLevel> levels;
  int open = 0;  // MpfrPrecision objects alive, all threads
};

inline MpfrScopes& mpfr_scopes() {
  static MpfrScopes scopes;
  return scopes;
}

inline int& mpfr_scopes_of_this_thread() {
  thread_local int count = 0;
  return count;
}

}  // namespace detail

class MpfrPrecision {
 public:
  // bits ≥ 2. See above for the precision the values receive.
  explicit MpfrPrecision(int bits) {
    if (bits < 2) throw std::invalid_argument("MpfrPrecision: bits must be at least 2");
    auto& scopes = detail::mpfr_scopes();
    const unsigned d = detail::mpfr_digits10_for_bits(bits);
    const std::lock_guard<std::mutex> lock(scopes.mutex);
    if (!scopes.levels.empty() && scopes.levels.back().digits10 == d) {
      ++scopes.levels.back().holders;
      level_ = scopes.levels.size() - 1;
    } else {
      if (scopes.open > detail::mpfr_scopes_of_this_thread()) {
        throw std::logic_error(
            "MpfrPrecision: " + std::to_string(bits) + " bits requested while another thread "
            "computes at " + std::to_string(detail::mpfr_bits_of_digits10(
                                 scopes.levels.back().digits10)) +
            " bits; the mpfr_float default precision of Boost 1.74 is process-wide");
      }
      scopes.levels.push_back({d, mpfr_float::default_precision(), 1});
      mpfr_float::default_precision(d);
      level_ = scopes.levels.size() - 1;
    }
    ++scopes.open;
    ++detail::mpfr_scopes_of_this_thread();
    previous_mpfr_default_ = mpfr_get_default_prec();
    mpfr_set_default_prec(static_cast<mpfr_prec_t>(detail::mpfr_bits_of_digits10(d)));
  }

  ~MpfrPrecision() {
    mpfr_set_default_prec(previous_mpfr_default_);
    auto& scopes = detail::mpfr_scopes();
    const std::lock_guard<std::mutex> lock(scopes.mutex);
    --scopes.levels[level_].holders;
    --scopes.open;
    --detail::mpfr_scopes_of_this_thread();
    // Pop every finished level from the top, restoring the default each one replaced.
    while (!scopes.levels.empty() && scopes.levels.back().holders == 0) {
      mpfr_float::default_precision(scopes.levels.back().previous_digits10);
      scopes.levels.pop_back();
    }
  }

  MpfrPrecision(const MpfrPrecision&) = delete;
  MpfrPrecision& operator=(const MpfrPrecision&) = delete;

 private:
  std::size_t level_ = 0;
  mpfr_prec_t previous_mpfr_default_ = 53;
};

// The name of the scalar type with_precision(bits, …) uses.
inline std::string scalar_name(int bits) {
  switch (bits) {
    case 24: return "float";
    case 53: return "double";
    case 64: return "long double";
    case 113: return "float128";
    default: return "mpfr";
  }
}

// Calls f.template operator()<S>() with S chosen by significand bits: float for 24, double
// for 53, long double for 64 (x87 extended), float128 for 113, otherwise mpfr_float with an
// MpfrPrecision(bits) in scope for the duration of the call. Every instantiation of f must
// return the same type.
template <class F>
decltype(auto) with_precision(int bits, F&& f) {
  switch (bits) {
    case 24: return std::forward<F>(f).template operator()<float>();
    case 53: return std::forward<F>(f).template operator()<double>();
    case 64: return std::forward<F>(f).template operator()<long double>();
    case 113: return std::forward<F>(f).template operator()<float128>();
    default: {
      const MpfrPrecision scope(bits);
      return std::forward<F>(f).template operator()<mpfr_float>();
    }
  }
}

}  // namespace shadeproof::formulas
