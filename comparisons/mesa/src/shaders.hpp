// The shaders of comparisons/mesa/shaders, compiled in (embed_shaders.cmake).
#pragma once

namespace shadeproof::mesa::detail {

extern const char* const kShader_interface_glsl;
extern const char* const kShader_lighting_glsl;
extern const char* const kShader_pixel_lighting_vert;
extern const char* const kShader_pixel_lighting_frag;
extern const char* const kShader_vertex_lighting_vert;
extern const char* const kShader_vertex_lighting_frag;
extern const char* const kShader_fixed_function_frag;

}  // namespace shadeproof::mesa::detail
