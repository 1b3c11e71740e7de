#include "shadeproof/compare/image_file.hpp"

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace shadeproof::compare {

model::Image read_image(const std::string& path, model::PngEncoding png_encoding,
                        std::uint64_t max_pixels) {
  unsigned char signature[8] = {};
  std::FILE* file = model::open_input_file(path);  // a FIFO or a device is refused here
  const std::size_t n = std::fread(signature, 1, sizeof signature, file);
  std::fclose(file);
  const unsigned char exr[4] = {0x76, 0x2f, 0x31, 0x01};
  const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n >= 4 && std::memcmp(signature, exr, 4) == 0) return model::read_exr(path, max_pixels);
  if (n == 8 && std::memcmp(signature, png, 8) == 0) return model::read_png(path, png_encoding, max_pixels);
  throw model::IoError(path + ": neither an OpenEXR nor a PNG file");
}

}  // namespace shadeproof::compare
