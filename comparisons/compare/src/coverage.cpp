// Coverage of two images compared apart from colour (comparison.hpp).
#include "shadeproof/compare/comparison.hpp"

#include "shadeproof/model/errors.hpp"

#include <string>

namespace shadeproof::compare {
namespace {

bool covered(const model::Image& image, std::size_t i) { return image.coverage[i] > 0.0f; }

// Whether the image carries primitive ids: some covered pixel has a non-zero id.
bool has_ids(const model::Image& image) {
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    if (covered(image, i) && image.id[i] != 0) return true;
  }
  return false;
}

// A pixel is an edge pixel of `image` when a 4-neighbour differs in coverage or (when ids
// are compared) in id.
bool is_edge_in(const model::Image& image, int x, int y, bool ids) {
  const std::size_t i = image.index(x, y);
  const int dx[4] = {-1, 1, 0, 0};
  const int dy[4] = {0, 0, -1, 1};
  for (int k = 0; k < 4; ++k) {
    const int nx = x + dx[k], ny = y + dy[k];
    if (nx < 0 || ny < 0 || nx >= image.width || ny >= image.height) continue;
    const std::size_t j = image.index(nx, ny);
    if (covered(image, i) != covered(image, j)) return true;
    if (ids && covered(image, i) && image.id[i] != image.id[j]) return true;
  }
  return false;
}

}  // namespace

void require_same_size(const model::Image& a, const std::string& path_a, const model::Image& b,
                       const std::string& path_b) {
  if (a.width != b.width || a.height != b.height) {
    throw model::InputError(path_b, "",
                            "size " + std::to_string(b.width) + "x" + std::to_string(b.height) +
                                " differs from " + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " of " + path_a);
  }
}

CoverageDifference compare_coverage(const model::Image& a, const model::Image& b) {
  CoverageDifference result;
  const bool a_ids = has_ids(a), b_ids = has_ids(b);
  result.ids_compared = a_ids && b_ids;
  if (!result.ids_compared) {
    result.ids_not_compared_because =
        std::string(!a_ids && !b_ids ? "neither image has" : !a_ids ? "A has no" : "B has no") +
        " primitive ids (no covered pixel with a non-zero id)";
  }
  const std::size_t n = a.pixel_count();
  result.mask.assign(n, PixelClass::kNeither);
  result.is_edge.assign(n, 0);
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::size_t i = a.index(x, y);
      const bool in_a = covered(a, i), in_b = covered(b, i);
      PixelClass c = PixelClass::kNeither;
      if (in_a && in_b) {
        c = result.ids_compared && a.id[i] != b.id[i] ? PixelClass::kIdDiffers : PixelClass::kBoth;
      } else if (in_a) {
        c = PixelClass::kOnlyA;
      } else if (in_b) {
        c = PixelClass::kOnlyB;
      }
      result.mask[i] = c;
      const bool edge = is_edge_in(a, x, y, result.ids_compared) ||
                        is_edge_in(b, x, y, result.ids_compared);
      result.is_edge[i] = edge ? 1 : 0;
      switch (c) {
        case PixelClass::kNeither: ++result.neither; break;
        case PixelClass::kBoth: ++result.both; break;
        case PixelClass::kOnlyA: ++result.only_a; break;
        case PixelClass::kOnlyB: ++result.only_b; break;
        case PixelClass::kIdDiffers: ++result.id_differs; break;
      }
      if (edge && c != PixelClass::kNeither && c != PixelClass::kBoth) ++result.edge;
    }
  }
  return result;
}

}  // namespace shadeproof::compare
