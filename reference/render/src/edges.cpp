// Exact integer edge functions and the top-left rule (edges.hpp).
#include "edges.hpp"

namespace shadeproof::reference {

EdgeSetup::EdgeSetup(const std::array<SnappedVertex, 3>& v) : v_(v) {
  top_left_ = {is_top_left(v[1], v[2]), is_top_left(v[2], v[0]), is_top_left(v[0], v[1])};
}

EdgeValues EdgeSetup::at(const SnappedVertex& p) const {
  return {{edge_function(v_[1], v_[2], p), edge_function(v_[2], v_[0], p),
           edge_function(v_[0], v_[1], p)}};
}

bool EdgeSetup::inside(const EdgeValues& values) const {
  for (int i = 0; i < 3; ++i) {
    const std::int64_t e = values.e[i];
    if (e > 0 || (e == 0 && !top_left_[i])) return false;
  }
  return true;
}

}  // namespace shadeproof::reference
