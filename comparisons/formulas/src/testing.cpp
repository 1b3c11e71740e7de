// shadeproof/testing.hpp on the catalogue of `shadeproof formulas` (catalogue.hpp): the same
// formulas, input sets and 256-bit reference.
#include "shadeproof/testing.hpp"

#include "catalogue.hpp"
#include "measure.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace shadeproof::testing {
namespace {

using formulas_report::detail::catalogue;
using formulas_report::detail::FormulaDef;
using formulas_report::detail::InputSet;

const FormulaDef& find(const std::string& formula) {
  for (const FormulaDef& d : catalogue())
    if (d.name == formula) return d;
  std::string names;
  for (const FormulaDef& d : catalogue()) names += (names.empty() ? "" : ", ") + d.name;
  throw std::invalid_argument("no formula '" + formula + "' (the formulas: " + names + ")");
}

int param_count(const FormulaDef& d) {
  return d.sets.empty() ? 0 : static_cast<int>(d.sets.front().params.size());
}

std::string floats_text(const std::vector<float>& x, std::size_t from, std::size_t to) {
  std::string out;
  char buffer[32];
  for (std::size_t k = from; k < to && k < x.size(); ++k) {
    std::snprintf(buffer, sizeof buffer, "%.9g", static_cast<double>(x[k]));
    out += (out.empty() ? "" : ", ") + std::string(buffer);
  }
  return "(" + out + ")";
}

double bits_of(std::uint64_t ulps) { return std::log2(1.0 + static_cast<double>(ulps)); }

// The worst output's distance, or a reason the comparison could not be made.
struct Distance {
  std::uint64_t ulps = 0;
  std::vector<float> got, want;
  std::string problem;
};

Distance measure(const FormulaDef& d, const FlatFunction& f, const FormulaPoint& point) {
  Distance out;
  try {
    out.want = truth(d.name, point);
    out.got = f(point.floats);
  } catch (const std::exception& e) {
    out.problem = e.what();
    return out;
  }
  if (out.got.size() != out.want.size()) {
    out.problem = "the function returns " + std::to_string(out.got.size()) + " floats, " +
                  d.name + " has " + std::to_string(out.want.size());
    return out;
  }
  for (std::size_t k = 0; k < out.got.size(); ++k)
    out.ulps = std::max(out.ulps, ulp_distance(out.got[k], out.want[k]));
  return out;
}

std::string describe(const FormulaDef& d, const char* function, const FormulaPoint& point,
                     const Distance& m) {
  std::ostringstream text;
  const auto ni = static_cast<std::size_t>(d.inputs);
  text << "  inputs " << d.input_doc << ": " << floats_text(point.floats, 0, ni);
  if (point.floats.size() > ni) text << "; " << floats_text(point.floats, ni, point.floats.size());
  text << "\n  " << function << ": " << floats_text(m.got, 0, m.got.size())
       << "\n  truth: " << floats_text(m.want, 0, m.want.size())
       << " (the lecture's formula at 256 bits from the same floats, rounded once)\n  "
       << m.ulps << " ulp apart, " << bits_of(m.ulps) << " bits of error";
  return text.str();
}

}  // namespace

std::vector<std::string> formula_names() {
  std::vector<std::string> names;
  for (const FormulaDef& d : catalogue()) names.push_back(d.name);
  return names;
}

FormulaShape formula_shape(const std::string& formula) {
  const FormulaDef& d = find(formula);
  return {d.name, d.lecture, d.input_doc, d.output_doc, d.inputs, param_count(d), d.outputs};
}

std::vector<float> truth(const std::string& formula, const FormulaPoint& point) {
  const FormulaDef& d = find(formula);
  const std::size_t want = static_cast<std::size_t>(d.inputs + param_count(d));
  if (point.floats.size() != want)
    throw std::invalid_argument(formula + " takes " + std::to_string(want) + " floats (" +
                                d.input_doc + "), the point has " +
                                std::to_string(point.floats.size()));
  InputSet set;
  set.name = point.set;
  set.params.assign(point.floats.begin() + d.inputs, point.floats.end());
  std::vector<formulas::mpfr_float> exact;
  formulas_report::detail::evaluate_at(d, set, point.floats.data(), 256, exact);
  std::vector<float> out;
  for (const auto& v : exact) out.push_back(static_cast<float>(v));
  return out;
}

std::vector<FormulaPoint> stiff_inputs(const std::string& formula, int per_set,
                                       std::uint64_t seed) {
  const FormulaDef& d = find(formula);
  formulas_report::Options options;
  options.samples = std::max(1, per_set);
  options.seed = seed;
  std::vector<FormulaPoint> out;
  for (const InputSet& set : d.sets) {
    if (set.name.rfind("random", 0) == 0) continue;
    const formulas_report::detail::Points pts = formulas_report::detail::generate(d, set, options);
    for (std::size_t i = 0; i < pts.n; ++i) {
      FormulaPoint p;
      p.set = set.name;
      p.floats.assign(pts.in.begin() + static_cast<std::ptrdiff_t>(i * d.inputs),
                      pts.in.begin() + static_cast<std::ptrdiff_t>((i + 1) * d.inputs));
      p.floats.insert(p.floats.end(), set.params.begin(), set.params.end());
      out.push_back(std::move(p));
    }
  }
  return out;
}

std::uint64_t ulp_distance(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : 1ull << 32;
  return formulas_report::ulp_distance(a, b);
}

::testing::AssertionResult formula_ulp(const char* formula, const char* function,
                                       const FlatFunction& f, const FormulaPoint& point,
                                       std::uint64_t max_ulp) {
  const FormulaDef* d = nullptr;
  try {
    d = &find(formula);
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << e.what();
  }
  const Distance m = measure(*d, f, point);
  if (!m.problem.empty())
    return ::testing::AssertionFailure() << formula << ": " << function << ": " << m.problem;
  if (m.ulps <= max_ulp) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << formula << ": " << function << " is " << m.ulps << " ulp from the truth (at most "
         << max_ulp << " allowed)\n"
         << describe(*d, function, point, m);
}

::testing::AssertionResult formula_ulp_stiff(const char* formula, const char* function,
                                             const FlatFunction& f, std::uint64_t max_ulp,
                                             int per_set) {
  const FormulaDef* d = nullptr;
  try {
    d = &find(formula);
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << e.what();
  }
  // Per set: how many points fail, and the worst.
  std::ostringstream failures;
  std::size_t failed_sets = 0, points = 0;
  std::string set;
  std::size_t over = 0;
  const FormulaPoint* worst = nullptr;
  Distance worst_m;
  auto close_set = [&] {
    if (over == 0) return;
    ++failed_sets;
    failures << "\n set \"" << set << "\": " << over << " points over " << max_ulp
             << " ulp; the worst:\n"
             << describe(*d, function, *worst, worst_m);
  };
  const std::vector<FormulaPoint> all = stiff_inputs(formula, per_set);
  for (const FormulaPoint& p : all) {
    if (p.set != set) {
      close_set();
      set = p.set, over = 0, worst = nullptr, worst_m = {};
    }
    ++points;
    Distance m = measure(*d, f, p);
    if (!m.problem.empty())
      return ::testing::AssertionFailure() << formula << ": " << function << ": " << m.problem;
    if (m.ulps <= max_ulp) continue;
    ++over;
    if (worst == nullptr || m.ulps > worst_m.ulps) worst = &p, worst_m = std::move(m);
  }
  close_set();
  if (failed_sets == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << formula << ": " << function << " over the stiff cases ("
                                       << points << " points): input sets with points over "
                                       << max_ulp << " ulp: " << failed_sets << failures.str();
}

}  // namespace shadeproof::testing
