// Small images for the comparison tests.
#pragma once

#include "shadeproof/model/image.hpp"

#include <cstdint>

namespace shadeproof::test {

// A w×h image, every pixel covered by primitive `id` (id 0: no ids), colour (r, g, b).
inline model::Image flat_image(int w, int h, float r, float g, float b, std::uint32_t id = 0) {
  model::Image image(w, h);
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    image.r[i] = r;
    image.g[i] = g;
    image.b[i] = b;
    image.coverage[i] = 1.0f;
    image.id[i] = id;
    image.depth[i] = 1.0f;
  }
  return image;
}

}  // namespace shadeproof::test
