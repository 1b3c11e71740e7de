// The measurement's steps, shared by run.cpp: points of a set, the reference, the comparison.
#pragma once

#include "catalogue.hpp"

#include "shadeproof/formulas_report/report.hpp"

#include <functional>

namespace shadeproof::formulas_report::detail {

struct Points {
  std::size_t n = 0;
  std::vector<float> in;  // n × inputs, point-major
};

struct Reference {
  std::vector<float> out;     // n × outputs: the 256-bit value rounded once to float
  std::vector<double> exact;  // the same rounded once to double (for the contracts)
  double min_bits = 512;   // 256 against 512 bits, over all points and outputs
  double min_conditioned_bits = 512;
  std::vector<Convergence> levels;  // p against 2p for p = 64, 113, 256
};

Points generate(const FormulaDef& def, const InputSet& set, const Options& options);
// The formula at `bits` bits on the float inputs x and the set's parameters (MPFR).
void evaluate_at(const FormulaDef& def, const InputSet& set, const float* x, int bits,
                 std::vector<mpfr_float>& out);
Reference reference(const FormulaDef& def, const InputSet& set, const Points& pts);
// `got` n × outputs floats of one variant; excluded[i] != 0: point i is not compared.
Measurement compare(const FormulaDef& def, const InputSet& set, const Points& pts,
                    const Reference& ref, const std::vector<float>& got,
                    const std::vector<char>& excluded);
#if SHADEPROOF_HAVE_FAST
// The fast path's kernel of `def` (def.fast.present()) on target and mode (fast::Target,
// fast::Mode as int), n × outputs floats into out.
void run_fast(int target, int mode, const FormulaDef& def, const InputSet& set,
              const Points& pts, std::vector<float>& out);
#endif
// ns per point of `pass`, which evaluates all `points` once.
double time_ns(std::size_t points, const std::function<void()>& pass);

}  // namespace shadeproof::formulas_report::detail
