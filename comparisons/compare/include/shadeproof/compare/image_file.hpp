// Reading an image for comparison, whatever its format.
#pragma once

#include "shadeproof/model/image.hpp"
#include "shadeproof/model/png_io.hpp"

#include <string>

namespace shadeproof::compare {

// Reads an OpenEXR or PNG file, told apart by their signatures (not by the name): EXR through
// model::read_exr, PNG through model::read_png with `png_encoding`. Throws model::IoError
// naming the file when it is neither, or unreadable, or declares more than `max_pixels`.
model::Image read_image(const std::string& path, model::PngEncoding png_encoding,
                        std::uint64_t max_pixels = model::kDefaultMaxPixels);

}  // namespace shadeproof::compare
