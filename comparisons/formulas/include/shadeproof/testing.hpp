// GoogleTest assertions that hold a float implementation of a lecture formula to the truth in
// ULP (docs/library.md, "A test helper"): the reference evaluates the formula at 256 bits
// (MPFR) from the same float inputs and rounds it once to float.
//
//   float my_blinn(const std::array<float, 3>& N, const std::array<float, 3>& H, float n);
//   EXPECT_FORMULA_ULP(blinn_specular, my_blinn, {N, H, n}, 4);
//   EXPECT_FORMULA_ULP_STIFF(blinn_specular, my_blinn, 4);   // every stiff case of the report
//
// A lambda whose body holds a comma must be named first: a macro argument cannot hold it.
//
// The formula is named as `shadeproof formulas --list` names it; its floats are the inputs
// then the parameters in that listing's order (blinn_specular: N, H; n). Each value of the
// braced list is a float or a 3-vector (anything with [0], [1], [2]). The function under test
// is called either with the C ABI of `formulas --variant` (const float* in, const float*
// params, float* out) or with one argument per parameter of its own: an arithmetic parameter
// takes one float, any other three (a std::array<float, 3>, an Eigen::Vector3f, a type
// constructible from {x, y, z}); it returns a float or a 3-vector. A failure prints the
// inputs, both values, the ULP distance and the bits of error.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace shadeproof::testing {

// One value of a braced list: a float or a 3-vector.
class Value {
 public:
  template <class T, std::enable_if_t<std::is_arithmetic_v<T>, int> = 0>
  Value(T x) : floats_{static_cast<float>(x)} {}  // NOLINT: implicit by design
  template <class V, std::enable_if_t<!std::is_arithmetic_v<V>, int> = 0,
            class = decltype(std::declval<const V&>()[2])>
  Value(const V& v)  // NOLINT: implicit by design
      : floats_{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])} {}
  const std::vector<float>& floats() const { return floats_; }

 private:
  std::vector<float> floats_;
};

// A formula's floats: its inputs then its parameters, as one flat list.
struct FormulaPoint {
  FormulaPoint() = default;
  FormulaPoint(std::initializer_list<Value> values) {  // NOLINT: implicit by design
    for (const Value& v : values) floats.insert(floats.end(), v.floats().begin(), v.floats().end());
  }
  std::vector<float> floats;
  std::string set;  // for a stiff point: the name of its input set
};

// The formulas there are (`shadeproof formulas --list`), and one's counts: floats in (inputs
// then parameters) and out. Throws std::invalid_argument for an unknown name.
std::vector<std::string> formula_names();
struct FormulaShape {
  std::string name, lecture, inputs_doc, outputs_doc;
  int inputs = 0, params = 0, outputs = 0;
};
FormulaShape formula_shape(const std::string& formula);

// The truth at a point: the lecture's formula at 256 bits from these floats, each output
// rounded once to float. Throws std::invalid_argument when the point has the wrong count.
std::vector<float> truth(const std::string& formula, const FormulaPoint& point);

// The named stiff and extreme cases of `shadeproof formulas` for the formula (every input set
// but the random ones), `per_set` seeded points each: grazing angles, n = 10⁴, distances whose
// square overflows, NaN and ±inf inputs, …
std::vector<FormulaPoint> stiff_inputs(const std::string& formula, int per_set = 100,
                                       std::uint64_t seed = 1);

// The ULP distance of two floats (±0 equal; NaN equals only NaN, at 0, and is 2^32 from any
// number).
std::uint64_t ulp_distance(float a, float b);

// The function under test at one point, through a flat call: in → out.
using FlatFunction = std::function<std::vector<float>(const std::vector<float>& floats)>;

::testing::AssertionResult formula_ulp(const char* formula, const char* function,
                                       const FlatFunction& f, const FormulaPoint& point,
                                       std::uint64_t max_ulp);
::testing::AssertionResult formula_ulp_stiff(const char* formula, const char* function,
                                             const FlatFunction& f, std::uint64_t max_ulp,
                                             int per_set);

namespace detail {

template <class T>
struct FunctionTraits : FunctionTraits<decltype(&T::operator())> {};
template <class R, class... A>
struct FunctionTraits<R (*)(A...)> {
  using Result = R;
  using Args = std::tuple<A...>;
};
template <class R, class... A>
struct FunctionTraits<R(A...)> : FunctionTraits<R (*)(A...)> {};
template <class C, class R, class... A>
struct FunctionTraits<R (C::*)(A...) const> : FunctionTraits<R (*)(A...)> {};
template <class C, class R, class... A>
struct FunctionTraits<R (C::*)(A...)> : FunctionTraits<R (*)(A...)> {};

template <class P>
std::decay_t<P> take(const std::vector<float>& x, std::size_t& at) {
  using D = std::decay_t<P>;
  if constexpr (std::is_arithmetic_v<D>) {
    const D value = static_cast<D>(x.at(at));
    at += 1;
    return value;
  } else if constexpr (std::is_pointer_v<D>) {  // const float*: the next three floats
    const D value = x.data() + at;
    at += 3;
    return value;
  } else {
    D value{x.at(at), x.at(at + 1), x.at(at + 2)};
    at += 3;
    return value;
  }
}

template <class R>
std::vector<float> flat_result(const R& r) {
  if constexpr (std::is_arithmetic_v<R>) {
    return {static_cast<float>(r)};
  } else {
    return {static_cast<float>(r[0]), static_cast<float>(r[1]), static_cast<float>(r[2])};
  }
}

template <class Fn, class... A, std::size_t... I>
std::vector<float> call_with(Fn& fn, const std::vector<float>& x, std::tuple<A...>*,
                             std::index_sequence<I...>) {
  std::size_t at = 0;
  // Braced: the arguments are taken from x left to right.
  std::tuple<std::decay_t<A>...> args{take<A>(x, at)...};
  if (at != x.size())
    throw std::invalid_argument("the function takes " + std::to_string(at) +
                                " floats, the point has " + std::to_string(x.size()));
  return flat_result(fn(std::get<I>(args)...));
}

// The function under test as a FlatFunction: the C ABI of `formulas --variant`, or its own
// parameters.
template <class Fn>
FlatFunction flat(Fn fn, const std::string& formula) {
  if constexpr (std::is_invocable_v<Fn&, const float*, const float*, float*>) {
    // The shape is looked up at the call, where an unknown formula is a failure that says so.
    return [fn, formula](const std::vector<float>& x) mutable {
      const FormulaShape shape = formula_shape(formula);
      std::vector<float> out(static_cast<std::size_t>(shape.outputs), 0.0f);
      fn(x.data(), x.data() + shape.inputs, out.data());
      return out;
    };
  } else {
    using Traits = FunctionTraits<std::remove_pointer_t<std::decay_t<Fn>>>;
    using Args = typename Traits::Args;
    return [fn](const std::vector<float>& x) mutable {
      return call_with(fn, x, static_cast<Args*>(nullptr),
                       std::make_index_sequence<std::tuple_size_v<Args>>{});
    };
  }
}

}  // namespace detail
}  // namespace shadeproof::testing

// EXPECT_FORMULA_ULP(formula, function, {values…} or a FormulaPoint, max_ulp): the function's
// result within max_ulp float32 ULPs of the truth, every output.
#define SHADEPROOF_FORMULA_ULP_(formula, function, fail, ...)                               \
  GTEST_ASSERT_(::shadeproof::testing::formula_ulp(                                        \
                    #formula, #function,                                                   \
                    ::shadeproof::testing::detail::flat(function, #formula), __VA_ARGS__), \
                fail)
#define EXPECT_FORMULA_ULP(formula, function, ...) \
  SHADEPROOF_FORMULA_ULP_(formula, function, GTEST_NONFATAL_FAILURE_, __VA_ARGS__)
#define ASSERT_FORMULA_ULP(formula, function, ...) \
  SHADEPROOF_FORMULA_ULP_(formula, function, GTEST_FATAL_FAILURE_, __VA_ARGS__)
// Over every stiff case of the formula (stiff_inputs, 100 points per set): one failure that
// names, per input set that fails, its worst point.
#define EXPECT_FORMULA_ULP_STIFF(formula, function, max_ulp)                                 \
  GTEST_ASSERT_(::shadeproof::testing::formula_ulp_stiff(                                   \
                    #formula, #function,                                                    \
                    ::shadeproof::testing::detail::flat(function, #formula), max_ulp, 100), \
                GTEST_NONFATAL_FAILURE_)
