// A user's variant (report.hpp, variant_abi.h): its library loaded with dlopen, each input set
// evaluated in a forked child that hands its outputs back through a file.
#pragma once

#include "measure.hpp"

#include "shadeproof/formulas_report/variant_abi.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace shadeproof::formulas_report::detail {

struct LoadedUserVariant {
  UserVariantInfo info;
  std::map<std::string, shadeproof_variant_fn> functions;  // by formula name
};

// Loads every user variant of `options` against the catalogue; throws model::InputError
// naming the library (or --variant and the name) when one cannot be used.
std::vector<std::shared_ptr<const LoadedUserVariant>> load_user_variants(
    const Options& options, const std::vector<std::string>& builtin_variants);

struct UserRun {
  std::vector<float> out;  // n × outputs
  double ns_per_eval = -1;
  std::string failure;  // non-empty: the child did not finish (out is then empty)
};

// The variant's function of `def` over every point of the set, in a child process.
UserRun run_user_variant(shadeproof_variant_fn fn, const FormulaDef& def, const InputSet& set,
                         const Points& pts, bool timing, double time_limit_seconds);

}  // namespace shadeproof::formulas_report::detail
