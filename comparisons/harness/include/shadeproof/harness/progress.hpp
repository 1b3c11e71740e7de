// Progress of a run on stderr: which scene, which configuration, how long it took, and on a
// terminal an estimate of the time left (from the mean time per render so far).
#pragma once

#include "shadeproof/harness/results.hpp"

#include <chrono>
#include <cstddef>
#include <string>

namespace shadeproof::harness {

class Progress {
 public:
  Progress(bool enabled, std::size_t total_renders);
  void start_scene(std::size_t index, std::size_t count, const std::string& name);
  void start_render(const std::string& scene, const std::string& configuration);
  void end_render(const RenderRecord& record);
  void finish();

 private:
  bool enabled_;
  bool terminal_;
  std::size_t total_, done_ = 0;
  std::string prefix_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace shadeproof::harness
