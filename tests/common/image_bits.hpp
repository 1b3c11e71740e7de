// Bit-for-bit comparison of two images on every channel (R, G, B, coverage A, depth Z, id),
// for the determinism tests of every backend (tests/render, tests/fast). Float channels are
// compared as bits: -0 differs from +0 and a NaN from another NaN payload, as in the EXR.
#pragma once

#include "shadeproof/model/image.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace shadeproof::testing {

// "" when identical, else the first difference, e.g. "G at pixel (3, 5): 0x3f800000 vs
// 0x3f800001" or "size 8x8 vs 8x9".
inline std::string first_bit_difference(const model::Image& a, const model::Image& b) {
  if (a.width != b.width || a.height != b.height || a.pixel_count() != b.pixel_count())
    return "size " + std::to_string(a.width) + "x" + std::to_string(a.height) + " vs " +
           std::to_string(b.width) + "x" + std::to_string(b.height);
  auto bits = [](const auto& channel, std::size_t i) {
    std::uint32_t u;
    std::memcpy(&u, &channel[i], sizeof u);
    return u;
  };
  auto hex = [](std::uint32_t u) {
    char text[11];
    std::snprintf(text, sizeof text, "0x%08x", u);
    return std::string(text);
  };
  const struct {
    const char* name;
    const model::Channel<float>* a;
    const model::Channel<float>* b;
  } floats[] = {{"R", &a.r, &b.r},
                {"G", &a.g, &b.g},
                {"B", &a.b, &b.b},
                {"A", &a.coverage, &b.coverage},
                {"Z", &a.depth, &b.depth}};
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    const std::string pixel = " at pixel (" + std::to_string(i % static_cast<std::size_t>(a.width)) +
                              ", " + std::to_string(i / static_cast<std::size_t>(a.width)) + "): ";
    for (const auto& channel : floats)
      if (bits(*channel.a, i) != bits(*channel.b, i))
        return channel.name + pixel + hex(bits(*channel.a, i)) + " vs " + hex(bits(*channel.b, i));
    if (a.id[i] != b.id[i])
      return "id" + pixel + std::to_string(a.id[i]) + " vs " + std::to_string(b.id[i]);
  }
  return "";
}

}  // namespace shadeproof::testing
