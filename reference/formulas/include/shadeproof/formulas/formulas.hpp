// Every formula of the lecture, at any precision: one include for the reference renderer.
#pragma once

#include "shadeproof/formulas/attenuation.hpp"
#include "shadeproof/formulas/cook_torrance.hpp"
#include "shadeproof/formulas/environment.hpp"
#include "shadeproof/formulas/illumination.hpp"
#include "shadeproof/formulas/interpolation.hpp"
#include "shadeproof/formulas/lighting.hpp"
#include "shadeproof/formulas/normals.hpp"
#include "shadeproof/formulas/reflection.hpp"
#include "shadeproof/formulas/scalar.hpp"
#include "shadeproof/formulas/vectors.hpp"
