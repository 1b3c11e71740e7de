// The limits of the Mesa backend, each with its reason (docs/mesa.md).
#pragma once

#include <cstddef>
#include <cstdint>

namespace shadeproof::mesa {

inline constexpr std::size_t kFixedFunctionLights = 8;  // GL_MAX_LIGHTS
inline constexpr std::size_t kMaxLights = 32;           // the arrays of shadeproof's shaders
inline constexpr double kMaxFixedShininess = 128.0;     // GL_SHININESS ∈ [0, 128]
inline constexpr int kMaxImageSide = 16384;             // llvmpipe's GL_MAX_RENDERBUFFER_SIZE
// Primitive ids + 1 travel as two float32 texture coordinates (lo = id mod 4096,
// hi = id / 4096), each an integer below 4096 and so exact after interpolation and rounding;
// lo + 4096·hi is exact in float32 below 2^24.
inline constexpr std::uint32_t kMaxPrimitives = (1u << 24) - 2;

}  // namespace shadeproof::mesa
