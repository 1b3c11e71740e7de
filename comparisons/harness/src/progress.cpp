// Progress lines: one per render in a log; on a terminal, also a line rewritten in place
// with the time left.
#include "shadeproof/harness/progress.hpp"

#include "shadeproof/harness/io_util.hpp"

#include <unistd.h>

#include <cstdio>

namespace shadeproof::harness {

Progress::Progress(bool enabled, std::size_t total_renders)
    : enabled_(enabled),
      terminal_(enabled && isatty(STDERR_FILENO) != 0),
      total_(total_renders),
      start_(std::chrono::steady_clock::now()) {}

void Progress::start_scene(std::size_t index, std::size_t count, const std::string& name) {
  prefix_ = "[" + std::to_string(index + 1) + "/" + std::to_string(count) + "] " + name;
}

void Progress::start_render(const std::string&, const std::string& configuration) {
  if (!terminal_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string left = "estimating";
  if (done_ > 0) {
    left = format_short(elapsed / static_cast<double>(done_) *
                        static_cast<double>(total_ - done_)) + " s left";
  }
  std::fprintf(stderr, "\r\033[K%s: %s … (%s)", prefix_.c_str(), configuration.c_str(),
               left.c_str());
  std::fflush(stderr);
}

void Progress::end_render(const RenderRecord& record) {
  ++done_;
  if (!enabled_) return;
  if (terminal_) std::fprintf(stderr, "\r\033[K");
  if (record.status == RenderStatus::rendered) {
    std::fprintf(stderr, "%s: %s %s s\n", prefix_.c_str(), record.configuration.c_str(),
                 format_short(record.timing.median).c_str());
  } else {
    std::fprintf(stderr, "%s: %s %s: %s\n", prefix_.c_str(), record.configuration.c_str(),
                 status_name(record.status), record.reason.c_str());
  }
}

void Progress::finish() {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "%zu renders in %s s\n", done_, format_short(elapsed).c_str());
}

}  // namespace shadeproof::harness
