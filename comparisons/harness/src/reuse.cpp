// Reuse of kept reference renders, keyed by the scene file's content and the configuration.
#include "shadeproof/harness/reuse.hpp"

#include "shadeproof/harness/io_util.hpp"
#include "shadeproof/harness/runner.hpp"
#include "shadeproof/model/errors.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string_view>

namespace shadeproof::harness {
namespace {

namespace fs = std::filesystem;

struct Fnv1a {
  std::uint64_t h = 14695981039346656037ull;
  void add(std::string_view bytes) {
    for (unsigned char c : bytes) {
      h ^= c;
      h *= 1099511628211ull;
    }
    // A separator no field contains, so that ("ab", "c") and ("a", "bc") differ.
    h ^= 0xff;
    h *= 1099511628211ull;
  }
};

}  // namespace

std::string render_key(const std::string& scene_path, const Configuration& c) {
  Fnv1a f;
  f.add(read_text_file(scene_path));
  f.add(std::to_string(static_cast<int>(c.backend)));
  f.add(c.name);
  f.add(std::to_string(c.precision_bits));
  f.add(c.inputs_float32 ? "f32in" : "exact");
  f.add(c.raycast ? "raycast" : "raster");
  f.add(c.fast_mode ? "fast" : "accurate");
  f.add(c.command);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(f.h));
  return hex;
}

void stamp_for_reuse(model::Image& image, const std::string& key, const Timing& timing) {
  image.metadata[kReuseKeyAttribute] = key;
  // %.17g: every double read back exactly (std::to_string keeps only 6 decimals).
  char text[128];
  std::snprintf(text, sizeof text, "%.17g %.17g %.17g %d", timing.median, timing.min,
                timing.max, timing.repeats);
  image.metadata["shadeproof:seconds"] = text;
}

std::optional<Reused> find_reusable(const std::string& reuse_dir, const std::string& scene,
                                    const Configuration& c, const std::string& key,
                                    std::string* why) {
  if (c.backend != BackendKind::reference) {
    *why = "only reference renders are reused";
    return std::nullopt;
  }
  const fs::path path = fs::path(reuse_dir) / scene_folder(scene) / (c.name + ".exr");
  if (!fs::exists(path)) {
    *why = path.string() + " does not exist (kept with --keep-images?)";
    return std::nullopt;
  }
  Reused out;
  try {
    out.image = model::read_exr(path.string());
  } catch (const std::exception& e) {
    *why = std::string("cannot be read: ") + e.what();
    return std::nullopt;
  }
  const auto it = out.image.metadata.find(kReuseKeyAttribute);
  if (it == out.image.metadata.end() || it->second != key) {
    *why = path.string() + " is of another scene file or configuration (key " +
           (it == out.image.metadata.end() ? std::string("none") : it->second) + ", this one " +
           key + "): not reused";
    return std::nullopt;
  }
  const auto seconds = out.image.metadata.find("shadeproof:seconds");
  if (seconds != out.image.metadata.end()) {
    std::sscanf(seconds->second.c_str(), "%lf %lf %lf %d", &out.timing.median, &out.timing.min,
                &out.timing.max, &out.timing.repeats);
  }
  out.image.metadata.clear();
  return out;
}

}  // namespace shadeproof::harness
