// Checks on images shared by every reader and by the render net (image.hpp).
#include "shadeproof/model/image.hpp"

#include <cmath>

namespace shadeproof::model {

std::string image_size_problem(std::uint64_t width, std::uint64_t height,
                               std::uint64_t max_pixels) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const auto side = static_cast<std::uint64_t>(kMaxImageSide);
  if (width > side || height > side)
    return "declares " + size + " pixels, a side over the largest " + std::to_string(side);
  // Both sides are at most 2^14 here: the product cannot overflow.
  if (width * height > max_pixels)
    return "declares " + size + " = " + std::to_string(width * height) +
           " pixels, over the budget of " + std::to_string(max_pixels) + " (--max-pixels)";
  return "";
}

std::string undefined_colour_problem(const Image& image) {
  const auto defined = [](float c) { return !std::isnan(c) && c != -INFINITY; };
  std::uint64_t count = 0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    if (defined(image.r[i]) && defined(image.g[i]) && defined(image.b[i])) continue;
    if (count++ == 0) first = i;
  }
  if (count == 0) return "";
  const auto width = static_cast<std::size_t>(image.width > 0 ? image.width : 1);
  return std::to_string(count) + (count == 1 ? " pixel has" : " pixels have") +
         " a NaN or -inf colour, the first at x " + std::to_string(first % width) + ", y " +
         std::to_string(first / width);
}

}  // namespace shadeproof::model
