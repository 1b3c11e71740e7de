// The whole catalogue, in report order.
#include "inputs.hpp"

namespace shadeproof::formulas_report::detail {

const std::vector<FormulaDef>& catalogue() {
  static const std::vector<FormulaDef> all = [] {
    std::vector<FormulaDef> out;
    for (auto part : {geometry_formulas, normal_formulas, shading_formulas, illumination_formulas,
                      microfacet_formulas, interpolation_formulas})
      for (FormulaDef& d : part()) {
        if (d.fast.present()) d.fast.contract = contract_for(d.name);
        out.push_back(std::move(d));
      }
    return out;
  }();
  return all;
}

}  // namespace shadeproof::formulas_report::detail
