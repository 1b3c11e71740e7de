// The fuzz targets: one function per input format, called with arbitrary bytes. libFuzzer
// drives each through fuzz_entry.cpp (one executable per target, built only in a fuzzing
// build); replay_test.cpp feeds the same functions the seed and regression corpora in every
// build, so a fixed crash stays fixed without a fuzzing compiler.
//
// A target returns normally when the input is accepted or refused with the project's errors
// (model::InputError, model::IoError) naming the file it was given. Anything else is a
// defect: a sanitizer report, an exception of another type (the CLI's exit 70) or a refusal
// that does not name the file, which throws std::logic_error out of the target.
#pragma once

#include "shadeproof/model/errors.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace shadeproof::fuzz {

using Target = int (*)(const std::uint8_t* data, std::size_t size);

int scene_json(const std::uint8_t* data, std::size_t size);  // JSON text → model::Scene
int obj(const std::uint8_t* data, std::size_t size);         // OBJ text → model::Mesh
int exr(const std::uint8_t* data, std::size_t size);         // OpenEXR file → model::Image
int png(const std::uint8_t* data, std::size_t size);         // PNG file → model::Image
int gate(const std::uint8_t* data, std::size_t size);        // gate.json → harness::Gate
int summary(const std::uint8_t* data, std::size_t size);     // summary.json → harness::Summary

struct NamedTarget {
  std::string_view name;  // the folder of its corpora: regressions/<name>/
  Target run;
};
inline constexpr NamedTarget kTargets[] = {{"scene_json", scene_json}, {"obj", obj},
                                           {"exr", exr},               {"png", png},
                                           {"gate", gate},             {"summary", summary}};

inline std::string as_bytes(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs `parse` and checks that a refusal names `file` (InputError::file(), or the IoError
// message's first field) and says what is wrong; any other exception propagates.
template <class Parse>
void accepted_or_refused(const std::string& file, Parse&& parse) {
  try {
    parse();
  } catch (const model::InputError& e) {
    if (e.file() != file || e.problem().empty())
      throw std::logic_error("refusal does not name the file " + file + ": " + e.what());
  } catch (const model::IoError& e) {
    if (!std::string_view(e.what()).starts_with(file + ": "))
      throw std::logic_error("refusal does not name the file " + file + ": " + e.what());
  }
}

}  // namespace shadeproof::fuzz
