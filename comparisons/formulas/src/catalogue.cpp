// The whole catalogue, in report order.
#include "inputs.hpp"

namespace shadeproof::formulas_report::detail {

const std::vector<FormulaDef>& catalogue() {
  static const std::vector<FormulaDef> all = [] {
    std::vector<FormulaDef> out;
    for (auto part : {geometry_formulas, shading_formulas, microfacet_formulas})
      for (FormulaDef& d : part()) out.push_back(std::move(d));
    return out;
  }();
  return all;
}

}  // namespace shadeproof::formulas_report::detail
