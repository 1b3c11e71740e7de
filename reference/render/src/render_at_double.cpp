// render_at<double> (render_at.hpp).
#include "render_at.hpp"

SHADEPROOF_INSTANTIATE_RENDER_AT(double)
