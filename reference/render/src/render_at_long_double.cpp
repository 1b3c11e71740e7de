// render_at<long double> (render_at.hpp).
#include "render_at.hpp"

SHADEPROOF_INSTANTIATE_RENDER_AT(long double)
