// OpenEXR reading and writing of model::Image (image.hpp).
//
// Layout written: R, G, B (linear colour), A (coverage), Z (depth) as FLOAT and `id` as UINT,
// one scanline image, ZIP compression (lossless: every float survives bit for bit), data
// window = display window = [0, W−1]×[0, H−1]. Metadata entries are string attributes. An
// image with steps (Image::step) adds step.R, step.G and step.B as FLOAT.
//
// Layout read: any scanline or tiled single-part file whose channels include R, G, B (or Y
// alone, taken as grey), stored as HALF, FLOAT or UINT; OpenEXR converts to the slice type
// (HALF → FLOAT is exact). A, Z and id are read when present; otherwise coverage is 1, depth
// +inf and id 0. The steps are read when all three step channels are present, and each must
// be finite and ≥ 0. The image is the file's data window (its origin dropped).
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"
#include "shadeproof/model/image.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfIO.h>
#include <ImfStdIO.h>
#include <ImfStringAttribute.h>
#include <Iex.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <string_view>

namespace shadeproof::model {
namespace {

// Attribute names with a meaning of their own in OpenEXR: never metadata.
constexpr std::array<std::string_view, 15> kReservedAttributes = {
    "channels",           "compression",       "dataWindow", "displayWindow",
    "lineOrder",          "pixelAspectRatio",  "screenWindowCenter",
    "screenWindowWidth",  "tiles",             "type",       "name",
    "version",            "chunkCount",        "view",       "multiView"};

// The channels of Image::step, in R, G, B order.
constexpr std::array<const char*, 3> kStepChannels = {"step.R", "step.G", "step.B"};

bool is_reserved_attribute(std::string_view name) {
  for (std::string_view reserved : kReservedAttributes) {
    if (name == reserved) return true;
  }
  return false;
}

// A slice over a planar vector of one channel, for a data window starting at (0, 0).
template <typename T>
Imf::Slice planar_slice(Imf::PixelType type, const Channel<T>& plane, int width,
                        double fill = 0.0) {
  // OpenEXR takes a non-const base for both reading and writing; writing only reads it.
  char* base = reinterpret_cast<char*>(const_cast<T*>(plane.data()));
  return Imf::Slice(type, base, sizeof(T), sizeof(T) * static_cast<std::size_t>(width), 1, 1,
                    fill);
}

// An input stream over an open FILE*, so that the file OpenEXR reads is the one
// open_input_file checked (a regular file), not whatever the name means a moment later.
class FileIStream : public Imf::IStream {
 public:
  FileIStream(std::FILE* file, const std::string& path)
      : Imf::IStream(path.c_str()), file_(file) {}
  ~FileIStream() override { std::fclose(file_); }
  bool read(char c[], int n) override {
    if (std::fread(c, 1, static_cast<std::size_t>(n), file_) != static_cast<std::size_t>(n))
      throw IoError(std::string(fileName()) + ": unexpected end of file");
    const int next = std::fgetc(file_);
    if (next == EOF) return false;
    std::ungetc(next, file_);
    return true;
  }
  std::uint64_t tellg() override { return static_cast<std::uint64_t>(ftello(file_)); }
  void seekg(std::uint64_t pos) override {
    if (fseeko(file_, static_cast<off_t>(pos), SEEK_SET) != 0)
      throw IoError(std::string(fileName()) + ": cannot seek");
  }
  void clear() override { std::clearerr(file_); }

 private:
  std::FILE* file_;
};

}  // namespace

void write_exr(const std::string& path, const Image& image) {
  const std::size_t n = image.pixel_count();
  if (image.width <= 0 || image.height <= 0 ||
      n != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) ||
      image.g.size() != n || image.b.size() != n || image.coverage.size() != n ||
      image.id.size() != n || image.depth.size() != n ||
      (image.has_step() && (image.step[0].size() != n || image.step[1].size() != n ||
                            image.step[2].size() != n))) {
    throw IoError(path + ": cannot write an image whose size is " +
                  std::to_string(image.width) + "x" + std::to_string(image.height) +
                  " and whose channels do not all hold width·height values");
  }
  for (const auto& [key, value] : image.metadata) {
    if (key.empty() || is_reserved_attribute(key)) {
      throw IoError(path + ": metadata key \"" + key +
                    "\" is empty or reserved by OpenEXR");
    }
  }

  try {
    OutputFile output(path);
    const std::string& temporary = output.path();
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const auto& [key, value] : image.metadata) {
      header.insert(key, Imf::StringAttribute(value));
    }
    Imf::ChannelList& channels = header.channels();
    for (const char* name : {"R", "G", "B", "A", "Z"}) channels.insert(name, Imf::Channel(Imf::FLOAT));
    channels.insert("id", Imf::Channel(Imf::UINT));
    if (image.has_step()) {
      for (const char* name : kStepChannels) channels.insert(name, Imf::Channel(Imf::FLOAT));
    }

    Imf::FrameBuffer frame;
    frame.insert("R", planar_slice(Imf::FLOAT, image.r, image.width));
    frame.insert("G", planar_slice(Imf::FLOAT, image.g, image.width));
    frame.insert("B", planar_slice(Imf::FLOAT, image.b, image.width));
    frame.insert("A", planar_slice(Imf::FLOAT, image.coverage, image.width));
    frame.insert("Z", planar_slice(Imf::FLOAT, image.depth, image.width));
    frame.insert("id", planar_slice(Imf::UINT, image.id, image.width));
    if (image.has_step()) {
      for (std::size_t c = 0; c < 3; ++c)
        frame.insert(kStepChannels[c], planar_slice(Imf::FLOAT, image.step[c], image.width));
    }

    // Our own stream, so that a failed final write (the line offset table, written by the
    // OutputFile destructor, which swallows errors) is still seen: the stream state is checked
    // after the file object is gone.
    std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
    if (!stream) throw IoError("cannot create the temporary file " + temporary);
    {
      Imf::StdOFStream exr_stream(stream, temporary.c_str());
      Imf::OutputFile file(exr_stream, header);
      file.setFrameBuffer(frame);
      file.writePixels(image.height);
    }
    stream.flush();
    stream.close();
    if (!stream) throw IoError("writing " + temporary + " failed");
    output.commit();
  } catch (const std::exception& e) {
    throw IoError(path + ": cannot write OpenEXR file: " + e.what());
  }
}

namespace {

// An OpenEXR input stream over bytes in memory (read_exr_bytes). Reading past the end throws
// Iex::InputExc, as Imf::StdIFStream does for a short file.
class MemoryIStream : public Imf::IStream {
 public:
  MemoryIStream(const std::string& bytes, const std::string& name)
      : Imf::IStream(name.c_str()), bytes_(bytes) {}
  bool read(char c[], int n) override {
    if (n < 0 || static_cast<std::uint64_t>(n) > bytes_.size() - position_)
      throw Iex::InputExc("Unexpected end of file.");
    std::memcpy(c, bytes_.data() + position_, static_cast<std::size_t>(n));
    position_ += static_cast<std::uint64_t>(n);
    return position_ < bytes_.size();
  }
  std::uint64_t tellg() override { return position_; }
  // Past the end is clamped to it: the next read throws, as it would for a file.
  void seekg(std::uint64_t pos) override {
    position_ = std::min<std::uint64_t>(pos, bytes_.size());
  }

 private:
  const std::string& bytes_;
  std::uint64_t position_ = 0;
};

// Both entry points: `path` names the file in messages, `stream` holds its bytes.
Image read_exr_stream(Imf::IStream& stream, const std::string& path,
                      std::uint64_t max_pixels) {
  try {
    Imf::InputFile file(stream);
    const Imf::Header& header = file.header();
    const Imath::Box2i window = header.dataWindow();
    const long long w = static_cast<long long>(window.max.x) - window.min.x + 1;
    const long long h = static_cast<long long>(window.max.y) - window.min.y + 1;
    if (w <= 0 || h <= 0) {
      throw IoError(path + ": unsupported data window size " + std::to_string(w) + "x" +
                    std::to_string(h));
    }
    if (const std::string problem = image_size_problem(static_cast<std::uint64_t>(w),
                                                       static_cast<std::uint64_t>(h), max_pixels);
        !problem.empty())
      throw IoError(path + ": " + problem);

    const Imf::ChannelList& channels = header.channels();
    std::string present;
    for (auto it = channels.begin(); it != channels.end(); ++it) {
      present += (present.empty() ? "" : ", ") + std::string(it.name());
      if (it.channel().xSampling != 1 || it.channel().ySampling != 1) {
        throw IoError(path + ": channel " + it.name() + " is subsampled (unsupported)");
      }
    }
    const bool rgb = channels.findChannel("R") && channels.findChannel("G") &&
                     channels.findChannel("B");
    const bool grey = !rgb && channels.findChannel("Y");
    if (!rgb && !grey) {
      throw IoError(path + ": no R, G, B (or Y) channels; the file has: " +
                    (present.empty() ? std::string("none") : present));
    }

    Image image(static_cast<int>(w), static_cast<int>(h));
    const int width = image.width;
    // The slices address pixels in data-window coordinates: shift the base to the origin.
    auto shifted = [&](Imf::Slice slice, std::size_t element) {
      const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(window.min.x) *
                                        static_cast<std::ptrdiff_t>(element) +
                                    static_cast<std::ptrdiff_t>(window.min.y) *
                                        static_cast<std::ptrdiff_t>(slice.yStride);
      slice.base -= offset;
      return slice;
    };
    Imf::FrameBuffer frame;
    if (rgb) {
      frame.insert("R", shifted(planar_slice(Imf::FLOAT, image.r, width), sizeof(float)));
      frame.insert("G", shifted(planar_slice(Imf::FLOAT, image.g, width), sizeof(float)));
      frame.insert("B", shifted(planar_slice(Imf::FLOAT, image.b, width), sizeof(float)));
    } else {
      frame.insert("Y", shifted(planar_slice(Imf::FLOAT, image.r, width), sizeof(float)));
    }
    // Missing channels take the slice's fill value.
    frame.insert("A", shifted(planar_slice(Imf::FLOAT, image.coverage, width, 1.0),
                              sizeof(float)));
    frame.insert("Z", shifted(planar_slice(Imf::FLOAT, image.depth, width,
                                           std::numeric_limits<double>::infinity()),
                              sizeof(float)));
    frame.insert("id", shifted(planar_slice(Imf::UINT, image.id, width, 0.0),
                               sizeof(std::uint32_t)));
    const bool steps = channels.findChannel(kStepChannels[0]) &&
                       channels.findChannel(kStepChannels[1]) &&
                       channels.findChannel(kStepChannels[2]);
    if (steps) {
      for (std::size_t c = 0; c < 3; ++c) {
        image.step[c].assign(image.pixel_count(), 0.0f);
        frame.insert(kStepChannels[c],
                     shifted(planar_slice(Imf::FLOAT, image.step[c], width), sizeof(float)));
      }
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    if (steps) {  // a step is a tolerance: NaN, negative or infinite ones mean nothing
      for (std::size_t c = 0; c < 3; ++c) {
        for (std::size_t k = 0; k < image.pixel_count(); ++k) {
          const float v = image.step[c][k];
          if (!(v >= 0.0f) || std::isinf(v))
            throw IoError(path + ": channel " + kStepChannels[c] + " at x " +
                          std::to_string(k % static_cast<std::size_t>(width)) + ", y " +
                          std::to_string(k / static_cast<std::size_t>(width)) +
                          " is not a finite step ≥ 0");
        }
      }
    }
    if (grey) {
      image.g = image.r;
      image.b = image.r;
    }

    for (auto it = header.begin(); it != header.end(); ++it) {
      if (is_reserved_attribute(it.name())) continue;
      if (const auto* text = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) {
        image.metadata[it.name()] = text->value();
      }
    }
    return image;
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& e) {
    throw IoError(path + ": cannot read OpenEXR file: " + e.what());
  }
}

}  // namespace

Image read_exr(const std::string& path, std::uint64_t max_pixels) {
  FileIStream stream(open_input_file(path), path);  // a regular file only (files.hpp)
  return read_exr_stream(stream, path, max_pixels);
}

Image read_exr_bytes(const std::string& bytes, const std::string& name,
                     std::uint64_t max_pixels) {
  MemoryIStream stream(bytes, name);
  return read_exr_stream(stream, name, max_pixels);
}

}  // namespace shadeproof::model
