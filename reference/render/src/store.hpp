// Storing a covered pixel: each value rounded once to float32 (formulas::to_float).
#pragma once

#include "shadeproof/formulas/scalar.hpp"
#include "shadeproof/model/image.hpp"

#include <cmath>
#include <cstdint>

namespace shadeproof::reference {

struct StoreCounts {
  std::uint64_t covered = 0;
  std::uint64_t nonfinite = 0;  // a covered pixel with a NaN or Inf colour (after rounding)
};

template <class S>
void store_pixel(model::Image& image, std::size_t i, const formulas::Vec3<S>& color,
                 const S& depth, std::uint32_t id, StoreCounts& counts) {
  image.r[i] = formulas::to_float(color[0]);
  image.g[i] = formulas::to_float(color[1]);
  image.b[i] = formulas::to_float(color[2]);
  image.coverage[i] = 1.0f;
  image.id[i] = id + 1;
  image.depth[i] = formulas::to_float(depth);
  ++counts.covered;
  if (!std::isfinite(image.r[i]) || !std::isfinite(image.g[i]) || !std::isfinite(image.b[i]))
    ++counts.nonfinite;
}

}  // namespace shadeproof::reference
