// `shadeproof formulas`: every lecture formula, in each of its variants, measured against the
// reference evaluated with MPFR at 256 bits (itself checked against 512 bits), on seeded
// random input sets and on the named stiff and extreme cases of the catalogue.
//
// Errors are ULP distances between float32 values (docs/conventions.md): the
// variant's result (a double result rounded once to float) against the 256-bit reference
// rounded once to float. Bits of error = log2(1 + ulps). Everything but the timing columns
// is a function of the options alone.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace shadeproof::formulas_report {

// A user's variant: a shared library with C-ABI functions of the documented signatures
// (shadeproof/formulas_report/variant_abi.h, docs/formulas.md), measured like our own.
struct UserVariant {
  std::string name;  // its column in the report ([A-Za-z0-9_-], not one of ours)
  std::string path;  // the shared library
};

struct Options {
  int samples = 1000;          // points per input set (a set of fixed cases repeats them)
  std::uint64_t seed = 1;      // every set draws from its own stream derived from this
  bool timing = true;          // measure ns per evaluation (the only non-deterministic column)
  std::vector<std::string> only;  // formula names to run; empty: all
  std::vector<UserVariant> user_variants;
  double user_time_limit = 60;  // seconds for one input set of a user's variant
};

// One formula × variant × input set.
struct Measurement {
  std::string formula, variant, input_set;
  std::size_t points = 0;
  std::size_t compared = 0;         // points whose every output was compared
  std::size_t special_mismatch = 0; // points where exactly one of variant and reference is NaN
  std::size_t excluded = 0;         // points outside the variant's convention (see note)
  double max_ulp = 0, mean_ulp = 0;
  double max_bits = 0, mean_bits = 0;
  // Ill-conditioned formulas: the ULP error divided by the condition number κ ≥ 1 of the
  // problem at that input (what no formulation can beat is about κ ulp).
  bool conditioned = false;
  double max_conditioned_ulp = 0;
  std::vector<std::string> worst_input;  // inputs then parameters, "%.9g" (NaN, inf kept)
  std::size_t nan_produced = 0, inf_produced = 0;  // points with a NaN / an infinite output
  double ns_per_eval = -1;                         // < 0: not timed
  // A user's variant whose evaluation did not finish (it crashed, hung or exited): why; the
  // figures above are then not measured.
  std::string failure;
};

// A user's variant as loaded: the formulas its library implements and those it does not.
struct UserVariantInfo {
  std::string name, path;
  std::vector<std::string> implemented, missing;
};

// The reference at 256 bits against 512 bits on one input set: the fewest bits in which they
// agree over all points and outputs (relative difference, both-NaN and equal values skipped;
// capped at 512), and the same plus log2 κ for conditioned formulas.
// The same at p against 2p bits, for p = 64, 113 (quadruple's significand) and 256: the
// reference's own convergence (capped at 512).
struct Convergence {
  int bits = 0;  // p
  double min_agreeing_bits = 512;
  double min_conditioned_bits = 512;
};
struct ReferenceCheck {
  std::string formula, input_set;
  double min_agreeing_bits = 512;      // p = 256
  double min_conditioned_bits = 512;
  std::vector<Convergence> levels;     // p = 64, 113, 256
};

struct FormulaInfo {
  std::string name, lecture, inputs, outputs;
  std::vector<std::string> sets;
  bool fast = false;         // the fast path's own formulation is measured
  std::string no_fast_hook;  // otherwise, why not
};

struct Report {
  Options options;
  std::string machine;  // CPU model and thread count: labels the timing columns
  std::vector<FormulaInfo> formulas;
  std::vector<std::string> variants;
  std::vector<UserVariantInfo> user_variants;
  std::vector<Measurement> rows;
  std::vector<ReferenceCheck> reference;
};

// Runs the catalogue. Single-threaded: Boost 1.74's MPFR precision is process-wide. A user's
// variant runs in a forked child per input set, so that a crash or a hang in it is a failed
// row, not the end of the report. Throws model::InputError naming the library when one cannot
// be loaded (missing, not a shared library, another architecture, no
// shadeproof_variant_abi or another ABI version) or its name is not allowed.
Report run(const Options& options);

// The names of every formula of the catalogue, in report order.
std::vector<std::string> formula_names();

// Each formula's signature for a user's variant (variant_abi.h): its name, the lecture's
// formula, how many floats go in and come out, and what they are ("N, H; n": inputs N and H,
// then the parameter n).
struct FormulaSignature {
  std::string name, lecture, inputs_doc, outputs_doc;
  int inputs = 0, outputs = 0;
};
std::vector<FormulaSignature> formula_signatures();

nlohmann::json to_json(const Report& report);
// reports/formulas.md: a table per formula and a short reading of the results.
std::string to_markdown(const Report& report);

// One stated contract of the fast path (fast/src/kernels-inl.h, hooks::FormulaInfo) on one
// input set, one mode and one target: the error of each point inside the contract's domain
// against its bound there. Error: |got − exact|/ulp, the exact value the 256-bit reference
// rounded to double, ulp that of each output's exact value as a float (or of 1, 2⁻²³, for
// the contracts stated in ulp of 1); per point the largest over the outputs.
struct ContractCheck {
  std::string formula, input_set, mode, target;
  std::size_t points = 0, checked = 0, outside = 0;  // outside: not in the stated domain
  double max_ratio = 0;  // max error/bound over the checked points; ≤ 1: the contract holds
  double error_at_worst = 0, bound_at_worst = 0;
  bool absolute = false;
  std::string kappa;  // how κ is formed, where the bound is a multiple of it
  std::vector<std::string> worst_input;
};

// The names of the fast path's targets on this CPU (fast::target_name), empty without it.
std::vector<std::string> fast_targets();
// Every stated contract on `target`, both modes, over the catalogue's sets (options.samples
// seeded points each, options.only respected). Throws model::InputError for an unknown target.
std::vector<ContractCheck> check_contracts(const Options& options, const std::string& target);

// Runs reports/tools/plot_formulas.py (matplotlib) on out_dir/formulas.json, writing
// out_dir/formulas_bits.png and out_dir/formulas_error_time.png. Returns "" or the reason it
// could not (no python3, no matplotlib, the script failed). The interpreter and the tools
// folder are the build's (SHADEPROOF_PYTHON, SHADEPROOF_TOOLS_DIR override them).
std::string make_plots(const std::string& out_dir);

// The ULP distance of two floats: their distance in the ordered list of floats (±0 equal,
// infinities the ends of the list). NaN is handled by the caller.
std::uint64_t ulp_distance(float a, float b);

}  // namespace shadeproof::formulas_report
