// Reusing a previous run's reference renders (RunOptions::reuse_dir): the oracle at 113 bits
// is the slow part of a run and depends only on the scene file and its configuration, so a
// run that changes only what is under test (a fast-path build, a cmd renderer) can take
// them from a run kept with --keep-images instead of rendering them again.
#pragma once

#include "shadeproof/harness/configuration.hpp"
#include "shadeproof/harness/results.hpp"
#include "shadeproof/model/image.hpp"

#include <optional>
#include <string>

namespace shadeproof::harness {

// The key of a render: FNV-1a (64 bits, hex) of the scene file's bytes and of every field of
// the configuration that changes the image (backend, name, precision, float32 inputs,
// visibility, mode, command). Throws model::IoError when the scene file cannot be read.
std::string render_key(const std::string& scene_path, const Configuration& c);

// EXR metadata written beside a kept image so that a later run can reuse it.
inline constexpr const char* kReuseKeyAttribute = "shadeproof:render-key";
void stamp_for_reuse(model::Image& image, const std::string& key, const Timing& timing);

struct Reused {
  model::Image image;
  Timing timing;  // as measured by the run that rendered it
};

// The render of `scene`'s `configuration` in `reuse_dir` (reuse_dir/scenes/<scene>/
// <configuration>.exr) when its key equals `key`. Only reference configurations are reused
// (the other backends are what a run tests, and cheap). nullopt, with *why set, when there
// is none, or it carries another key (another scene file or configuration: refused), or it
// cannot be read.
std::optional<Reused> find_reusable(const std::string& reuse_dir, const std::string& scene,
                                    const Configuration& c, const std::string& key,
                                    std::string* why);

}  // namespace shadeproof::harness
