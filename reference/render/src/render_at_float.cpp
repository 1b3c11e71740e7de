// render_at<float> (render_at.hpp).
#include "render_at.hpp"

SHADEPROOF_INSTANTIATE_RENDER_AT(float)
