// How an external backend expresses one term of a scene: exactly, approximately (it renders
// something close, with the reason), or not at all (the backend refuses the scene: exit 4).
// Every external backend (POV-Ray, Mesa) classifies every term a scene uses this way, and its
// docs page (docs/povray.md, docs/mesa.md) lists the classification.
#pragma once

#include <string>

namespace shadeproof::model {

enum class Fidelity { exact, approximate, not_expressible };

// One term of the scene and how a backend expresses it, e.g.
// {"attenuation k0+k1·d+k2·d² on light 2", not_expressible, "POV-Ray's fade is 2/(1+(d/D)^p)"}.
struct TermClass {
  std::string term;
  Fidelity fidelity;
  std::string why;
};

inline const char* to_string(Fidelity fidelity) {
  switch (fidelity) {
    case Fidelity::exact: return "exact";
    case Fidelity::approximate: return "approximate";
    case Fidelity::not_expressible: return "not expressible";
  }
  return "?";
}

}  // namespace shadeproof::model
