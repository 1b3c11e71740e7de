// render_at<shadeproof::formulas::mpfr_float> (render_at.hpp).
#include "render_at.hpp"

SHADEPROOF_INSTANTIATE_RENDER_AT(shadeproof::formulas::mpfr_float)
