// render_at<shadeproof::formulas::float128> (render_at.hpp).
#include "render_at.hpp"

SHADEPROOF_INSTANTIATE_RENDER_AT(shadeproof::formulas::float128)
